#include "scene/mesh_source.hpp"

#include "io/mesh_source.hpp"

namespace canopy::scene {

Result<LoadedMesh> load_mesh(const MeshSpec& a) {
    auto scene = io::load_obj(a.file, a.allow_outside);
    if (!scene) return scene.error();
    LoadedMesh out;
    out.scene = std::move(*scene);
    if (a.kd_space != "auto") {
        const io::KdSpace space = a.kd_space == "linear" ? io::KdSpace::Linear : io::KdSpace::Display;
        for (size_t i = 0; i < out.scene.materials.size() && i < out.scene.mesh.materials.size(); ++i) {
            out.scene.materials[i].mtl.kd_space = space;
            out.scene.mesh.materials[i].diffuse =
                io::display_diffuse(out.scene.materials[i].mtl.diffuse, space);
        }
    }
    io::TextureOptions to;
    size_t slash = a.file.find_last_of('/');
    to.obj_folder = slash == std::string::npos ? "." : a.file.substr(0, slash);
    to.texture_dirs = a.texture_dirs;
    to.texture_dirs.push_back(to.obj_folder + "/../Textures");
    to.texture_dirs.push_back(to.obj_folder + "/Textures");
    to.allow_outside = a.allow_outside;
    for (size_t i = 0; i < a.textures.size(); ++i) {
        auto b = io::parse_texture_binding(a.textures[i]);
        if (!b) return b.error();
        b->confined = i < a.scene_textures;
        to.bindings.push_back(*b);
    }
    auto bound = a.decode_textures ? io::bind_textures(out.scene, to, &out.warnings)
                                   : io::resolve_textures(out.scene, to, &out.warnings);
    if (!bound) return bound.error();
    out.textures = std::move(*bound);
    io::MeshTreeOptions mo;
    mo.leaf_materials = a.leaf_materials;
    auto tree = io::mesh_to_tree(out.scene, mo);
    if (!tree) return tree.error();
    out.tree = std::move(*tree);
    // The tree's mesh holds the decoded textures now; the OBJ's copy of
    // them would be a second one (a 1024x832 texture is 3.4 MB).
    std::vector<raster::Texture>().swap(out.scene.mesh.textures);
    for (raster::Material& m : out.scene.mesh.materials) m.texture = -1;
    return out;
}

} // namespace canopy::scene
