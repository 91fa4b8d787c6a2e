#include "npr/blobs/outline_fit.hpp"

#include <algorithm>
#include <cmath>

#include "npr/common/polygon.hpp"
#include "raster/dmath.hpp"

namespace canopy::npr::blobs {
namespace {

// Point k's ray direction, as start_point turns it.
glm::dvec2 ray_direction(int k, int n) {
    double s = 0.0, c = 1.0;
    dmath::sincos(2.0 * dmath::kPi * double(k) / double(n), &s, &c);
    return {c, -s};
}

double cross(glm::dvec2 a, glm::dvec2 b) {
    return a.x * b.y - a.y * b.x;
}

// A monotone stand-in for the angle of v (0 at +x, growing toward +y), in
// [0, 4): no trigonometry, the same order of directions.
double diamond_angle(glm::dvec2 v) {
    if (v.y >= 0.0) return v.x >= 0.0 ? v.y / (v.x + v.y) : 1.0 + -v.x / (-v.x + v.y);
    return v.x < 0.0 ? 2.0 + -v.y / (-v.x - v.y) : 3.0 + v.x / (v.x - v.y);
}

// The polygon's segments binned by the directions they span from the
// centre, so a ray meets only the segments of its bin: segment q (rel[q] to
// rel[q + 1]) is in every bin of its shorter arc, one more on each side (for
// rounding); a segment whose line passes through the centre is in every bin.
// Bins list segments in increasing order, so a search over a bin finds what
// a search over all segments finds, first in the same order.
struct SegmentBins {
    int count = 0;
    std::vector<int>&start, &segs;  // bin b: segs[start[b] .. start[b + 1])
    std::vector<int>&lo, &len, &at; // scratch of build

    int bin(glm::dvec2 v) const { return std::min(count - 1, int(diamond_angle(v) * double(count) / 4.0)); }

