// npr/animate/keyframes: Dudley & Grimm §5 for the blob style. A full blob
// frame's abstract data (blobs::BlobShape per group: control points,
// centre, regional centres, depth, visibility) is computed at keyframes,
// every `every` frames (keyframe k at shot frame k * every); a frame in
// between takes it from the keyframes around it.
//
// Frame f lies in segment i = f / every at u = (f - i * every) / every and
// uses keyframes i-1, i, i+1, i+2 (index -1 is keyframe 0 again). Each
// group's control points, centre, regional centres (kept relative to the
// blob's size: offset from the centre over the mean control-point radius)
// and depth follow the uniform cubic B-spline over those four keyframes
// (the weights of blobs::bspline_weights(u)), so they move with C2
// continuity and never jump at a keyframe; a keyframe's own frame shows the
// spline's value there, (K[i-1] + 4 K[i] + K[i+1]) / 6. A group missing
// from some of the four (off screen) takes the visible ones, renormalised,
// and the sum of their weights as its opacity: it fades in and out over
// about two segments instead of popping.
// Painter's order in segment i is keyframe i+1's (depth, ties by id); a
// pair whose order differs between keyframes i and i+1 and whose outlines
// are near each other is cross-faded with s = u (Fig. 6), so the swap is
// spread over the segment's frames.
// Everything is a pure function of the four keyframes and f.
#pragma once

#include <array>
#include <vector>

#include "npr/blobs/blob_shape.hpp"

namespace canopy::npr::animate {

struct KeySpan {
    std::array<int, 4> keys{}; // keyframe indices i-1 (at least 0), i, i+1, i+2
    int segment = 0;           // i
    float u = 0.0f;            // position in the segment, [0, 1)
};

// every >= 1, frame >= 0.
KeySpan key_span(int frame, int every);

// One group's shape at u from its shapes in the four keyframes.
blobs::BlobShape interpolate_shape(const std::array<const blobs::BlobShape*, 4>& keys, float u);

// The plan of one frame from the four keyframes' shapes (each parallel to
// the scene's leafy groups).
blobs::FramePlan plan_frame(const std::array<const std::vector<blobs::BlobShape>*, 4>& keys, float u);

} // namespace canopy::npr::animate
