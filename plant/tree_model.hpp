// plant/tree_model: the tree both painterly styles need, whatever grew it.
//
// The turtle (from an L-system) and io/ (from an imported mesh) both produce
// it; grouping, clustering, meshing and the npr passes only read it. It keeps
// the hierarchy the papers use: branch segments with their radius at each
// end, generation (trunk = 1, +1 at each branching), parent and path length
// from the root; leaves with their frame, size, shape and parent branch.
// Plain data in double precision; parents always come before their children
// (an index is never less than its parent's), so one forward pass over the
// arrays visits the tree top-down.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "plant/leaf_shapes.hpp"

namespace canopy::plant {

struct Segment {
    glm::dvec3 start{0.0};
    glm::dvec3 end{0.0};
    double radius_start = 0.0;         // half the turtle's line width when drawn (times the width scale)
    double radius_end = 0.0;           // = radius_start of the segment that continues this axis, if any
    int generation = 1;                // 1 = trunk; +1 inside each '['
    int32_t parent = -1;               // segment drawn last before this one on the turtle's path; -1 = root
    double path_start = 0.0;           // distance along the turtle's path from the root to `start`
    double path_end = 0.0;             // ... to `end`
    glm::dvec3 heading{0.0, 1.0, 0.0}; // turtle frame when drawn (heading = direction of the segment)
    glm::dvec3 left{-1.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 0.0, 1.0};
    int color = 0; // cpfg colour index (';' and ',')

    double length() const { return glm::length(end - start); }
    double diameter() const { return 2.0 * radius_start; }
};

struct Leaf {
    glm::dvec3 position{0.0};          // attachment point (the base of the leaf)
    glm::dvec3 heading{0.0, 1.0, 0.0}; // along the leaf's axis, base to tip
    glm::dvec3 left{-1.0, 0.0, 0.0};   // across the blade
    glm::dvec3 up{0.0, 0.0, 1.0};      // the blade's normal (front side)
    double size = 1.0;                 // base-to-tip length (polygons: largest distance from position)
    LeafShape shape = LeafShape::Ovate;
    uint32_t first_point = 0; // Polygon leaves: their outline in TreeModel::polygon_points
    uint32_t point_count = 0;
    int32_t parent = -1;      // segment it grows from, -1 = none
    int generation = 1;       // the parent segment's generation (the turtle's when there is none)
    double path_length = 0.0; // distance along the branches from the root to `position`
    int color = 0;
};

struct TreeModel {
    std::vector<Segment> segments;
    std::vector<Leaf> leaves;
    std::vector<glm::dvec3> polygon_points; // outlines of Polygon leaves, in order
    int contour_sides = 8;                  // from the view file; the mesher's default
    // Modules the turtle recognised but does not draw (@O, @Gs, ...), with counts.
    std::vector<std::pair<std::string, size_t>> ignored;
};

struct Bounds {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
    bool empty = true;

    // Grows the box to hold p.
    void add(const glm::dvec3& p) {
        if (empty) {
            min = max = p;
            empty = false;
            return;
        }
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
};

// Box around every segment end, leaf position and polygon point (without radii).
Bounds bounds_of(const TreeModel& model);

// Sets each segment's radius_end to the radius_start of the first later
// segment that continues its axis (same generation, parent = it, starting at
// its end), so axes taper smoothly; other segments keep radius_end = radius_start.
void taper_axes(TreeModel& model);

// Index of the segment continuing `s`'s axis (as taper_axes defines it), or -1.
// Computed for all segments at once: result[s].
std::vector<int32_t> axis_continuations(const TreeModel& model);
// The same into `next`, its storage reused.
void axis_continuations(const TreeModel& model, std::vector<int32_t>& next);

} // namespace canopy::plant
