// raster/texture: bilinear sampling with repeat or clamp, the one sampler of
// Canopy (coverage cutouts and shading read textures the same way).
#pragma once

#include <cstdint>
#include <cstring>

#include "raster/mesh.hpp"

namespace canopy::raster {

struct Texel {
    float r, g, b, a; // in [0, 1]
};

// uv (0,0) is the bottom-left corner of the image; texel centres at +0.5.
// Non-finite uvs sample the texel at (0, 0).
Texel sample_bilinear(const Texture& tex, float u, float v);

namespace detail {
// A texel index outside [0, n) by the wrap rule.
inline int wrap_index(int64_t i, int n, Wrap wrap) {
    if (wrap == Wrap::Clamp) return int(i < 0 ? 0 : (i >= n ? n - 1 : i));
    int64_t m = i % n;
    return int(m < 0 ? m + n : m);
}
} // namespace detail

// The four texels sample_bilinear weighs for the texel-grid corner (x0, y0)
// (the floor of its scaled coordinates), wrapped by the texture's rule, as
// RGBA bytes: top-left, top-right, bottom-left, bottom-right. The SIMD
// shading (material_simd) fetches with it, so both index alike.
inline void bilinear_texels(const Texture& tex, int64_t x0, int64_t y0, uint32_t out[4]) {
    // Both texels inside the texture (the common case): no wrapping to do,
    // which the general rule would also give (it costs two integer divisions).
    const bool in_x = x0 >= 0 && x0 + 1 < tex.width, in_y = y0 >= 0 && y0 + 1 < tex.height;
    const int xa = in_x ? int(x0) : detail::wrap_index(x0, tex.width, tex.wrap);
    const int xb = in_x ? int(x0) + 1 : detail::wrap_index(x0 + 1, tex.width, tex.wrap);
    const int ya = in_y ? int(y0) : detail::wrap_index(y0, tex.height, tex.wrap);
    const int yb = in_y ? int(y0) + 1 : detail::wrap_index(y0 + 1, tex.height, tex.wrap);
    const uint8_t* px = tex.rgba.data();
    std::memcpy(&out[0], px + (size_t(ya) * size_t(tex.width) + size_t(xa)) * 4, 4);
    std::memcpy(&out[1], px + (size_t(ya) * size_t(tex.width) + size_t(xb)) * 4, 4);
    std::memcpy(&out[2], px + (size_t(yb) * size_t(tex.width) + size_t(xa)) * 4, 4);
    std::memcpy(&out[3], px + (size_t(yb) * size_t(tex.width) + size_t(xb)) * 4, 4);
}

} // namespace canopy::raster
