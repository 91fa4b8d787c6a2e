#include "plant/grouping.hpp"

#include <algorithm>
#include <cmath>

namespace canopy::plant {

std::vector<uint32_t> Grouping::leaf_id() const {
    std::vector<uint32_t> ids(leaf_group.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = groups[leaf_group[i]].id;
    return ids;
}

std::vector<double> carried_diameters(const TreeModel& model) {
    const auto& segs = model.segments;
    std::vector<double> d(segs.size());
    for (size_t i = 0; i < segs.size(); ++i) d[i] = segs[i].diameter();
    // Parents come before their children (a parent index not below the
    // child's is no parent), so one backward pass carries every maximum up.
    for (size_t i = segs.size(); i-- > 0;) {
        const int32_t p = segs[i].parent;
        if (p >= 0 && static_cast<size_t>(p) < i) d[size_t(p)] = std::max(d[size_t(p)], d[i]);
    }
    return d;
}

double default_division_diameter(const TreeModel& model) {
    double thickest = 0.0;
    for (const Segment& s : model.segments)
        if (std::isfinite(s.diameter())) thickest = std::max(thickest, s.diameter());
    return thickest > 0.0 ? kDefaultDivisionFraction * thickest : 0.0;
}

Grouping group_leaves(const TreeModel& model, double division_diameter) {
    Grouping g;
    g.division_diameter = division_diameter;
    const auto& segs = model.segments;
    g.segment_group.assign(segs.size(), -1);
    g.leaf_group.assign(model.leaves.size(), -1);
    // Group per structure segment for leaves hanging on it, created lazily.
    std::vector<int32_t> structure_leaf_group(segs.size(), -1);
    int32_t orphan_group = -1;

    // Segments and leaves are interleaved in the string's order; walk both in
    // that order so group ids follow generation order. A leaf's parent always
    // precedes it, so segments first up to the leaf's parent is enough: walk
    // segments, and after each, the leaves whose parent is <= it.
    auto new_group = [&](int32_t root, bool on_structure) {
        LeafGroup lg;
        lg.root_segment = root;
        lg.root_on_structure = on_structure;
        lg.generation = root >= 0 ? segs[root].generation : 1;
        g.groups.push_back(std::move(lg));
        return static_cast<int32_t>(g.groups.size() - 1);
    };
    // Leaves sorted by parent (stable): the order in which they are met.
    std::vector<uint32_t> leaf_order(model.leaves.size());
    {
        std::vector<size_t> count(segs.size() + 1, 0);
        for (const Leaf& l : model.leaves) count[l.parent < 0 ? 0 : l.parent + 1] += 1;
        size_t acc = 0;
        for (size_t& c : count) {
            size_t k = c;
            c = acc;
            acc += k;
        }
        for (uint32_t i = 0; i < model.leaves.size(); ++i) {
            int32_t p = model.leaves[i].parent;
            leaf_order[count[p < 0 ? 0 : p + 1]++] = i;
        }
    }
    size_t next_leaf = 0;
    auto place_leaves_up_to = [&](int32_t seg) {
        while (next_leaf < leaf_order.size()) {
            uint32_t li = leaf_order[next_leaf];
            int32_t p = model.leaves[li].parent;
            if (p >= 0 && static_cast<size_t>(p) >= segs.size()) p = -1; // foreign parent index
            if (p > seg) break;
            int32_t grp;
            if (p < 0) {
                if (orphan_group < 0) orphan_group = new_group(-1, false);
                grp = orphan_group;
            } else if (g.segment_group[p] >= 0) {
                grp = g.segment_group[p];
            } else {
                if (structure_leaf_group[p] < 0) structure_leaf_group[p] = new_group(p, true);
                grp = structure_leaf_group[p];
            }
            g.leaf_group[li] = grp;
            g.groups[grp].leaves.push_back(li);
            ++next_leaf;
        }
    };
    place_leaves_up_to(-1);
    const std::vector<double> carried = carried_diameters(model);
    for (size_t i = 0; i < segs.size(); ++i) {
        const Segment& s = segs[i];
        int32_t p = s.parent;
        if (p >= 0 && static_cast<size_t>(p) >= i) p = -1;
        if (carried[i] >= division_diameter) {
            g.structure.push_back(static_cast<uint32_t>(i));
        } else {
            int32_t grp = (p >= 0 && g.segment_group[p] >= 0) ? g.segment_group[p]
                                                              : new_group(static_cast<int32_t>(i), false);
            g.segment_group[i] = grp;
            g.groups[grp].segments.push_back(static_cast<uint32_t>(i));
        }
        place_leaves_up_to(static_cast<int32_t>(i));
    }
    place_leaves_up_to(INT32_MAX);

    // Leaf lists in model order; ids; centres and bounds.
    for (LeafGroup& lg : g.groups) std::sort(lg.leaves.begin(), lg.leaves.end());
    uint32_t id = 0;
    for (LeafGroup& lg : g.groups) lg.id = ++id;
    g.segment_id.assign(segs.size(), 0);
    for (uint32_t s : g.structure) g.segment_id[s] = ++id;
    for (size_t i = 0; i < segs.size(); ++i)
        if (g.segment_group[i] >= 0) g.segment_id[i] = g.groups[g.segment_group[i]].id;
    g.id_count = id;
    place_groups(g, model);
    return g;
}

void place_groups(Grouping& g, const TreeModel& model) {
    const auto& segs = model.segments;
    for (LeafGroup& lg : g.groups) {
        lg.bounds = Bounds{};
        glm::dvec3 sum(0.0);
        for (uint32_t li : lg.leaves) {
            sum += model.leaves[li].position;
            lg.bounds.add(model.leaves[li].position);
        }
        for (uint32_t si : lg.segments) {
            lg.bounds.add(segs[si].start);
            lg.bounds.add(segs[si].end);
        }
        if (!lg.leaves.empty())
            lg.centre = sum / static_cast<double>(lg.leaves.size());
        else if (lg.root_segment >= 0)
            lg.centre = segs[lg.root_segment].end;
    }
}

size_t leafy_group_count(const Grouping& grouping) {
    size_t n = 0;
    for (const LeafGroup& lg : grouping.groups) n += lg.leaves.empty() ? 0 : 1;
    return n;
}

} // namespace canopy::plant
