#include "cli/mesh_source.hpp"

namespace canopy::cli {

void add_mesh_options(CLI::App* sub, scene::MeshSpec& a) {
    sub->add_option("--texture", a.textures,
                    "Bind a texture to a material: MATERIAL=FILE (repeatable; wins over the MTL's map_Kd)");
    sub->add_option("--textures-dir", a.texture_dirs, "Also look for textures here (repeatable)");
    sub->add_option("--leaf-material", a.leaf_materials,
                    "This material is leaves, every other one bark (repeatable; overrides the name rules)");
    sub->add_option(
           "--kd-space", a.kd_space,
           "What the MTL's Kd colours are: display (sRGB, drawn as written), linear (sRGB-encoded "
           "first) or auto (linear for Blender's exporters, by the file's first line; docs/colour.md)")
        ->check(CLI::IsMember({"auto", "display", "linear"}))
        ->capture_default_str();
    sub->add_flag("--allow-outside-paths", a.allow_outside,
                  "Let the input's references (mtllib, map_Kd, a scene file's paths, #include) name files "
                  "outside its folder (default: refused; docs/security.md)");
}

} // namespace canopy::cli
