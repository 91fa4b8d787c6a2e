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

} // namespace canopy::raster
