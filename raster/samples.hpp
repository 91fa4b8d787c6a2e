// raster/samples: where the samples of a multisampled draw lie in a pixel.
//
// Multisampling covers each pixel at 1, 4, 8 or 16 fixed points and keeps a
// depth and a triangle per point; shading then runs once per pixel for each
// distinct triangle among its samples, and the resolve averages the samples'
// colours in integers. The points are the usual rotated-grid / sparse
// patterns (those of Direct3D's standard sample positions), in 1/16 pixel
// from the pixel centre, so each is a whole number of the rasterizer's
// sub-pixel steps (1/256): covering a sample is covering the pixel centre of
// the same triangle moved by a whole number of sub-pixels. Coverage stays
// exact integer arithmetic with the top-left rule, so two triangles sharing
// an edge cover every sample exactly once, and the bytes are the same on
// every machine.
#pragma once

#include <cstdint>
#include <span>

namespace canopy::raster {

struct SampleOffset {
    int x, y; // 1/16 pixel from the pixel centre, in -8 .. 7
};

// The pattern of a draw with `samples` samples (1, 4, 8 or 16); empty for
// any other count. One sample is the pixel centre.
std::span<const SampleOffset> sample_pattern(int samples);

// Whether `samples` is a count a draw takes (1, 4, 8 or 16).
inline bool valid_sample_count(int samples) {
    return samples == 1 || samples == 4 || samples == 8 || samples == 16;
}

// The resolve of one pixel's samples, in integers. Colours are straight
// (not premultiplied) RGBA8, as images are: the resolved alpha is the
// samples' mean alpha and the colour their alpha-weighted mean, both
// rounded, so an edge over a transparent background keeps the triangle's
// colour with a fractional alpha, and over an opaque one (every alpha 255)
// the colour is the plain mean (sum + S/2) / S. Add each distinct colour with
// the number of samples that hold it; every sample of the pixel must be added
// (an empty one as the background's colour).
struct SampleSum {
    uint32_t alpha = 0;
    uint32_t weighted[3] = {0, 0, 0};
    void add(const uint8_t* rgba, uint32_t count) {
        const uint32_t w = uint32_t(rgba[3]) * count;
        alpha += w;
        for (int c = 0; c < 3; ++c) weighted[c] += uint32_t(rgba[c]) * w;
    }
    void resolve(uint32_t samples, uint8_t* out) const {
        if (alpha == 255u * samples && (samples & (samples - 1)) == 0) {
            // Every sample opaque (the common case): the rule below is the
            // plain mean (sum + S/2) / S, each weighted sum exactly 255 x
            // the colour sum, so a shift and a multiply instead of four
            // divisions. The same bytes.
            int shift = 0;
            while ((1u << shift) < samples) ++shift;
            out[3] = 255;
            for (int c = 0; c < 3; ++c) out[c] = uint8_t((weighted[c] / 255u + samples / 2) >> shift);
            return;
        }
        out[3] = uint8_t((alpha + samples / 2) / samples);
        for (int c = 0; c < 3; ++c) out[c] = alpha ? uint8_t((weighted[c] + alpha / 2) / alpha) : 0;
    }
};

// A resolved pixel `s` (straight alpha) laid over `d`, in integers: each
// colour (s * a + d * (255 - a) + 127) / 255 and alpha a + d.a * (1 - a)
// alike, so a fully covered pixel replaces d and an empty one keeps it.
inline void blend_over(const uint8_t* s, uint8_t* d) {
    const uint32_t a = s[3];
    for (int c = 0; c < 3; ++c) d[c] = uint8_t((uint32_t(s[c]) * a + uint32_t(d[c]) * (255 - a) + 127) / 255);
    d[3] = uint8_t((a * 255 + uint32_t(d[3]) * (255 - a) + 127) / 255);
}

// `s` over `d`, both straight alpha, `d` possibly transparent too (two
// partly covered layers), in integers: alpha a_s + a_d (1 - a_s), colour the
// mean of the two weighted by a_s and a_d (1 - a_s), rounded. Over an
// opaque `d` these are blend_over's bytes.
inline void over_straight(const uint8_t* s, uint8_t* d) {
    const uint32_t ws = uint32_t(s[3]) * 255, wd = uint32_t(d[3]) * (255 - s[3]);
    const uint32_t total = ws + wd;
    if (total == 0) {
        d[0] = d[1] = d[2] = d[3] = 0;
        return;
    }
    for (int c = 0; c < 3; ++c)
        d[c] = uint8_t((uint32_t(s[c]) * ws + uint32_t(d[c]) * wd + total / 2) / total);
    d[3] = uint8_t((total + 127) / 255);
}

} // namespace canopy::raster
