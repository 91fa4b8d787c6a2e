// raster/shade_phong: the per-pixel inputs of Phong lighting, gathered from
// the G-buffer into rows of plain arrays so the lighting itself is a SIMD loop
// (shade_phong_simd.cpp) beside its scalar reference (shade_phong.cpp).
#pragma once

#include <cstdint>

#include "raster/limits.hpp"
#include "raster/shade.hpp"

namespace canopy::raster::detail {

inline constexpr int kShadeRow = 64 + 16; // a tile row, padded for the widest vector

// Structure of arrays for one row of pixels.
struct ShadeRow {
    alignas(64) float nx[kShadeRow], ny[kShadeRow], nz[kShadeRow]; // interpolated normal (not unit)
    alignas(64) float px[kShadeRow], py[kShadeRow], pz[kShadeRow]; // world position
    alignas(64) float kr[kShadeRow], kg[kShadeRow], kb[kShadeRow]; // diffuse colour (x texture)
    alignas(64) float sr[kShadeRow], sg[kShadeRow], sb[kShadeRow]; // specular colour
    alignas(64) float shin[kShadeRow];                             // Phong exponent
    alignas(64) float r[kShadeRow], g[kShadeRow], b[kShadeRow];    // result
    alignas(64) uint32_t rgba[kShadeRow];                          // result as to_u8 bytes, alpha 255
};

// A light prepared once per pass: directional vectors normalised.
struct PreparedLight {
    bool point;
    float x, y, z;    // unit direction toward the light, or its position
    float cr, cg, cb; // colour
    float diffuse, specular;
};

struct LightingSetup {
    float ambient_r, ambient_g, ambient_b;
    bool orthographic;
    float ex, ey, ez; // eye position (perspective) or unit direction toward the eye (orthographic)
    int count;
    PreparedLight lights[limits::kMaxLights];
};

// Lights pixels [0, n) of the row: fills r, g, b.
void light_row_scalar(const LightingSetup& ls, ShadeRow& row, int n);
void light_row_simd(const LightingSetup& ls, ShadeRow& row, int n);
// The same, then every pixel to bytes (to_u8 of r, g, b and alpha 255) in rgba.
void light_row_simd_rgba(const LightingSetup& ls, ShadeRow& row, int n);

} // namespace canopy::raster::detail
