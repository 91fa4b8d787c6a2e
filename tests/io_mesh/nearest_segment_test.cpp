// The segment grid against the rule it replaces (every segment compared, the
// first of least distance): the same segment, distance, point and position
// along it for every query, on trees shaped to be hard for a grid.
#include <catch2/catch.hpp>

#include "support/lcg.hpp"

#include <cstring>

#include "io/nearest_segment.hpp"

using namespace canopy;

namespace {

struct Lcg : test::Lcg {
    glm::dvec3 in(glm::dvec3 lo, glm::dvec3 hi) {
        return lo + (hi - lo) * glm::dvec3(next(), next(), next());
    }
};

bool same(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every query answered as the brute force answers it; returns the queries.
size_t check_all(const std::vector<plant::Segment>& segs, const std::vector<glm::dvec3>& queries) {
    const io::SegmentGrid g = io::build_segment_grid(segs);
    std::vector<uint32_t> seen;
    size_t bad = 0;
    for (const glm::dvec3& p : queries) {
        const io::Nearest a = io::nearest_segment(g, segs, p, seen);
        const io::Nearest b = io::nearest_segment_brute(segs, p);
        bad += a.segment != b.segment || !same(a.distance, b.distance) || !same(a.along, b.along) ||
               !same(a.closest.x, b.closest.x) || !same(a.closest.y, b.closest.y) ||
               !same(a.closest.z, b.closest.z);
    }
    CHECK(bad == 0);
    return queries.size();
}

plant::Segment seg(glm::dvec3 a, glm::dvec3 b) {
    plant::Segment s;
    s.start = a;
    s.end = b;
    return s;
}

} // namespace

TEST_CASE("nearest segment: the grid gives the brute-force answer", "[mesh][nearest]") {
    Lcg r{7};
    SECTION("a random branching tree, leaves in and far around its crown") {
        std::vector<plant::Segment> segs;
        std::vector<glm::dvec3> tips{{0, 0, 0}};
        for (int i = 0; i < 3000; ++i) {
            const glm::dvec3 a = tips[size_t(r.next() * double(tips.size()))];
            const glm::dvec3 b = a + r.in({-0.3, 0.05, -0.3}, {0.3, 0.5, 0.3});
            segs.push_back(seg(a, b));
            tips.push_back(b);
        }
        std::vector<glm::dvec3> q;
        for (int i = 0; i < 4000; ++i) q.push_back(r.in({-6, -2, -6}, {6, 14, 6}));
        for (int i = 0; i < 500; ++i) q.push_back(r.in({-200, -200, -200}, {200, 200, 200}));
        CHECK(check_all(segs, q) == 4500);
    }
    SECTION("ties: duplicated segments, points, a flat tree, one long trunk among twigs") {
        std::vector<plant::Segment> segs;
        for (int i = 0; i < 200; ++i) {
            const glm::dvec3 a = r.in({0, 0, 0}, {10, 10, 0}); // z = 0: a flat box
            segs.push_back(seg(a, a + r.in({-1, -1, 0}, {1, 1, 0})));
            segs.push_back(segs.back()); // the same twice: the lower index wins
            segs.push_back(seg(a, a));   // a point
        }
        segs.push_back(seg({0, 0, 0}, {10, 10, 0})); // a diagonal across every cell
        std::vector<glm::dvec3> q;
        for (int i = 0; i < 3000; ++i) q.push_back(r.in({-3, -3, -2}, {13, 13, 2}));
        for (const plant::Segment& s : segs) q.push_back(s.start); // distance 0
        CHECK(check_all(segs, q) == 3000 + segs.size());
    }
    SECTION("two far clusters: queries between them search many rings") {
        std::vector<plant::Segment> segs;
        for (int i = 0; i < 300; ++i) {
            const glm::dvec3 c = i % 2 ? glm::dvec3(100, 0, 0) : glm::dvec3(0, 0, 0);
            const glm::dvec3 a = c + r.in({-1, -1, -1}, {1, 1, 1});
            segs.push_back(seg(a, a + r.in({-0.2, -0.2, -0.2}, {0.2, 0.2, 0.2})));
        }
        std::vector<glm::dvec3> q;
        for (int i = 0; i < 2000; ++i) q.push_back(r.in({-5, -5, -5}, {105, 5, 5}));
        CHECK(check_all(segs, q) == 2000);
    }
    SECTION("one segment, none") {
        CHECK(check_all({seg({1, 2, 3}, {1, 2, 3})}, {{0, 0, 0}, {1, 2, 3}, {1e6, -1e6, 5}}) == 3);
        std::vector<uint32_t> seen;
        const std::vector<plant::Segment> none;
        CHECK(io::nearest_segment(io::build_segment_grid(none), none, {0, 0, 0}, seen).segment == -1);
    }
}

TEST_CASE("nearest segment: the work a query does is counted", "[mesh][nearest]") {
    std::vector<plant::Segment> segs;
    for (int i = 0; i < 100; ++i) segs.push_back(seg({double(i), 0, 0}, {double(i) + 0.5, 0, 0}));
    const io::SegmentGrid g = io::build_segment_grid(segs);
    std::vector<uint32_t> seen;
    uint64_t work = 0;
    const io::Nearest n = io::nearest_segment(g, segs, {50.2, 0, 0}, seen, &work);
    CHECK(n.segment == 50);
    CHECK(work > 0);
    CHECK(work < 60); // a few cells and their segments, not all 100
}
