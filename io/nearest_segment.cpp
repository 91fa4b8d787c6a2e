#include "io/nearest_segment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace canopy::io {

double point_segment(const glm::dvec3& p, const plant::Segment& s, glm::dvec3* closest, double* along) {
    glm::dvec3 d = s.end - s.start;
    double len2 = glm::dot(d, d);
    double t = len2 > 0.0 ? std::clamp(glm::dot(p - s.start, d) / len2, 0.0, 1.0) : 0.0;
    glm::dvec3 q = s.start + d * t;
    if (closest) *closest = q;
    if (along) *along = t * std::sqrt(len2);
    return glm::length(p - q);
}

namespace {

int axis_cell(double v, double lo, double cell, int n) {
    const double f = std::floor((v - lo) / cell);
    if (!(f >= 0.0)) return 0;
    return f >= double(n - 1) ? n - 1 : int(f);
}

} // namespace

SegmentGrid build_segment_grid(std::span<const plant::Segment> segs) {
    SegmentGrid g;
    if (segs.empty()) {
        g.offset.assign(2, 0);
        return g;
    }
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const plant::Segment& s : segs) {
        lo = glm::min(lo, glm::min(s.start, s.end));
        hi = glm::max(hi, glm::max(s.start, s.end));
    }
    const glm::dvec3 e = hi - lo;
    const double emax = std::max({e.x, e.y, e.z});
    g.lo = lo;
    if (!(emax > 0.0) || !std::isfinite(emax)) {
        g.cell = 1.0;
    } else {
        // About two cells per segment over the box's volume (a flat box
        // counts its thin sides as one cell), never more than kMaxGridSide a side.
        const double floor_side = emax / kMaxGridSide;
        const double vol = std::max(e.x, floor_side) * std::max(e.y, floor_side) * std::max(e.z, floor_side);
        g.cell = std::max(std::cbrt(vol / (16.0 * double(segs.size()))), floor_side);
        g.nx = std::clamp(int(e.x / g.cell) + 1, 1, kMaxGridSide);
        g.ny = std::clamp(int(e.y / g.cell) + 1, 1, kMaxGridSide);
        g.nz = std::clamp(int(e.z / g.cell) + 1, 1, kMaxGridSide);
    }
    // Each segment in the cells of points a quarter cell apart along it
    // (consecutive repeats dropped), then a counting sort by cell: within a
    // cell the ids stay ascending.
    std::vector<std::pair<uint32_t, uint32_t>> entries; // (cell, segment)
    for (size_t i = 0; i < segs.size(); ++i) {
        const glm::dvec3 a = segs[i].start, d = segs[i].end - segs[i].start;
        const double len = glm::length(d);
        const double steps = std::ceil(len / (g.cell * 0.25));
        const int n = std::isfinite(steps) ? int(std::min(steps, 4.0 * 3.0 * kMaxGridSide)) + 1 : 1;
        uint32_t last = ~0u;
        for (int k = 0; k < n; ++k) {
            const glm::dvec3 p = n == 1 ? a : a + d * (double(k) / double(n - 1));
            const uint32_t c = uint32_t(
                (axis_cell(p.z, lo.z, g.cell, g.nz) * g.ny + axis_cell(p.y, lo.y, g.cell, g.ny)) * g.nx +
                axis_cell(p.x, lo.x, g.cell, g.nx));
            if (c != last) entries.emplace_back(c, uint32_t(i));
            last = c;
        }
    }
    const size_t ncells = size_t(g.nx) * size_t(g.ny) * size_t(g.nz);
    g.offset.assign(ncells + 1, 0);
    for (const auto& [c, i] : entries) ++g.offset[c + 1];
    for (size_t c = 0; c < ncells; ++c) g.offset[c + 1] += g.offset[c];
    g.ids.resize(entries.size());
    std::vector<uint32_t> fill(g.offset.begin(), g.offset.end() - 1);
    for (const auto& [c, i] : entries) g.ids[fill[c]++] = i;
    return g;
}

Nearest nearest_segment_brute(std::span<const plant::Segment> segs, const glm::dvec3& p) {
    Nearest best;
    for (size_t s = 0; s < segs.size(); ++s) {
        glm::dvec3 q;
        double along = 0.0;
        const double d = point_segment(p, segs[s], &q, &along);
        if (best.segment < 0 || d < best.distance) best = {int32_t(s), d, q, along};
    }
    return best;
}

