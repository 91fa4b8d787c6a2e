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

// The triangles of one row of covered pixels, for the SIMD interpolation
// (interpolate_simd): pixels in groups of L (the vector's lanes); slot k's
// triangle is table entry `tix[k]` of its group, stored at position
// group start + tix[k] of the field arrays.
struct InterpTable {
    // Flip: 1 where the normal is negated (a two-sided material's back face), else 0.
    // The material's fields (from Kr on) are filled only when the triangles'
    // materials differ or are textured (material_simd reads them).
    // clang-format off
    enum Field { P0x, P0y, P0z, P1x, P1y, P1z, P2x, P2y, P2z,
                 N0x, N0y, N0z, N1x, N1y, N1z, N2x, N2y, N2z, Flip,
                 Kr, Kg, Kb, Sr, Sg, Sb, Shin, U0, V0, U1, V1, U2, V2, kFields };
    // clang-format on
    alignas(64) float f[kFields][kShadeRow];
    alignas(64) int32_t tex[kShadeRow]; // each entry's texture, -1 = none
    alignas(64) int32_t tix[kShadeRow];
    int32_t entry_at[kShadeRow];                    // where each entry goes in the field arrays ...
    uint32_t entry_prim[kShadeRow];                 // ... and its G-buffer prim
    alignas(64) float b1[kShadeRow], b2[kShadeRow]; // each slot's barycentrics
};

// The lanes of the vectors interpolate_simd uses (the group size of InterpTable).
int interpolate_lanes();
// Slots [0, n) of the row: the normal and position of each pixel, with
// gather_row's operations in its order.
void interpolate_simd(const InterpTable& t, ShadeRow& row, int n);
// Slots [0, n) of the row: the diffuse colour (times the bilinear texel of
// the interpolated uv, where the entry is textured), specular colour and
// exponent of each pixel, with gather_row's and sample_bilinear's operations
// in their order. The texels themselves are fetched lane by lane (textures
// differ by lane, and a wrap's indices are integer rules).
void material_simd(const InterpTable& t, const Mesh& mesh, ShadeRow& row, int n);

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

// One Phong pass's inputs, prepared once: lights, background bytes, and the
// one untextured material every triangle has, if so (its colours are then
// filled once per run of pixels, not per pixel).
struct PhongPass {
    const Mesh* mesh = nullptr;
    LightingSetup ls{};
    uint32_t background = 0;        // RGBA bytes of empty pixels
    uint8_t background_row[64 * 4]; // 64 of them, for copying a run at once
    const Material* uniform = nullptr;
    bool scalar_reference = false;
    int lanes = 1;                  // interpolate_lanes()
    std::span<const uint32_t> flat; // ShadeOptions::flat_colours
};
PhongPass prepare_phong(const ClipMesh& cm, const LightSet& lights, const ShadeOptions& opt);

// Shades `rows` rows of n pixels from their G-buffer entries (prim, b1, b2,
// rows `stride` entries apart) into `out` (RGBA, rows `out_stride` bytes
// apart): shade_phong's per-pixel work, for the G-buffer's bands and for a
// tile's rows alike (render_phong), so both give the same bytes.
void shade_rows(const PhongPass& pass, const uint32_t* prim, const float* b1, const float* b2, size_t stride,
                int n, int rows, uint8_t* out, size_t out_stride);

// Lights pixels [0, n) of the row: fills r, g, b.
void light_row_scalar(const LightingSetup& ls, ShadeRow& row, int n);
void light_row_simd(const LightingSetup& ls, ShadeRow& row, int n);
// The same, then every pixel to bytes (to_u8 of r, g, b and alpha 255) in rgba.
void light_row_simd_rgba(const LightingSetup& ls, ShadeRow& row, int n);

} // namespace canopy::raster::detail
