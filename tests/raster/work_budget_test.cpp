// raster/work_budget: a draw charges each triangle's clipped pixel box before
// covering anything, refuses past the limit, and never changes a pixel.
#include <catch2/catch.hpp>

#include <limits>

#include "raster/rasterizer.hpp"
#include "support/raster_fixtures.hpp"

using namespace canopy;
using canopy::test::pixel_camera;

namespace {

// A 10x10-pixel triangle (box 11x11: the pixels holding its corners) and one
// reaching past the 64x64 frame on two sides (box clipped to the frame).
raster::Mesh two_triangles() {
    return canopy::test::triangles(
        {{2, 2, 0}, {12, 2, 0}, {2, 12, 0}, {-8, -8, 0}, {200, -8, 0}, {-8, 200, 0}});
}

bool same(const raster::GBuffer& a, const raster::GBuffer& b) {
    return a.width == b.width && a.height == b.height && a.depth == b.depth && a.id == b.id &&
           a.prim == b.prim && a.b1 == b.b1 && a.b2 == b.b2;
}

} // namespace

TEST_CASE("work budget: a draw charges its triangles' clipped boxes and keeps every pixel",
          "[raster][budget]") {
    const raster::Mesh mesh = two_triangles();
    for (int threads : {1, 2}) {
        raster::ThreadPool pool(threads);
        const raster::ClipMesh cm = raster::transform(mesh, pixel_camera(64, 64), pool);
        raster::GBuffer plain, budgeted;
        REQUIRE(raster::rasterize(cm, {}, plain, pool));
        raster::WorkBudget budget(1'000'000, "");
        raster::DrawOptions d;
        d.budget = &budget;
        REQUIRE(raster::rasterize(cm, d, budgeted, pool));
        CHECK(budget.used == 121 + 64 * 64);
        CHECK(same(plain, budgeted));
        // A region: the big triangle's box is clipped to it.
        raster::WorkBudget b2(1'000'000, "");
        raster::DrawOptions r;
        r.budget = &b2;
        r.region = {0, 0, 32, 16};
        REQUIRE(raster::rasterize(cm, r, budgeted, pool));
        CHECK(b2.used == 121 + 32 * 16);
    }
}

TEST_CASE("work budget: past the limit the draw fails before covering, for every later draw too",
          "[raster][budget]") {
    const raster::Mesh mesh = two_triangles();
    raster::ThreadPool pool(1);
    const raster::ClipMesh cm = raster::transform(mesh, pixel_camera(64, 64), pool);
    raster::WorkBudget budget(121 + 4096 - 1, "");
    raster::DrawOptions d;
    d.budget = &budget;
    raster::GBuffer g;
    Status s = raster::rasterize(cm, d, g, pool);
    REQUIRE(!s);
    CHECK(s.error().kind == ErrorKind::LimitExceeded);
    CHECK(s.error().message == "the drawing passes its work budget of 4216 pixel visits");
    // Shared by draws: the first fits, the second passes it.
    raster::WorkBudget shared(4096 + 121 + 50, "the frame is too much work");
    const uint32_t big = 1, small = 0;
    d.budget = &shared;
    d.triangles = std::span<const uint32_t>(&big, 1);
    REQUIRE(raster::rasterize(cm, d, g, pool));
    d.triangles = std::span<const uint32_t>(&small, 1);
    REQUIRE(raster::rasterize(cm, d, g, pool));
    Status again = raster::rasterize(cm, d, g, pool);
    REQUIRE(!again);
    CHECK(again.error().message == "the frame is too much work");
    // Limit 0 is no bound; so is no budget.
    raster::WorkBudget none(0, "");
    d.budget = &none;
    for (int i = 0; i < 3; ++i) CHECK(raster::rasterize(cm, d, g, pool));
}

TEST_CASE("work budget: triangles behind one side of the view, non-finite or needing clipping",
          "[raster][budget]") {
    raster::ThreadPool pool(1);
    const float inf = std::numeric_limits<float>::infinity();
    // Wholly left of the frame (in the guard band): nothing. A NaN corner: dropped, nothing.
    // One reaching past the guard band: clipped, charged the whole frame.
    const raster::Mesh mesh = canopy::test::triangles({{-40, 0, 0},
                                                       {-20, 0, 0},
                                                       {-30, 10, 0},
                                                       {0, 0, 0},
                                                       {inf, 0, 0},
                                                       {0, 10, 0},
                                                       {0, 0, 0},
                                                       {1e6f, 0, 0},
                                                       {0, 10, 0}});
    const raster::ClipMesh cm = raster::transform(mesh, pixel_camera(64, 64), pool);
    raster::WorkBudget budget(1'000'000, "");
    raster::DrawOptions d;
    d.budget = &budget;
    raster::GBuffer g;
    REQUIRE(raster::rasterize(cm, d, g, pool));
    CHECK(budget.used == 64 * 64);
}
