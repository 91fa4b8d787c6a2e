// npr/blobs/shrink_wrap: control points pulled onto a leaf group in image
// space (Dudley & Grimm §4.2.1b, Fig. 4b/5b).
//
// Point k starts at angle 2*pi*k/N from screen +x, turning counter-clockwise
// as seen on screen (toward screen up), on a circle of `radius` around
// `centre`, so the same point index is the same side of the blob in every
// frame. Each step, a point not yet on a covered pixel moves `step` of its
// distance to the centre: p = p + step * (centre - p). A point is on a
// covered pixel when the pixel holding it, (floor(x), floor(y)), is inside
// the mask and covered; it stops there.
// A point whose path meets no covered pixel within limits::kMaxShrinkSteps
// steps (e.g. the centre lies in a gap between two separate parts and the
// ray misses both) is placed at the centre and marked landed = false.
// Float operations in a fixed order; the SIMD kernel (control points in
// lanes) gives the scalar reference's bits on every target.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace canopy::npr::blobs {

struct CoverageMask {
    int width = 0, height = 0;
    std::vector<uint8_t> covered; // width*height, nonzero = covered
    bool at(int x, int y) const {
        return x >= 0 && y >= 0 && x < width && y < height && covered[size_t(y) * size_t(width) + size_t(x)];
    }
};

struct ShrinkWrap {
    glm::vec2 centre{0.0f};
    float radius = 0.0f;
    std::vector<glm::vec2> points; // N control points, in mask pixels
    std::vector<int> steps;        // steps each point took
    std::vector<uint8_t> landed;   // 1 = on a covered pixel, 0 = gave up (at the centre)
};

// Mean of covered pixel centres (the blob centre); (w/2, h/2) when none.
glm::vec2 coverage_centroid(const CoverageMask& mask);

// Smallest radius around `centre` whose circle holds every covered pixel
// (corners included), plus one pixel.
float enclosing_radius(const CoverageMask& mask, glm::vec2 centre);

// Starting point k of n on the circle.
glm::vec2 start_point(glm::vec2 centre, float radius, int k, int n);

ShrinkWrap shrink_wrap(const CoverageMask& mask, glm::vec2 centre, float radius, int points, float step,
                       bool scalar_reference = false);
// The same into `out`, its vectors reused, with the points' coordinates in
// `scratch`: no allocation once both have grown.
void shrink_wrap(const CoverageMask& mask, glm::vec2 centre, float radius, int points, float step,
                 bool scalar_reference, ShrinkWrap& out, std::vector<float>& scratch);

namespace detail {
// Moves points [0, n) of xs/ys (in place) until they land; writes steps and
// landed. The kernels behind shrink_wrap.
void shrink_points_scalar(const CoverageMask& mask, float cx, float cy, float step, float* xs, float* ys,
                          int* steps, uint8_t* landed, int n);
void shrink_points_simd(const CoverageMask& mask, float cx, float cy, float step, float* xs, float* ys,
                        int* steps, uint8_t* landed, int n);
} // namespace detail

} // namespace canopy::npr::blobs
