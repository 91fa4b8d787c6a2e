#include "plant/bark_leaf_textures.hpp"

#include <algorithm>
#include <string>

#include "plant/limits.hpp"

namespace canopy::plant {

namespace {

uint32_t hash(uint32_t x, uint32_t y, uint32_t seed) {
    uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

float unit(uint32_t h) {
    return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

// Value noise with smoothstep, periodic with period `period` cells.
float noise(float x, float y, int period, uint32_t seed) {
    int xi = static_cast<int>(x), yi = static_cast<int>(y);
    float fx = x - static_cast<float>(xi), fy = y - static_cast<float>(yi);
    auto at = [&](int a, int b) {
        return unit(hash(static_cast<uint32_t>(((a % period) + period) % period),
                         static_cast<uint32_t>(((b % period) + period) % period), seed));
    };
    float sx = fx * fx * (3.0f - 2.0f * fx), sy = fy * fy * (3.0f - 2.0f * fy);
    float a = at(xi, yi) + (at(xi + 1, yi) - at(xi, yi)) * sx;
    float b = at(xi, yi + 1) + (at(xi + 1, yi + 1) - at(xi, yi + 1)) * sx;
    return a + (b - a) * sy;
}

uint8_t to_byte(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return static_cast<uint8_t>(v * 255.0f + 0.5f);
}

Status check_size(int size) {
    if (size < 4 || size > limits::kMaxTextureSize)
        return make_error(ErrorKind::InvalidInput, "texture size " + std::to_string(size) +
                                                       " is outside 4.." +
                                                       std::to_string(limits::kMaxTextureSize));
    return {};
}

} // namespace

Result<raster::Texture> make_bark_texture(int size, uint64_t seed) {
    if (Status s = check_size(size); !s) return s.error();
    raster::Texture t;
    t.width = t.height = size;
    t.rgba.resize(static_cast<size_t>(size) * size * 4);
    uint8_t* px = t.rgba.mutable_data();
    uint32_t s32 = static_cast<uint32_t>(seed ^ (seed >> 32));
    const float inv = 1.0f / static_cast<float>(size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            float u = static_cast<float>(x) * inv, v = static_cast<float>(y) * inv;
            // Ridges: noise stretched along v (the branch axis), 8 across.
            float ridge =
                noise(u * 8.0f, v * 2.0f, 8, s32) * 0.65f + noise(u * 16.0f, v * 4.0f, 16, s32 + 1) * 0.35f;
            float furrow = ridge < 0.42f ? (0.42f - ridge) * 2.0f : 0.0f;
            float grain = noise(u * 32.0f, v * 32.0f, 32, s32 + 2);
            float l = 0.30f + 0.35f * ridge - 0.45f * furrow + 0.08f * (grain - 0.5f);
            size_t o = (static_cast<size_t>(y) * size + x) * 4;
            px[o + 0] = to_byte(l * 1.00f + 0.05f);
            px[o + 1] = to_byte(l * 0.82f + 0.03f);
            px[o + 2] = to_byte(l * 0.66f + 0.02f);
            px[o + 3] = 255;
        }
    }
    return t;
}

Result<raster::Texture> make_leaf_texture(int size, uint64_t seed) {
    if (Status s = check_size(size); !s) return s.error();
    raster::Texture t;
    t.width = t.height = size;
    t.wrap = raster::Wrap::Clamp;
    t.rgba.resize(static_cast<size_t>(size) * size * 4);
    uint8_t* px = t.rgba.mutable_data();
    uint32_t s32 = static_cast<uint32_t>(seed ^ (seed >> 32)) + 17u;
    const float inv = 1.0f / static_cast<float>(size);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            float u = (static_cast<float>(x) + 0.5f) * inv;
            float v = 1.0f - (static_cast<float>(y) + 0.5f) * inv; // row 0 is the top (the tip)
            float across = u - 0.5f;                               // -0.5..0.5, 0 on the midrib
            float a = across < 0.0f ? -across : across;
            float midrib = a < 0.015f ? 1.0f : (a < 0.03f ? (0.03f - a) / 0.015f : 0.0f);
            // Side veins leave the midrib at ~45 degrees toward the tip, every 1/7 of the length.
            float phase = (v - a * 0.9f) * 7.0f;
            float fr = phase - static_cast<float>(static_cast<int>(phase >= 0 ? phase : phase - 1.0f));
            float d = fr < 0.5f ? fr : 1.0f - fr;
            float vein =
                (d < 0.05f && a > 0.03f && a < 0.45f) ? (0.05f - d) * 20.0f * (1.0f - a * 1.6f) : 0.0f;
            float mottle = noise(u * 12.0f, v * 12.0f, 12, s32);
            float edge = a * 2.0f; // 0 at the midrib, 1 at the edge
            float g = 0.42f + 0.10f * edge + 0.10f * (mottle - 0.5f) + 0.18f * midrib + 0.10f * vein;
            size_t o = (static_cast<size_t>(y) * size + x) * 4;
            px[o + 0] = to_byte(g * 0.45f + 0.02f);
            px[o + 1] = to_byte(g * 1.05f + 0.05f);
            px[o + 2] = to_byte(g * 0.35f);
            px[o + 3] = 255;
        }
    }
    return t;
}

glm::vec3 average_colour(const raster::Texture& texture) {
    // Weighted by alpha: a leaf card's transparent texels are not leaf (their
    // colour, often black or white, would grey the wash). Integer sums, so an
    // opaque texture gives exactly the plain mean; a wholly transparent one
    // falls back to it.
    uint64_t sum[3] = {0, 0, 0}, weighted[3] = {0, 0, 0}, alpha = 0;
    size_t n = static_cast<size_t>(texture.width) * texture.height;
    if (n == 0 || texture.rgba.size() < n * 4) return glm::vec3(0.0f);
    for (size_t i = 0; i < n; ++i) {
        const uint64_t a = texture.rgba[i * 4 + 3];
        alpha += a;
        for (int c = 0; c < 3; ++c) {
            sum[c] += texture.rgba[i * 4 + c];
            weighted[c] += texture.rgba[i * 4 + c] * a;
        }
    }
    if (alpha == 0) {
        const double d = 255.0 * static_cast<double>(n);
        return glm::vec3(static_cast<float>(sum[0] / d), static_cast<float>(sum[1] / d),
                         static_cast<float>(sum[2] / d));
    }
    const double d = 255.0 * static_cast<double>(alpha);
    return glm::vec3(static_cast<float>(weighted[0] / d), static_cast<float>(weighted[1] / d),
                     static_cast<float>(weighted[2] / d));
}

} // namespace canopy::plant
