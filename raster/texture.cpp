#include "raster/texture.hpp"

#include <cmath>
#include <cstring>

namespace canopy::raster {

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
    uint32_t q[4];
    bilinear_texels(tex, int64_t(x0f), int64_t(y0f), q);
    uint8_t p00[4], p10[4], p01[4], p11[4];
    std::memcpy(p00, &q[0], 4);
    std::memcpy(p10, &q[1], 4);
    std::memcpy(p01, &q[2], 4);
    std::memcpy(p11, &q[3], 4);
    float c[4];
    for (int k = 0; k < 4; ++k) {
        float top = float(p00[k]) * (1.0f - fx) + float(p10[k]) * fx;
        float bottom = float(p01[k]) * (1.0f - fx) + float(p11[k]) * fx;
        c[k] = (top * (1.0f - fy) + bottom * fy) * (1.0f / 255.0f);
    }
    return {c[0], c[1], c[2], c[3]};
}

} // namespace canopy::raster
