// Each paint's share of the foliage (synthesis.hpp paint_shares), by hand
// and on the paper preset's Fig. 9 synthesis, where every one of Table 2's
// nine colours must take at least 1 % of the default tree's foliage.
#include <catch2/catch.hpp>

#include "npr/regions/palette.hpp"
#include "npr/regions/render_regions.hpp"
#include "npr/regions/synthesis.hpp"
#include "plant/presets.hpp"

using namespace canopy;
using namespace canopy::npr::regions;

TEST_CASE("paint_shares weighs each leaf's composite by its pixels", "[regions][shares]") {
    // Two layers over the base; three leaves of 10, 30 and 0 pixels.
    const std::vector<std::vector<float>> masks = {{1.0f, 0.5f, 1.0f}, {0.0f, 0.5f, 1.0f}};
    const PaintShares s = paint_shares(masks, {10, 30, 0});
    REQUIRE(s.covers.size() == 3);
    // Leaf 0: all layer 1. Leaf 1: layer 2 takes 0.5, layer 1 0.25, the base 0.25.
    CHECK(s.covers[0] == Approx(30 * 0.25 / 40));
    CHECK(s.covers[1] == Approx((10 + 30 * 0.25) / 40));
    CHECK(s.covers[2] == Approx(30 * 0.5 / 40));
    // Dominant: leaf 0 -> layer 1, leaf 1 -> layer 2; the empty leaf counts nothing.
    CHECK(s.dominant == std::vector<double>{0.0, 0.25, 0.75});
    const PaintShares none = paint_shares(masks, {0, 0, 0});
    CHECK(none.covers == std::vector<double>{0.0, 0.0, 0.0});
}

TEST_CASE("Fig. 9: each of the nine colours takes at least 1 % of the foliage", "[regions][shares]") {
    const plant::Preset* p = plant::find_preset(plant::kDefaultPreset);
    auto t = plant::grow_preset(*p);
    REQUIRE(t);
    auto b = plant::bounds_of(t->model);
    const raster::Camera cam = raster::frame_bounds(
        glm::vec3(b.min), glm::vec3(b.max), glm::vec3(p->camera_direction), {0, 1, 0}, 35.0f, 256, 256);
    auto o = region_preset("paper");
    REQUIRE(o);
    REQUIRE(o->layers.size() == 8);
    raster::ThreadPool pool(2);
    RegionPasses ps;
    REQUIRE(render_regions(t->model, *o, cam, pool, &ps));
    REQUIRE(ps.shares.dominant.size() == 9);
    double sum = 0.0;
    for (size_t k = 0; k < 9; ++k) {
        INFO("paint " << k << (k ? " " + o->layers[k - 1].name : std::string(" base")));
        CHECK(ps.shares.dominant[k] >= 0.01);
        CHECK(ps.shares.covers[k] >= 0.01);
        sum += ps.shares.dominant[k];
    }
    CHECK(sum == Approx(1.0));
}
