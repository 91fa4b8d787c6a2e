// npr/blobs/limits: the fixed bounds of the blob style, together, with reasons.
#pragma once

namespace canopy::npr::blobs::limits {

// Control points of a shrink-wrap. The paper uses 10-30; beyond a few
// hundred the outline follows single pixels and the spline stops smoothing.
inline constexpr int kMaxControlPoints = 512;

// Polygon points per B-spline span: 64 is far below a pixel per point for
// any blob, and bounds the outline's cost (points x pixels of stamp).
inline constexpr int kMaxSplineSamples = 64;

// Steps a control point takes toward the centre before it gives up. With a
// step of 0.2 the distance shrinks by 0.8^n: after 64 steps to 6e-7 of the
// circle's radius, well below a pixel for any target size we accept.
inline constexpr int kMaxShrinkSteps = 64;

// Cells of the blob height field per side (paper: "a 10 by 10 unit mesh").
inline constexpr int kHeightFieldCells = 10;

// Outline widths in pixels.
inline constexpr float kMaxOutlineWidth = 64.0f;

// A blob's outline is at most this share of its mean radius (the control
// points' mean distance from its centre) wide. A group of one or two leaves
// (a leaf on a limb thicker than the division diameter) makes a blob a few
// pixels across, which the frame's outline widths would ink solid black; a
// blob of the paper's size (tens of pixels) never meets the bound.
inline constexpr float kOutlineShareOfRadius = 0.25f;

} // namespace canopy::npr::blobs::limits
