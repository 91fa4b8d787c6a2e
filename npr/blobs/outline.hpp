// npr/blobs/outline: the blob's edge line, thicker on one side (Dudley &
// Grimm §4.2.2: "when the edge is to the left of a blob image pixel, the
// outline is drawn wider", which gives a feeling of depth).
//
// For each polygon edge (spline samples i, i+1) with outward normal n, the
// width is thin + (wide - thin) * max(0, n . dir) at the edge's middle; the
// widths at the polygon's points are the mean of their two edges', and vary
// linearly along each edge, so the line swells smoothly. A pixel centre q at
// distance d from an edge (at parameter t along it) gets ink
//   inside the polygon:  clamp(w(t) + 0.5 - d, 0, 1)
//   outside:             clamp(0.5 - d, 0, 1)    (a one-pixel soft fringe)
// and keeps the largest over all edges. Each edge only visits the pixels of
// its box grown by its width, so the cost follows the outline's length.
// The SIMD kernel (pixels of a row in lanes) gives the scalar bits.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace canopy::npr::blobs {

struct OutlineStyle {
    float thin = 1.0f;
    float wide = 3.5f;
    glm::vec2 direction{-1.0f, 0.0f}; // screen, y DOWN, unit
};

// Edge widths at each polygon point (see above).
std::vector<float> outline_widths(std::span<const glm::vec2> polygon, const OutlineStyle& style);
// The same into `out`, with the edges' widths in `edge`.
void outline_widths(std::span<const glm::vec2> polygon, const OutlineStyle& style, std::vector<float>& out,
                    std::vector<float>& edge);

// What outline_ink works in, kept by a caller inking blob after blob so that
// it allocates nothing once the buffers have grown.
struct OutlineScratch {
    std::vector<uint8_t> inside; // padded for whole SIMD vectors
    std::vector<float> widths, edge;
};

// ink: width*height, set to the outline's coverage; `inside` from fill_polygon.
void outline_ink(std::span<const glm::vec2> polygon, const std::vector<uint8_t>& inside, int width,
                 int height, const OutlineStyle& style, std::vector<float>& ink,
                 bool scalar_reference = false, OutlineScratch* scratch = nullptr);

namespace detail {
struct OutlineEdge {
    float ax, ay, bx, by, wa, wb;
};
// Ink of one edge over pixels [x0, x1) of row y.
void outline_row_scalar(const OutlineEdge& e, const uint8_t* inside, float* ink, int y, int x0, int x1);
void outline_row_simd(const OutlineEdge& e, const uint8_t* inside, float* ink, int y, int x0, int x1);
} // namespace detail

} // namespace canopy::npr::blobs
