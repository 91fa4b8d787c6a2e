#include "npr/animate/keyframes.hpp"

#include <algorithm>
#include <numeric>

#include "npr/blobs/bspline.hpp"

namespace canopy::npr::animate {
namespace {

using blobs::BlobShape;

float mean_radius(const std::vector<glm::vec2>& pts, glm::vec2 c) {
    double r = 0.0;
    for (const glm::vec2& p : pts) r += double(glm::length(p - c));
    return pts.empty() ? 0.0f : float(r / double(pts.size()));
}

// a is in front of b (drawn after it), as blobs::painter_order sorts.
bool in_front(const BlobShape& a, const BlobShape& b) {
    if (a.depth != b.depth) return a.depth < b.depth;
    return a.id > b.id;
}

struct Box {
    glm::vec2 lo{1e30f}, hi{-1e30f};
};
Box box_of(const BlobShape& s, float pad) {
    Box b;
    for (const glm::vec2& p : s.points) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    b.lo -= pad;
    b.hi += pad;
    return b;
}
bool overlap(const Box& a, const Box& b) {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y;
}

} // namespace

KeySpan key_span(int frame, int every) {
    KeySpan s;
    every = std::max(every, 1);
    frame = std::max(frame, 0);
    s.segment = frame / every;
    s.u = float(frame - s.segment * every) / float(every);
    s.keys = {std::max(s.segment - 1, 0), s.segment, s.segment + 1, s.segment + 2};
    return s;
}

BlobShape interpolate_shape(const std::array<const BlobShape*, 4>& keys, float u) {
    float w[4];
    blobs::bspline_weights(u, w);
    BlobShape out;
    size_t npts = 0;
    for (const BlobShape* k : keys)
        if (k && k->visible) {
            out.id = k->id;
            npts = k->points.size();
            break;
        }
    float total = 0.0f;
    for (int j = 0; j < 4; ++j)
        if (keys[size_t(j)] && keys[size_t(j)]->visible && keys[size_t(j)]->points.size() == npts)
            total += w[j];
    if (!(total > 0.0f) || npts == 0) {
        if (keys[1]) out.id = keys[1]->id;
        return out;
    }
    out.visible = true;
    out.points.assign(npts, glm::vec2(0.0f));
    glm::vec2 centre(0.0f);
    std::array<glm::vec2, 3> rel{};
    float depth = 0.0f;
    for (int j = 0; j < 4; ++j) {
        const BlobShape* k = keys[size_t(j)];
        if (!k || !k->visible || k->points.size() != npts) continue;
        const float wj = w[j] / total;
        for (size_t i = 0; i < npts; ++i) out.points[i] += k->points[i] * wj;
        centre += k->centre * wj;
        const float r = std::max(mean_radius(k->points, k->centre), 1e-3f);
        for (size_t p = 0; p < 3; ++p) rel[p] += (k->peaks[p] - k->centre) / r * wj;
        depth += k->depth * wj;
    }
    out.centre = centre;
    const float r = mean_radius(out.points, centre);
    for (size_t p = 0; p < 3; ++p) out.peaks[p] = centre + rel[p] * r;
    out.depth = depth;
    out.alpha = total > 0.9999f ? 1.0f : total;
    return out;
}

blobs::FramePlan plan_frame(const std::array<const std::vector<BlobShape>*, 4>& keys, float u) {
    blobs::FramePlan plan;
    const size_t n = keys[1]->size();
    plan.shapes.resize(n);
    for (size_t k = 0; k < n; ++k) {
        std::array<const BlobShape*, 4> g{};
        for (size_t j = 0; j < 4; ++j) g[j] = keys[j] && keys[j]->size() == n ? &(*keys[j])[k] : nullptr;
        plan.shapes[k] = interpolate_shape(g, u);
    }
    // The order of keyframe i+1 (else i, else this frame's), back to front.
    const std::vector<BlobShape>& ki = *keys[1];
    const std::vector<BlobShape>* kn = keys[2] && keys[2]->size() == n ? keys[2] : keys[1];
    auto sort_shape = [&](size_t k) -> const BlobShape& {
        if ((*kn)[k].visible) return (*kn)[k];
        if (ki[k].visible) return ki[k];
        return plan.shapes[k];
    };
    plan.order.resize(n);
    std::iota(plan.order.begin(), plan.order.end(), 0u);
    std::stable_sort(plan.order.begin(), plan.order.end(),
                     [&](uint32_t a, uint32_t b) { return in_front(sort_shape(b), sort_shape(a)); });
    // Pairs that swap between keyframes i and i+1, near each other now.
    std::vector<Box> boxes(n);
    for (size_t k = 0; k < n; ++k)
        if (plan.shapes[k].visible) boxes[k] = box_of(plan.shapes[k], 8.0f);
    for (size_t a = 0; a < n; ++a) {
        if (!ki[a].visible || !(*kn)[a].visible || !plan.shapes[a].visible) continue;
        for (size_t b = a + 1; b < n; ++b) {
            if (!ki[b].visible || !(*kn)[b].visible || !plan.shapes[b].visible) continue;
            const bool before = in_front(ki[a], ki[b]), after = in_front((*kn)[a], (*kn)[b]);
            if (before == after || !overlap(boxes[a], boxes[b])) continue;
            const uint32_t front = after ? uint32_t(a) : uint32_t(b),
                           under = after ? uint32_t(b) : uint32_t(a);
            plan.fades.push_back({front, under, u});
        }
    }
    return plan;
}

} // namespace canopy::npr::animate