Nearest nearest_segment(const SegmentGrid& g, std::span<const plant::Segment> segs, const glm::dvec3& p,
                        std::vector<uint32_t>& seen, uint64_t* work) {
    Nearest best;
    uint64_t visits = 0;
    if (segs.empty()) return best;
    // `seen[i] == stamp`: segment i measured in this query; the stamp lives
    // in the last slot.
    if (seen.size() != segs.size() + 1) seen.assign(segs.size() + 1, 0);
    uint32_t& stamp = seen.back();
    if (++stamp == 0) {
        std::fill(seen.begin(), seen.end(), 0u);
        stamp = 1;
    }
    // Every sample point lies in the box G = [lo, lo + n * cell]; p0 is p's
    // nearest point of it, at distance delta, and for a sample s of G,
    // |p - s|^2 >= delta^2 + |s - p0|^2 (G is convex). Cells r rings from
    // p0's lie outside the box of the rings inside, so |s - p0| is at least
    // p0's distance to that box's open sides; a segment's nearest point is
    // within cell / 8 of one of its samples. A ring, or a cell, whose bound
    // (less that and a margin for rounding) is past the best found cannot
    // hold a winner.
    const glm::dvec3 hi = g.lo + g.cell * glm::dvec3(g.nx, g.ny, g.nz);
    const glm::dvec3 p0 = glm::clamp(p, g.lo, hi);
    const double delta2 = glm::dot(p - p0, p - p0);
    const int cx = axis_cell(p0.x, g.lo.x, g.cell, g.nx), cy = axis_cell(p0.y, g.lo.y, g.cell, g.ny),
              cz = axis_cell(p0.z, g.lo.z, g.cell, g.nz);
    const int rings = std::max({g.nx, g.ny, g.nz});
    const int n[3] = {g.nx, g.ny, g.nz}, c0[3] = {cx, cy, cz};
    const double slack = g.cell * 0.125;
    auto beyond = [&](double bound) { // nothing nearer than `bound` can beat the best
        return best.segment >= 0 && bound - slack > best.distance + 1e-9 * (best.distance + g.cell);
    };
    auto visit = [&](int x, int y, int z) {
        const size_t c = (size_t(z) * size_t(g.ny) + size_t(y)) * size_t(g.nx) + size_t(x);
        ++visits;
        if (g.offset[c + 1] == g.offset[c]) return;
        // The cell's own box: its samples are no nearer than that.
        const glm::dvec3 blo = g.lo + g.cell * glm::dvec3(x, y, z);
        const glm::dvec3 nearest = glm::clamp(p, blo, blo + glm::dvec3(g.cell));
        if (beyond(glm::length(p - nearest))) return;
        visits += g.offset[c + 1] - g.offset[c];
        for (uint32_t k = g.offset[c]; k < g.offset[c + 1]; ++k) {
            const uint32_t i = g.ids[k];
            if (seen[i] == stamp) continue;
            seen[i] = stamp;
            glm::dvec3 q;
            double along = 0.0;
            const double d = point_segment(p, segs[i], &q, &along);
            if (best.segment < 0 || d < best.distance || (d == best.distance && int32_t(i) < best.segment))
                best = {int32_t(i), d, q, along};
        }
    };
    for (int r = 0; r <= rings; ++r) {
        if (r > 0) {
            // Cells r rings out lie beyond the box of the rings inside, on
            // some side that has cells: at least that far from p0.
            double gap = std::numeric_limits<double>::infinity();
            for (int a = 0; a < 3; ++a) {
                const double blo = g.lo[a] + g.cell * double(c0[a] - (r - 1));
                const double bhi = g.lo[a] + g.cell * double(c0[a] + r);
                if (c0[a] - r >= 0) gap = std::min(gap, p0[a] - blo);
                if (c0[a] + r < n[a]) gap = std::min(gap, bhi - p0[a]);
            }
            if (!std::isfinite(gap)) break; // every cell visited
            gap = std::max(gap, 0.0);
            if (beyond(std::sqrt(delta2 + gap * gap))) break;
        }
        for (int z = std::max(0, cz - r); z <= std::min(g.nz - 1, cz + r); ++z)
            for (int y = std::max(0, cy - r); y <= std::min(g.ny - 1, cy + r); ++y) {
                const bool shell = std::abs(z - cz) == r || std::abs(y - cy) == r;
                if (shell) {
                    for (int x = std::max(0, cx - r); x <= std::min(g.nx - 1, cx + r); ++x) visit(x, y, z);
                } else {
                    if (cx - r >= 0) visit(cx - r, y, z);
                    if (r > 0 && cx + r < g.nx) visit(cx + r, y, z);
                }
            }
    }
    if (work) *work += visits;
    return best;
}

} // namespace canopy::io
