// io/mesh_source: meshes from files. The parsers (io/obj.hpp, io/mtl.hpp)
// work on memory; this is the thin layer that touches the file system, so
// the rest of Canopy never does.
//
// Material libraries are looked up relative to the OBJ's folder, as
// exporters write them; Windows separators ("folder\\a.mtl") are accepted.
// A library must lie inside the OBJ's folder (symbolic links resolved,
// io/confine.hpp) unless allow_outside: "mtllib /etc/shadow" or
// "mtllib ../x.mtl" stops the read with "file:line: mtllib '...' is outside
// the mesh's folder ..." (ErrorKind::InvalidInput) before anything is read.
// Files are read whole, refused past io/limits.hpp's byte limits before
// being read.
#pragma once

#include <string>

#include "core/status.hpp"
#include "io/files.hpp"
#include "io/obj.hpp"

namespace canopy::io {

// An MtlReader that resolves names relative to `folder` and refuses those
// outside it (unless allow_outside).
MtlReader mtl_reader_for_folder(const std::string& folder, bool allow_outside = false);

// Reads an OBJ file and the libraries it names.
Result<ObjScene> load_obj(const std::string& path, bool allow_outside = false);

} // namespace canopy::io
