// npr/blobs/outline_fit: the shrink-wrapped points moved so the blob's
// outline holds its group's leaves (BlobOptions::outline_fit = Leaves).
//
// The paper's shrink-wrap (§4.2.1b) loses about a third of a group's leaf
// pixels on the default tree, measured at 256x256 over its 21 groups
// (tests/npr_blobs/outline_fit_test.cpp): 19 points because a point moving
// 20 % of its distance per step stops at the first covered pixel it lands on,
// often deep inside the group after jumping over the leaves further out; 13
// points in the gaps between the 20 rays; 3 to 4 because the B-spline lies
// inside its control points. So, in two steps:
//
// 1. outermost_points: each landed point moves back out along its own ray to
//    the outermost covered pixel on it (the ray from the start circle to the
//    centre sampled every kOutermostStep pixels; never inward of the paper's
//    point). A point that met no leaf stays at the centre.
// 2. fit_to_leaves: while a covered pixel's centre lies outside the closed
//    curve (fill_polygon's rule), the curve is pushed out at that pixel: the
//    last crossing of the ray from the centre through the pixel is found on
//    the polygon, and the two middle control points of its span move out
//    along their own rays by the radial gap to kFitMargin past the pixel
//    centre, divided by their weight at the crossing. Each point takes the
//    largest push asked of it; a pass runs over every outside pixel before
//    any point moves; at most kMaxFitPasses passes.
//
// The points keep their rays and their count, so point k is still the same
// side of the blob (animation keyframes interpolate them) and the curve is
// still the chosen smooth spline: a leaf sticking out becomes a rounded lobe
// over a few spans, not a spike. Scalar, double where it measures, in a
// fixed order: the same bits everywhere.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "npr/blobs/bspline.hpp"
#include "npr/blobs/shrink_wrap.hpp"
#include "npr/common/polygon.hpp"

namespace canopy::npr::blobs {

// How the outline meets the leaves: the paper's shrink-wrap as it is, or
// moved so every leaf pixel of the group is inside (the steps above).
enum class OutlineFit : uint8_t { Paper, Leaves };

inline constexpr float kOutermostStep = 0.25f; // pixels between samples along a ray
inline constexpr double kFitMargin = 1.0;      // pixels past a pixel centre the curve is pushed to
inline constexpr int kMaxFitPasses = 16;

// Step 1, in place on sw (from shrink_wrap over `mask`).
void outermost_points(const CoverageMask& mask, ShrinkWrap& sw);

// Step 2, in place on sw.points; `inside` is scratch (the last pass's fill).
// Returns the covered pixels still outside the curve after the last pass (0
// unless the passes ran out).
size_t fit_to_leaves(const CoverageMask& mask, ShrinkWrap& sw, int samples, OutlineCurve curve,
                     bool scalar_reference, std::vector<uint8_t>& inside);

// What a fit works in, kept by a caller fitting blob after blob so that a
// fit allocates nothing once it has grown (the same points either way).
struct FitScratch {
    std::vector<glm::dvec2> dir, rel;
    std::vector<double> push;
    std::vector<glm::vec2> poly;
    std::vector<int> start, segs, lo, len, at; // the segments binned by direction
    BsplineScratch spline;
    PolygonScratch fill;
};
size_t fit_to_leaves(const CoverageMask& mask, ShrinkWrap& sw, int samples, OutlineCurve curve,
                     bool scalar_reference, std::vector<uint8_t>& inside, FitScratch& scratch);

namespace detail {
// fit_to_leaves as defined: every pixel's ray tested against every segment
// of the polygon, where fit_to_leaves tests only the segments binned by the
// directions they span (the same crossings, found in the same order).
size_t fit_to_leaves_every_segment(const CoverageMask& mask, ShrinkWrap& sw, int samples, OutlineCurve curve,
                                   std::vector<uint8_t>& inside);
} // namespace detail

} // namespace canopy::npr::blobs
