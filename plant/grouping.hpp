// plant/grouping: the blob paper's leaf groups (Dudley & Grimm §3.1).
//
// A blob is drawn per leaf group, and the thick branches ("structure") are
// drawn as geometry, so every leaf and every branch segment must land in
// exactly one of the two, with an id the renderer can put in its id buffer.
//
// The paper walks L-studio's output (branches in the order they were
// generated) and starts a new group each time a branch's diameter crosses
// below the division diameter. On the tree this is:
//   - a segment whose carried diameter is >= the division diameter is
//     structure. The carried diameter is the largest diameter (2 *
//     radius_start) of the segment and every segment after it on its
//     branches: a branch is at least as thick as what it carries (the pipe
//     model). On a grown tree, thinning toward its tips, it is the segment's
//     own; on a mesh whose radii are inferred, and noisy, it keeps a thin
//     ring of a trunk from cutting the structure in two;
//   - a thinner segment whose parent is structure (or that has no parent) is
//     where the diameter crosses below: it starts a new group, and every
//     segment below it belongs to that group;
//   - a leaf belongs to the group of its parent segment; leaves that hang
//     directly on a structure segment form one group per such segment
//     (root_on_structure = true), leaves with no parent segment one group.
// Ids: groups are numbered 1..G in the order their root segment (or leaf)
// comes in the model (= generation order of the string), then structure
// segments G+1..G+S in segment order. 0 is never used (it means "empty").
#pragma once

#include <cstdint>
#include <vector>

#include "plant/tree_model.hpp"

namespace canopy::plant {

struct LeafGroup {
    uint32_t id = 0;
    int32_t root_segment = -1; // where the diameter crossed below; -1 = leaves without a parent
    bool root_on_structure =
        false;          // the group is the leaves hanging directly on structure segment root_segment
    int generation = 1; // of the root segment (1 when there is none)
    std::vector<uint32_t> segments; // thin segments in the group, in model order
    std::vector<uint32_t> leaves;   // in model order
    glm::dvec3 centre{0.0};         // mean leaf position (the root segment's end when it has no leaves)
    Bounds bounds;                  // leaf positions and thin segment ends
};

struct Grouping {
    double division_diameter = 0.0;
    std::vector<LeafGroup> groups;
    std::vector<uint32_t> structure;       // structure segments, in model order
    std::vector<uint32_t> segment_id;      // per segment: its group's id, or its own structure id
    std::vector<int32_t> segment_group;    // per segment: index into groups, -1 = structure
    std::vector<int32_t> leaf_group;       // per leaf: index into groups
    uint32_t id_count = 0;                 // ids used: 1..id_count
    std::vector<uint32_t> leaf_id() const; // per leaf: its group's id
};

Grouping group_leaves(const TreeModel& model, double division_diameter);

// Per segment, its carried diameter (above).
std::vector<double> carried_diameters(const TreeModel& model);

// A division diameter relative to the tree's own size, for trees that bring
// none (meshes, L-system files; presets have their own): this fraction of
// its thickest branch diameter. 0.35 is the default tree's own choice (0.12
// of 0.34), and puts the division between the first and second branch
// levels of most trees. 0 for a tree without segments.
inline constexpr double kDefaultDivisionFraction = 0.35;
double default_division_diameter(const TreeModel& model);

// Sets every group's centre and bounds from `model`'s positions (group_leaves
// does; a tree posed by the wind, plant/wind.hpp, moves them).
void place_groups(Grouping& grouping, const TreeModel& model);

// Groups with at least one leaf (those a blob is drawn for).
size_t leafy_group_count(const Grouping& grouping);

} // namespace canopy::plant
