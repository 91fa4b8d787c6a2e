// io/mesh_source: meshes from files. The parsers (io/obj.hpp, io/mtl.hpp)
// work on memory; this is the thin layer that touches the file system, so
// the rest of Canopy never does.
//
// Material libraries are looked up relative to the OBJ's folder, as
// exporters write them; Windows separators ("folder\\a.mtl") are accepted.
// Files are read whole, refused past io/limits.hpp's byte limits before
// being read.
#pragma once

#include <string>

#include "core/status.hpp"
#include "io/files.hpp"
#include "io/obj.hpp"

namespace canopy::io {

// An MtlReader that resolves names relative to `folder`.
MtlReader mtl_reader_for_folder(const std::string& folder);

// Reads an OBJ file and the libraries it names.
Result<ObjScene> load_obj(const std::string& path);

} // namespace canopy::io
