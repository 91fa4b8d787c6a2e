// scene/mesh_source: a tree from a mesh file, as a scene names it (OBJ,
// textures bound by MATERIAL=FILE bindings or the MTL, leaves inferred by
// io/mesh_tree), so `canopy info`, `canopy render` and a program that links
// the library read a mesh the same way.
#pragma once

#include <string>
#include <vector>

#include "core/status.hpp"
#include "io/mesh_tree.hpp"
#include "io/obj.hpp"
#include "io/texture_bind.hpp"

namespace canopy::scene {

struct MeshSpec {
    std::string file;
    std::vector<std::string> textures;       // "MATERIAL=FILE"
    std::vector<std::string> texture_dirs;   // searched after the OBJ's folder
    std::vector<std::string> leaf_materials; // override of the leaf rules
    bool decode_textures = true;             // false: resolve only (no pixels, alpha rule unused)
    // The OBJ's mtllib and its MTL's map_Kd/map_d may
    // name files outside the OBJ's folder and the texture folders.
    bool allow_outside = false;
    // What the MTL's Kd values are; "auto" = as the library's
    // header says (io::detect_kd_space: Blender's are linear).
    std::string kd_space = "auto";
    size_t scene_textures = 0; // the first this many `textures` came from a scene file (confined)
};

struct LoadedMesh {
    io::ObjScene scene;                     // as read; its mesh keeps no texture pixels (tree.mesh has them)
    std::vector<io::BoundTexture> textures; // per scene material
    io::MeshTree tree;
    std::vector<Error> warnings; // texture warnings (the OBJ's own are in scene.warnings)
};

// Reads args.file. The OBJ's folder, then args.texture_dirs, then
// "<folder>/../Textures" and "<folder>/Textures" are searched for textures;
// what the mesh names (mtllib, map_Kd, map_d) must lie inside those folders
// unless args.allow_outside (io/confine.hpp).
Result<LoadedMesh> load_mesh(const MeshSpec& args);

} // namespace canopy::scene
