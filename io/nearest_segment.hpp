// io/nearest_segment: which branch segment a leaf hangs on (io/mesh_tree),
// found through a grid instead of against every segment.
//
// A detailed tree mesh has tens of thousands of leaf cards and thousands of
// inferred segments; comparing every pair (the rule's definition) costs
// leaves x segments. The grid gives exactly the brute-force answer, the
// segment of least point-to-centreline distance and the lowest index among
// equals, in time that grows with the leaves: each segment is registered in
// the cells of points sampled along it every quarter cell, and a query
// searches rings of cells outward until no unseen segment can be as near as
// the best one found (a lower bound that allows for the sampling and for
// rounding), so no segment that could win is ever skipped.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "plant/tree_model.hpp"

namespace canopy::io {

// Distance from p to the segment's centreline [start, end]; the closest point
// and its distance from the start along the segment, when asked for.
double point_segment(const glm::dvec3& p, const plant::Segment& s, glm::dvec3* closest, double* along);

struct SegmentGrid {
    glm::dvec3 lo{0.0};
    double cell = 1.0;
    int nx = 1, ny = 1, nz = 1;
    std::vector<uint32_t> offset; // CSR: cell c holds ids[offset[c] .. offset[c + 1]), ascending
    std::vector<uint32_t> ids;
};

// At most kMaxGridSide cells a side and about two cells per segment.
inline constexpr int kMaxGridSide = 128;
SegmentGrid build_segment_grid(std::span<const plant::Segment> segments);

struct Nearest {
    int32_t segment = -1; // -1: no segments
    double distance = 0.0;
    glm::dvec3 closest{0.0};
    double along = 0.0;
};

// The brute-force rule's answer for p. `seen` is scratch (one entry per
// segment, kept between calls); `work`, when given, grows by the cells and
// segments the query visited (for a caller's limit).
Nearest nearest_segment(const SegmentGrid& grid, std::span<const plant::Segment> segments,
                        const glm::dvec3& p, std::vector<uint32_t>& seen, uint64_t* work = nullptr);

// The rule itself: every segment compared, the first of least distance.
Nearest nearest_segment_brute(std::span<const plant::Segment> segments, const glm::dvec3& p);

} // namespace canopy::io
