// npr/regions/lookup: the per-pixel half of the colour-region style.
//
// Masks and colours are per leaf, so a frame (and every pass) is one gather
// per pixel: the id buffer indexes a table of packed RGBA (4 bytes in memory
// order). A SIMD kernel (Highway, dynamic dispatch) and the scalar reference
// write the same bytes; a test compares them on every compiled target.
#pragma once

#include <cstddef>
#include <cstdint>

namespace canopy::npr::regions {

// For i in [0, n): when id[i] < table_size, the 4 bytes at out_rgba + 4i
// become table[id[i]]; other pixels are left as they are.
void resolve_ids(const uint32_t* id, size_t n, const uint32_t* table, uint32_t table_size, uint8_t* out_rgba,
                 bool scalar_reference = false);

void resolve_ids_scalar(const uint32_t* id, size_t n, const uint32_t* table, uint32_t table_size,
                        uint8_t* out_rgba);

// A row of a rasterizer tile (raster::TileView), whose id is valid only
// where prim != 0: ids_out[i] = prim[i] != 0 ? id[i] : 0, and where prim[i]
// != 0 the pixel resolved as resolve_ids does; pixels nothing was drawn on
// are left as they are (a frame starts transparent, so the sky costs no
// lookup). Returns whether some ids_out[i] == `watch` (the palette
// branches' id, painted apart), so rows without one skip that pass.
bool resolve_tile_row(const uint32_t* id, const uint32_t* prim, size_t n, const uint32_t* table,
                      uint32_t table_size, uint8_t* out_rgba, uint32_t* ids_out, uint32_t watch,
                      bool scalar_reference = false);
bool resolve_tile_row_scalar(const uint32_t* id, const uint32_t* prim, size_t n, const uint32_t* table,
                             uint32_t table_size, uint8_t* out_rgba, uint32_t* ids_out, uint32_t watch);

} // namespace canopy::npr::regions
