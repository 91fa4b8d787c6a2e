// raster/limits: every fixed bound of the rasterizer, together, with its reason.
#pragma once

#include <cstdint>

namespace canopy::raster::limits {

// Largest target in either direction. With 8 sub-pixel bits and the guard
// band below, every snapped coordinate stays within +-2^24 sub-pixels, so
// edge functions (products of two such numbers, summed) fit an int64 with
// room to spare.
inline constexpr int kMaxTargetSize = 16384;

// Pixels beyond each side of the frame that a triangle may reach before it is
// clipped geometrically. Clipping is costly and rare; the guard band makes it
// rarer while keeping coordinates in the range above.
inline constexpr int kGuardBand = 16384;

// Sub-pixel bits of the snapped vertex positions (24.8 fixed point).
inline constexpr int kSubpixelBits = 8;
inline constexpr int kSubpixel = 1 << kSubpixelBits;

// Tile edge in pixels: a tile's G-buffer (64*64*20 bytes = 80 KiB) fits in L2.
inline constexpr int kTileSize = 64;

// Triangles binned at once. Bounds the binning memory whatever the mesh size:
// about 12 bytes a triangle (its entry, its tile range, one list item per
// tile it touches) plus 4 bytes a tile per chunk below, so 13 MiB for a full
// batch into a 1024x1024 frame and at most 64 MiB of chunk lists at the
// largest target. Big enough that a mesh of a million triangles is one batch:
// render_phong shades each tile as soon as its only batch is covered, and
// needs no frame-sized G-buffer then. (The bytes do not depend on it: every
// tile sees its triangles in submission order whatever the batches.)
inline constexpr uint32_t kBatchTriangles = 1u << 20;
inline constexpr uint32_t kChunkTriangles = 4096; // work unit of the setup stage

// Triangle indices are stored with one bit for facing: at most 2^31 - 2.
inline constexpr uint64_t kMaxTriangles = (1ull << 31) - 2;

// Threads the pool may run.
inline constexpr int kMaxThreads = 256;

// Largest |coordinate| a scene may have to be framed: the camera's set-up
// squares distances in float (glm::length), and 1e18 squared (1e36) is still
// below float's 3.4e38, where 1e20 would overflow to inf and poison the view
// matrix with NaN.
inline constexpr float kMaxFrameCoordinate = 1e18f;

// Smallest extent (half-diagonal of the framed box) relative to the largest
// |coordinate|: below about float's precision (2^-23) the positions
// collapse onto each other and no view of them can be computed.
inline constexpr float kMinFrameExtentRatio = 1e-6f;

// Samples a multisampled draw takes per pixel (raster/samples.hpp): each is
// a tile buffer per worker (about 100 KiB), so 16 cost 1.6 MiB a worker.
// The bins are shared: a triangle is binned once over the tiles of every
// sample's box (a clipped one holds a set-up per sample).
inline constexpr int kMaxSamples = 16;

// Lights a shading pass takes.
inline constexpr int kMaxLights = 16;

} // namespace canopy::raster::limits
