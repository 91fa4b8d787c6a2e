#include "raster/texture.hpp"

#include <cmath>

namespace canopy::raster {
namespace {

int wrap_index(int64_t i, int n, Wrap wrap) {
    if (wrap == Wrap::Clamp) return int(i < 0 ? 0 : (i >= n ? n - 1 : i));
    int64_t m = i % n;
    return int(m < 0 ? m + n : m);
}

} // namespace

Texel sample_bilinear(const Texture& tex, float u, float v) {
    if (!std::isfinite(u) || !std::isfinite(v)) u = v = 0.0f;
    // Keep coordinates where float still has sub-texel precision; a repeat
    // wrap makes this lossless in effect, a clamp is already saturated.
    const float lim = 1 << 20;
    u = u < -lim ? -lim : (u > lim ? lim : u);
    v = v < -lim ? -lim : (v > lim ? lim : v);
    const float fu = u * float(tex.width) - 0.5f;
    const float fv = (1.0f - v) * float(tex.height) - 0.5f;
    const float x0f = std::floor(fu), y0f = std::floor(fv);
    const float fx = fu - x0f, fy = fv - y0f;
    const int64_t x0 = int64_t(x0f), y0 = int64_t(y0f);
    // Both texels inside the texture (the common case): no wrapping to do,
    // which the general rule would also give (it costs two integer divisions).
    const bool in_x = x0 >= 0 && x0 + 1 < tex.width, in_y = y0 >= 0 && y0 + 1 < tex.height;
    const int xa = in_x ? int(x0) : wrap_index(x0, tex.width, tex.wrap);
    const int xb = in_x ? int(x0) + 1 : wrap_index(x0 + 1, tex.width, tex.wrap);
    const int ya = in_y ? int(y0) : wrap_index(y0, tex.height, tex.wrap);
    const int yb = in_y ? int(y0) + 1 : wrap_index(y0 + 1, tex.height, tex.wrap);
    const uint8_t* px = tex.rgba.data();
    const uint8_t* p00 = px + (size_t(ya) * size_t(tex.width) + size_t(xa)) * 4;
    const uint8_t* p10 = px + (size_t(ya) * size_t(tex.width) + size_t(xb)) * 4;
    const uint8_t* p01 = px + (size_t(yb) * size_t(tex.width) + size_t(xa)) * 4;
    const uint8_t* p11 = px + (size_t(yb) * size_t(tex.width) + size_t(xb)) * 4;
    float c[4];
    for (int k = 0; k < 4; ++k) {
        float top = float(p00[k]) * (1.0f - fx) + float(p10[k]) * fx;
        float bottom = float(p01[k]) * (1.0f - fx) + float(p11[k]) * fx;
        c[k] = (top * (1.0f - fy) + bottom * fy) * (1.0f / 255.0f);
    }
    return {c[0], c[1], c[2], c[3]};
}

} // namespace canopy::raster
