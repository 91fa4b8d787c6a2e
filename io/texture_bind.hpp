// io/texture_bind: which image file each material of a mesh is painted with.
//
// Many exports name no texture at all (the Quaternius trees' MTL files have
// no map_Kd), so a binding comes from, in this order: an explicit
// "MATERIAL=FILE" given by the user, then the MTL's map_Kd (and map_d for
// the alpha), then, for a material with neither, an image named after the
// material (Tree_Leaves -> Tree_Leaves.png; or the only Birch_Leaves_*.png).
// Files are looked up relative to the OBJ's folder and to `texture_dirs`, and what the MTL names must lie
// inside those folders (io/confine.hpp; TextureOptions::allow_outside lifts it). Images are decoded from
// memory only after stbi_info says they are within io/image_io.hpp's limits, so a hostile header never makes
// the decoder allocate gigabytes; the decoder is also a fuzz target (decode_texture).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/status.hpp"
#include "io/obj.hpp"
#include "raster/mesh.hpp"

namespace canopy::io {

// Decodes PNG or JPEG bytes to an RGBA texture, checking the header's size
// against kMaxImagePixels / kMaxImageSide first. `name` is used in messages.
Result<raster::Texture> decode_texture(std::string_view bytes, const std::string& name);

// "MATERIAL=FILE", as given on a command line or in a scene file.
struct TextureBinding {
    std::string material;
    std::string file;
    bool confined = false; // from a scene file: the file found must lie in the searched folders
};

// Parses "Bark=Tree_Bark.jpg"; the material name may hold spaces, the file
// is everything after the last '='. An empty side is an error.
Result<TextureBinding> parse_texture_binding(std::string_view text);

// The file each material is bound to (empty = none), in scene material order.
struct BoundTexture {
    std::string material;
    std::string file;  // the path found (resolved), empty = none
    std::string alpha; // map_d path when it differs from the colour map, else empty
    std::string from;  // "binding", "map_Kd", "name" or "" (nothing bound)
    int texture = -1;  // index into Mesh::textures after load, -1 = none
};

struct TextureOptions {
    std::vector<TextureBinding> bindings;  // win over map_Kd
    std::string obj_folder;                // folder of the OBJ (relative names start here)
    std::vector<std::string> texture_dirs; // also searched, in order (e.g. "../Textures")
    float alpha_cutoff = 0.5f;             // set on materials whose texture has alpha
    // map_Kd / map_d, images found by a material's name and confined bindings
    // must resolve (symbolic links followed) inside obj_folder or one of
    // texture_dirs; else an error naming the MTL file and line (exit 3). true
    // = anywhere (--allow-outside-paths). Bindings given on the command line
    // are the user's own choice and never confined.
    bool allow_outside = false;
};

// Decides what each material of `scene` is bound to, without reading pixels.
// A binding naming a material the scene does not have, or a file found
// nowhere, is an error (a map_Kd that cannot be found is only a warning,
// appended to `warnings`).
Result<std::vector<BoundTexture>> resolve_textures(const ObjScene& scene, const TextureOptions& options,
                                                   std::vector<Error>* warnings);

// Resolves, decodes and attaches textures to scene.mesh (textures, and each
// material's texture index and alpha_cutoff when the image has alpha < 255).
// Each file is decoded once even when several materials share it.
Result<std::vector<BoundTexture>> bind_textures(ObjScene& scene, const TextureOptions& options,
                                                std::vector<Error>* warnings);

} // namespace canopy::io
