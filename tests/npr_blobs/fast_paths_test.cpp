// The fast polygon fill, coverage centroid and enclosing radius against
// their plain one-pixel-at-a-time definitions (the code they replaced), on
// random blobs: the results must be bit-identical, not just close.
#include <catch2/catch.hpp>

#include "support/lcg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "npr/blobs/shrink_wrap.hpp"
#include "npr/common/polygon.hpp"

using namespace canopy::npr;
using namespace canopy::npr::blobs;

namespace {

using canopy::test::Lcg;

void fill_reference(const std::vector<glm::vec2>& polygon, int width, int height,
                    std::vector<uint8_t>& mask) {
    mask.assign(size_t(width) * size_t(height), 0);
    const size_t n = polygon.size();
    if (n < 3) return;
    std::vector<double> xs;
    for (int y = 0; y < height; ++y) {
        const double cy = double(y) + 0.5;
        xs.clear();
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec2 a(polygon[i]), b(polygon[(i + 1) % n]);
            if ((a.y <= cy && b.y > cy) || (b.y <= cy && a.y > cy))
                xs.push_back(a.x + (cy - a.y) * (b.x - a.x) / (b.y - a.y));
        }
        std::sort(xs.begin(), xs.end());
        uint8_t* row = mask.data() + size_t(y) * size_t(width);
        for (size_t k = 0; k + 1 < xs.size(); k += 2) {
            const double lo = std::ceil(xs[k] - 0.5), hi = std::ceil(xs[k + 1] - 0.5);
            const int x0 = int(std::clamp(lo, 0.0, double(width)));
            const int x1 = int(std::clamp(hi, 0.0, double(width)));
            for (int x = x0; x < x1; ++x) row[x] = 1;
        }
    }
}

glm::vec2 centroid_reference(const CoverageMask& mask) {
    double sx = 0.0, sy = 0.0;
    size_t n = 0;
    for (int y = 0; y < mask.height; ++y)
        for (int x = 0; x < mask.width; ++x)
            if (mask.covered[size_t(y) * size_t(mask.width) + size_t(x)]) {
                sx += double(x) + 0.5;
                sy += double(y) + 0.5;
                ++n;
            }
    if (n == 0) return {float(mask.width) * 0.5f, float(mask.height) * 0.5f};
    return {float(sx / double(n)), float(sy / double(n))};
}

float radius_reference(const CoverageMask& mask, glm::vec2 centre) {
    double r2 = 0.0;
    for (int y = 0; y < mask.height; ++y)
        for (int x = 0; x < mask.width; ++x) {
            if (!mask.covered[size_t(y) * size_t(mask.width) + size_t(x)]) continue;
            for (int c = 0; c < 4; ++c) {
                const double dx = double(x + (c & 1)) - centre.x, dy = double(y + (c >> 1)) - centre.y;
                r2 = std::max(r2, dx * dx + dy * dy);
            }
        }
    return float(std::sqrt(r2)) + 1.0f;
}

// A star-ish closed polygon, partly outside the w x h box, with some
// horizontal edges and vertices on pixel centres.
std::vector<glm::vec2> random_polygon(Lcg& r, int w, int h) {
    const int n = 3 + int(r.next() * 200.0);
    const double cx = w * (0.2 + 0.6 * r.next()), cy = h * (0.2 + 0.6 * r.next());
    std::vector<glm::vec2> p;
    for (int i = 0; i < n; ++i) {
        const double a = 6.283185307179586 * (i + r.next() * 0.9) / n;
        const double rad = (0.1 + 0.9 * r.next()) * 0.7 * std::max(w, h);
        float x = float(cx + rad * std::cos(a)), y = float(cy + rad * std::sin(a));
        if (r.next() < 0.1) y = std::floor(y) + 0.5f;     // on a row's centre line
        if (r.next() < 0.1 && !p.empty()) y = p.back().y; // horizontal edge
        if (r.next() < 0.05) std::swap(x, y);             // self-intersections
        p.push_back({x, y});
    }
    return p;
}

} // namespace

TEST_CASE("fill_polygon: the same mask as the row-by-row definition", "[blobs][polygon]") {
    Lcg r{12345};
    for (int trial = 0; trial < 300; ++trial) {
        const int w = 1 + int(r.next() * 160.0), h = 1 + int(r.next() * 160.0);
        const std::vector<glm::vec2> poly = random_polygon(r, w, h);
        std::vector<uint8_t> fast, ref;
        fill_polygon(poly, w, h, fast);
        fill_reference(poly, w, h, ref);
        INFO("trial " << trial << " " << w << "x" << h << ", " << poly.size() << " points");
        REQUIRE(fast == ref);
    }
    std::vector<uint8_t> m;
    fill_polygon(std::vector<glm::vec2>{{0, 0}, {5, 0}}, 4, 4, m); // degenerate: nothing inside
    CHECK(std::count(m.begin(), m.end(), uint8_t(1)) == 0);
}

TEST_CASE("coverage centroid and enclosing radius: bit-identical to the per-pixel sums", "[blobs][shrink]") {
    Lcg r{777};
    for (int trial = 0; trial < 200; ++trial) {
        const int w = 1 + int(r.next() * 200.0), h = 1 + int(r.next() * 200.0);
        CoverageMask m{w, h, {}};
        if (trial % 5 == 0) {
            m.covered.assign(size_t(w) * size_t(h), 0); // sparse speckle, some rows empty
            for (auto& c : m.covered) c = r.next() < 0.02 ? uint8_t(1 + int(r.next() * 254.0)) : uint8_t(0);
        } else {
            fill_polygon(random_polygon(r, w, h), w, h, m.covered);
        }
        const glm::vec2 c = coverage_centroid(m), cref = centroid_reference(m);
        INFO("trial " << trial);
        REQUIRE(c.x == cref.x);
        REQUIRE(c.y == cref.y);
        REQUIRE(enclosing_radius(m, c) == radius_reference(m, c));
    }
}