    void build(const std::vector<glm::dvec2>& rel) {
        const int np = int(rel.size());
        count = 4 * np;
        lo.resize(size_t(np));
        len.resize(size_t(np));
        for (int q = 0; q < np; ++q) {
            const glm::dvec2 a = rel[size_t(q)], b = rel[size_t((q + 1) % np)];
            const double ab = cross(a, b);
            const bool zero = (a.x == 0.0 && a.y == 0.0) || (b.x == 0.0 && b.y == 0.0);
            if (ab == 0.0 || zero) {
                lo[size_t(q)] = 0;
                len[size_t(q)] = count;
                continue;
            }
            int from = bin(a), to = bin(b);
            if (ab < 0.0) std::swap(from, to);
            const int span = (to - from + count) % count + 3;
            lo[size_t(q)] = (from - 1 + count) % count;
            len[size_t(q)] = std::min(span, count);
        }
        start.assign(size_t(count) + 1, 0);
        for (int q = 0; q < np; ++q)
            for (int j = 0; j < len[size_t(q)]; ++j) ++start[size_t((lo[size_t(q)] + j) % count) + 1];
        for (int b = 0; b < count; ++b) start[size_t(b) + 1] += start[size_t(b)];
        segs.assign(size_t(start[size_t(count)]), 0);
        at.assign(start.begin(), start.end() - 1);
        for (int q = 0; q < np; ++q)
            for (int j = 0; j < len[size_t(q)]; ++j)
                segs[size_t(at[size_t((lo[size_t(q)] + j) % count)]++)] = q;
    }
};

} // namespace

void outermost_points(const CoverageMask& mask, ShrinkWrap& sw) {
    const int n = int(sw.points.size());
    const glm::vec2 c = sw.centre;
    if (!(sw.radius > 0.0f)) return;
    const int m = int(std::ceil(sw.radius / kOutermostStep));
    for (int k = 0; k < n; ++k) {
        const glm::vec2 s = start_point(c, sw.radius, k, n);
        for (int i = 0; i <= m; ++i) {
            const float t = float(i) / float(m);
            const glm::vec2 q(s.x + t * (c.x - s.x), s.y + t * (c.y - s.y));
            if (!mask.at(int(std::floor(q.x)), int(std::floor(q.y)))) continue;
            // The first covered sample from outside; never inward of the
            // point the paper's steps found.
            const glm::vec2 p = sw.points[size_t(k)];
            const float dq = glm::dot(q - c, q - c), dp = glm::dot(p - c, p - c);
            if (!sw.landed[size_t(k)] || dq > dp) sw.points[size_t(k)] = q;
            sw.landed[size_t(k)] = 1;
            break;
        }
    }
}

namespace {

size_t fit(const CoverageMask& mask, ShrinkWrap& sw, int samples, OutlineCurve curve, bool scalar_reference,
           std::vector<uint8_t>& inside, bool binned, FitScratch& scratch) {
    const int n = int(sw.points.size());
    const int W = mask.width, H = mask.height;
    if (n < 3 || W <= 0 || H <= 0) return 0;
    const glm::dvec2 c(sw.centre);
    const double max_r = 2.0 * double(sw.radius) + 2.0 * kFitMargin;
    std::vector<glm::dvec2>& dir = scratch.dir;
    dir.resize(size_t(n));
    for (int k = 0; k < n; ++k) dir[size_t(k)] = ray_direction(k, n);
    std::vector<double>& push = scratch.push;
    push.resize(size_t(n));
    SegmentBins bins{0, scratch.start, scratch.segs, scratch.lo, scratch.len, scratch.at};
    std::vector<glm::vec2>& poly = scratch.poly;
    std::vector<glm::dvec2>& rel = scratch.rel;
    for (int pass = 0;; ++pass) {
        bspline_closed(sw.points, samples, scalar_reference, curve, poly, scratch.spline);
        const int np = int(poly.size()), s = np / n;
        fill_polygon(poly, W, H, inside, scratch.fill);
        rel.resize(size_t(np));
        for (int q = 0; q < np; ++q) rel[size_t(q)] = glm::dvec2(poly[size_t(q)]) - c;
        if (binned) bins.build(rel);
        std::fill(push.begin(), push.end(), 0.0);
        size_t outside = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const size_t i = size_t(y) * size_t(W) + size_t(x);
                if (!mask.covered[i] || inside[i]) continue;
                ++outside;
                const glm::dvec2 v(double(x) + 0.5 - c.x, double(y) + 0.5 - c.y);
                const double d = std::sqrt(v.x * v.x + v.y * v.y);
                if (!(d > 0.0)) continue;
                const double need = d + kFitMargin;
                // The last crossing of the ray from the centre before the pixel.
                int best = -1;
                double best_rho = 0.0, best_t = 0.0;
                const int vb = binned ? bins.bin(v) : 0;
                const int e0 = binned ? bins.start[size_t(vb)] : 0;
                const int e1 = binned ? bins.start[size_t(vb) + 1] : np;
                for (int e = e0; e < e1; ++e) {
                    const int q = binned ? bins.segs[size_t(e)] : e;
                    const glm::dvec2 a = rel[size_t(q)], b = rel[size_t((q + 1) % np)];
                    const double ca = cross(v, a), cb = cross(v, b);
                    if ((ca > 0.0) == (cb > 0.0)) continue;
                    const double t = ca / (ca - cb);
                    const glm::dvec2 p = a + t * (b - a);
                    const double rho = (p.x * v.x + p.y * v.y) / d;
                    if (rho > best_rho && rho < d) {
                        best = q;
                        best_rho = rho;
                        best_t = t;
                    }
                }
                if (best >= 0) {
                    // The span's four points, each by its share of the
                    // least push that closes the gap: g * w_m / sum(w^2).
                    const int span = best / s;
                    float w[4];
                    const float tt = (float(best % s) + float(best_t)) / float(s);
                    if (curve == OutlineCurve::ThroughPoints)
                        catmull_rom_weights(tt, w);
                    else
                        bspline_weights(tt, w);
                    double w2 = 0.0;
                    for (int m = 0; m < 4; ++m) w2 += double(w[m]) * double(w[m]);
                    const double g = (need - best_rho) / w2;
                    for (int m = 0; m < 4; ++m) {
                        const size_t k = size_t((span + n - 1 + m) % n);
                        push[k] = std::max(push[k], g * double(w[m]));
                    }
                } else {
                    // No curve between the centre and the pixel: the two
                    // nearest rays reach past it.
                    int k0 = 0;
                    double best_dot = -2.0;
                    for (int k = 0; k < n; ++k) {
                        const double dk = (dir[size_t(k)].x * v.x + dir[size_t(k)].y * v.y) / d;
                        if (dk > best_dot) {
                            best_dot = dk;
                            k0 = k;
                        }
                    }
                    const int prev = (k0 + n - 1) % n, next = (k0 + 1) % n;
                    const auto along = [&](int k) { return dir[size_t(k)].x * v.x + dir[size_t(k)].y * v.y; };
                    const int k1 = along(next) > along(prev) ? next : prev;
                    for (int k : {k0, k1}) {
                        const glm::dvec2 p = glm::dvec2(sw.points[size_t(k)]) - c;
                        const double g = need - (p.x * v.x + p.y * v.y) / d;
                        push[size_t(k)] = std::max(push[size_t(k)], g);
                    }
                }
            }
        if (outside == 0 || pass == kMaxFitPasses) return outside;
        for (int k = 0; k < n; ++k) {
            if (!(push[size_t(k)] > 0.0)) continue;
            const glm::dvec2 u = dir[size_t(k)];
            glm::dvec2 p = glm::dvec2(sw.points[size_t(k)]) - c;
            double r = p.x * u.x + p.y * u.y + push[size_t(k)];
            r = std::min(r, max_r);
            p = c + r * u;
            sw.points[size_t(k)] = glm::vec2(float(p.x), float(p.y));
        }
    }
}

} // namespace

size_t fit_to_leaves(const CoverageMask& mask, ShrinkWrap& sw, int samples, OutlineCurve curve,
                     bool scalar_reference, std::vector<uint8_t>& inside) {
    FitScratch scratch;
    return fit(mask, sw, samples, curve, scalar_reference, inside, true, scratch);
}

size_t fit_to_leaves(const CoverageMask& mask, ShrinkWrap& sw, int samples, OutlineCurve curve,
                     bool scalar_reference, std::vector<uint8_t>& inside, FitScratch& scratch) {
    return fit(mask, sw, samples, curve, scalar_reference, inside, true, scratch);
}

namespace detail {
size_t fit_to_leaves_every_segment(const CoverageMask& mask, ShrinkWrap& sw, int samples, OutlineCurve curve,
                                   std::vector<uint8_t>& inside) {
    FitScratch scratch;
    return fit(mask, sw, samples, curve, true, inside, false, scratch);
}
} // namespace detail

} // namespace canopy::npr::blobs
