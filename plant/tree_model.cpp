#include "plant/tree_model.hpp"

#include <algorithm>

namespace canopy::plant {

Bounds bounds_of(const TreeModel& model) {
    Bounds b;
    for (const Segment& s : model.segments) {
        b.add(s.start);
        b.add(s.end);
    }
    for (const Leaf& l : model.leaves) b.add(l.position);
    for (const glm::dvec3& p : model.polygon_points) b.add(p);
    return b;
}

std::vector<int32_t> axis_continuations(const TreeModel& model) {
    std::vector<int32_t> next;
    axis_continuations(model, next);
    return next;
}

void axis_continuations(const TreeModel& model, std::vector<int32_t>& next) {
    const auto& segs = model.segments;
    next.assign(segs.size(), -1);
    for (size_t i = 0; i < segs.size(); ++i) {
        int32_t p = segs[i].parent;
        if (p < 0 || static_cast<size_t>(p) >= i || next[p] >= 0) continue;
        const Segment& ps = segs[p];
        if (ps.generation != segs[i].generation) continue;
        glm::dvec3 d = segs[i].start - ps.end;
        double tol = 1e-9 * std::max(1.0, ps.length());
        if (std::abs(d.x) > tol || std::abs(d.y) > tol || std::abs(d.z) > tol) continue;
        next[p] = static_cast<int32_t>(i);
    }
}

void taper_axes(TreeModel& model) {
    std::vector<int32_t> next = axis_continuations(model);
    for (size_t i = 0; i < model.segments.size(); ++i)
        model.segments[i].radius_end =
            next[i] >= 0 ? model.segments[next[i]].radius_start : model.segments[i].radius_start;
}

} // namespace canopy::plant
