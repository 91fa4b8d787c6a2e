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

// Triangles set up and binned at once. Bounds the setup memory (~100 bytes a
// triangle) whatever the mesh size; a fixed number, so the order in which
// tiles see triangles never depends on the thread count.
inline constexpr uint32_t kBatchTriangles = 1u << 20;
inline constexpr uint32_t kChunkTriangles = 4096; // work unit of the setup stage

// Triangle indices are stored with one bit for facing: at most 2^31 - 2.
inline constexpr uint64_t kMaxTriangles = (1ull << 31) - 2;

// Threads the pool may run.
inline constexpr int kMaxThreads = 256;

// Lights a shading pass takes.
inline constexpr int kMaxLights = 16;

} // namespace canopy::raster::limits
