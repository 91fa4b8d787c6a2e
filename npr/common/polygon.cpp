#include "npr/common/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace canopy::npr {

void fill_polygon(std::span<const glm::vec2> polygon, int width, int height, std::vector<uint8_t>& mask) {
    PolygonScratch scratch;
    fill_polygon(polygon, width, height, mask, scratch);
}

namespace {

// Calls span(y, x0, x1) for each run [x0, x1) of inside pixels of row y, in
// rows order and left to right: the runs of one row are disjoint.
template <class Span>
void for_each_span(std::span<const glm::vec2> polygon, int width, int height, PolygonScratch& scratch,
                   Span&& span) {
    const size_t n = polygon.size();
    if (n < 3 || width <= 0 || height <= 0) return;
    // Edge by edge, the rows whose centre line it crosses (so a row costs its
    // own crossings, not every edge), gathered per row in two passes (count,
    // then place); each row's crossings are then sorted, so the order the
    // edges come in does not matter.
    std::vector<uint32_t>& start = scratch.start;
    std::vector<double>& xs = scratch.xs;
    std::vector<uint32_t>& fill = scratch.fill;
    start.assign(size_t(height) + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) {
            for (int y = 0; y < height; ++y) start[size_t(y) + 1] += start[size_t(y)];
            xs.resize(start[size_t(height)]);
            fill.assign(start.begin(), start.end() - 1);
        }
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec2 a(polygon[i]), b(polygon[i + 1 < n ? i + 1 : 0]);
            // An edge with a vertex that is not a finite number crosses no
            // row: its crossings would be NaN, and sorting NaN is undefined
            // (it ran past the array).
            if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
                continue;
            const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
            if (!(lo < hi)) continue; // horizontal: crosses no row
            // Candidate rows, one more each side; the test below decides.
            const int y0 = int(std::clamp(std::floor(lo - 0.5) - 1.0, 0.0, double(height)));
            const int y1 = int(std::clamp(std::ceil(hi) + 1.0, 0.0, double(height)));
            for (int y = y0; y < y1; ++y) {
                const double cy = double(y) + 0.5;
                // Half-open in y: an edge counts when cy is in [min, max).
                if (!((a.y <= cy && b.y > cy) || (b.y <= cy && a.y > cy))) continue;
                if (pass == 0)
                    ++start[size_t(y) + 1];
                else
                    xs[fill[size_t(y)]++] = a.x + (cy - a.y) * (b.x - a.x) / (b.y - a.y);
            }
        }
    }
    for (int y = 0; y < height; ++y) {
        // By index: with no crossings at all, xs.data() may be null, and
        // null + 1 is undefined even if never read.
        const size_t first = start[size_t(y)], last = start[size_t(y) + 1];
        if (last - first < 2) continue;
        std::sort(xs.begin() + std::ptrdiff_t(first), xs.begin() + std::ptrdiff_t(last));
        for (size_t k = first; k + 1 < last; k += 2) {
            // Pixels whose centre x + 0.5 lies in [xs[k], xs[k+1]).
            const double lo = std::ceil(xs[k] - 0.5), hi = std::ceil(xs[k + 1] - 0.5);
            const int x0 = int(std::clamp(lo, 0.0, double(width)));
            const int x1 = int(std::clamp(hi, 0.0, double(width)));
            if (x0 < x1) span(y, x0, x1);
        }
    }
}

} // namespace

void fill_polygon(std::span<const glm::vec2> polygon, int width, int height, std::vector<uint8_t>& mask,
                  PolygonScratch& scratch) {
    mask.assign(size_t(std::max(width, 0)) * size_t(std::max(height, 0)), 0);
    for_each_span(polygon, width, height, scratch, [&](int y, int x0, int x1) {
        std::fill(mask.begin() + std::ptrdiff_t(size_t(y) * size_t(width) + size_t(x0)),
                  mask.begin() + std::ptrdiff_t(size_t(y) * size_t(width) + size_t(x1)), uint8_t(1));
    });
}

// Each sample's runs counted straight into `cover` (a sample's runs of a
// row are disjoint, so each adds at most 1 to a pixel), instead of a mask
// per sample cleared and added over the whole rectangle.
void fill_polygon_samples(std::span<const glm::vec2> polygon, int width, int height,
                          std::span<const raster::SampleOffset> offsets, std::vector<uint8_t>& cover,
                          std::vector<glm::vec2>& moved, PolygonScratch& scratch) {
    const size_t n = size_t(std::max(width, 0)) * size_t(std::max(height, 0));
    cover.assign(n, 0);
    for (const raster::SampleOffset& o : offsets) {
        const glm::vec2 d(float(o.x) / 16.0f, float(o.y) / 16.0f);
        moved.resize(polygon.size());
        for (size_t i = 0; i < polygon.size(); ++i) moved[i] = polygon[i] - d;
        for_each_span(moved, width, height, scratch, [&](int y, int x0, int x1) {
            uint8_t* row = cover.data() + size_t(y) * size_t(width);
            for (int x = x0; x < x1; ++x) ++row[x];
        });
    }
}

double signed_area2(std::span<const glm::vec2> polygon) {
    double s = 0.0;
    const size_t n = polygon.size();
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec2 a(polygon[i]), b(polygon[(i + 1) % n]);
        s += a.x * b.y - b.x * a.y;
    }
    return -s; // y down on screen: flip so y-up counter-clockwise is positive
}

} // namespace canopy::npr
