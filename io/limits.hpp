// io/limits: every fixed bound of the OBJ and MTL readers, of mesh-to-tree
// inference and of scene files, together, with its reason. Passing one is ErrorKind::LimitExceeded naming the
// file and line, never an out-of-memory or a hang: the readers are fuzz targets and meshes come from
// anywhere.
#pragma once

#include <cstddef>
#include <cstdint>

namespace canopy::io::limits {

// Largest OBJ text read (bytes). The reader keeps the text and the parsed
// arrays at once; 1 GiB of text is ~40 M vertices, far beyond any tree an
// embedder renders, and still below what a 64-bit host can hold.
inline constexpr size_t kMaxObjBytes = size_t(1) << 30;

// Largest MTL text (bytes). Material libraries are a few KiB; 16 MiB leaves
// room for generated ones while bounding a hostile "mtllib".
inline constexpr size_t kMaxMtlBytes = size_t(16) << 20;

// Material libraries per OBJ ("mtllib" files read). Each is read whole.
inline constexpr int kMaxMtlLibraries = 64;

// Entries of each of "v", "vt", "vn" (counted separately). 2^24 vertices is
// ~200 MiB of positions alone; also keeps indices within 32 bits with room.
inline constexpr uint32_t kMaxVertices = 1u << 24;

// Polygons ("f" statements).
inline constexpr uint32_t kMaxFaces = 1u << 24;

// Face corners in all, i.e. index triples (v/vt/vn) read: bounds the corner
// array, the unified vertices (never more than the corners) and the
// triangles (fewer than the corners).
inline constexpr uint32_t kMaxIndices = 1u << 26;

// Corners of one polygon. Ear clipping costs O(n^2) point tests per polygon
// (capped at 4 n^2, see obj.cpp): a hostile self-overlapping 1024-gon takes
// ~0.1 s, a convex one a few ms. Real files: caps of tens of corners;
// assimp's long-line regression file has a 936-corner face.
inline constexpr int kMaxPolygonVertices = 1024;

// Distinct materials used by faces. raster::Mesh stores a uint16 material id
// per triangle.
inline constexpr uint32_t kMaxMaterials = 65535;

// Distinct "g" names and distinct "o" names (each).
inline constexpr uint32_t kMaxGroups = 1u << 20;

// One logical line, after joining "\" continuations (bytes). A 512-corner
// face with long "v/vt/vn" tokens is ~16 KiB; 1 MiB bounds the buffer the
// joiner keeps.
inline constexpr size_t kMaxLineBytes = size_t(1) << 20;

// Mesh to tree (io/mesh_tree): cells and segments visited in all when
// hanging leaves on their nearest segment (io/nearest_segment's grid). A
// real tree needs about 150 a leaf (canopy_mesh_bench's 200 k leaf cards:
// 2.9e7); only a hostile one, leaves far from sparse branches, comes near
// 2e8 (a few seconds).
inline constexpr uint64_t kMaxNearestWork = 200'000'000;

// Mesh to tree: rings per bark part (MeshTreeOptions::rings is clamped to
// this): bounds the segments one part gives.
inline constexpr int kMaxRings = 256;

// Scene files (io/scene_toml): largest file read (bytes). A scene written by
// hand is a few KiB; a generated one with many layers stays far below 1 MiB.
inline constexpr size_t kMaxSceneBytes = size_t(1) << 20;

// Scene files: values read in all (keys, counting each array element), so a
// hostile file cannot make the CLI apply millions of options.
inline constexpr size_t kMaxSceneValues = 4096;

// Scene files: tables in an array of tables ([[regions.layers]]).
inline constexpr size_t kMaxSceneTableArray = 256;

// Warnings kept; later ones are only counted (ObjScene::warnings_dropped).
inline constexpr size_t kMaxWarnings = 100;

// A shard's manifest: 100 000 frames (npr/animate's kMaxFrames) at about
// 120 bytes each.
inline constexpr size_t kMaxManifestBytes = size_t(32) << 20;

} // namespace canopy::io::limits
