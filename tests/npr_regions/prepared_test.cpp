// Frames from prepared geometry: the same bytes as a full frame, and a
// geometry used with another eye, facing rate or branch style is refused.
#include <catch2/catch.hpp>

#include "npr/regions/palette.hpp"
#include "npr/regions/render_regions.hpp"
#include "plant/presets.hpp"
#include "plant/wind.hpp"

#include <cmath>

using namespace canopy;
using namespace canopy::npr::regions;

namespace {
struct Scene {
    plant::TreeModel model;
    raster::Camera camera;
};
const Scene& scene() {
    static const Scene s = [] {
        auto t = plant::grow_preset(*plant::find_preset("broadleaf"));
        REQUIRE(t);
        auto b = plant::bounds_of(t->model);
        return Scene{t->model, raster::frame_bounds(glm::vec3(b.min), glm::vec3(b.max), glm::vec3(0, 0.2f, 1),
                                                    {0, 1, 0}, 35.0f, 96, 96)};
    }();
    return s;
}
} // namespace

TEST_CASE("prepared geometry (and a reused G-buffer) gives the full frame's bytes for any light and layers",
          "[regions]") {
    const Scene& s = scene();
    auto o = region_preset("paper");
    REQUIRE(o);
    auto geo = prepare_region_geometry(s.model, *o, s.camera);
    REQUIRE(geo);
    CHECK(geo->branch_id == uint32_t(s.model.leaves.size()) + 1);
    CHECK(geo->faced.leaves.size() == s.model.leaves.size());
    raster::ThreadPool pool(2);
    raster::GBuffer scratch; // kept across frames
    RegionRenderOptions reuse;
    reuse.gbuffer = &scratch;
    for (double longitude : {50.0, -120.0}) {
        RegionOptions v = *o;
        v.light_longitude = longitude;
        v.layers.resize(3);
        v.layers[1].color = {250, 10, 10};
        auto full = render_regions(s.model, v, s.camera, pool);
        auto prepared = render_regions(*geo, v, s.camera, pool);
        auto reused = render_regions(*geo, v, s.camera, pool, nullptr, reuse);
        REQUIRE(full);
        REQUIRE(prepared);
        REQUIRE(reused);
        CHECK(full->image.pixels == prepared->image.pixels);
        CHECK(full->image.pixels == reused->image.pixels);
        // A plain frame is resolved tile by tile; one with passes draws
        // into the G-buffer given.
        if (longitude == 50.0) CHECK(scratch.width == 0);
        RegionPasses ps;
        REQUIRE(render_regions(*geo, v, s.camera, pool, &ps, reuse));
        CHECK(scratch.width == 96);
        CHECK(ps.images.back().image.pixels == full->image.pixels);
        CHECK(full->triangles == prepared->triangles);
        CHECK(full->triangles == geo->mesh.triangle_count());
    }
}

// The tile-by-tile frame (no G-buffer) against the G-buffer's: a frame
// with passes takes the G-buffer path, and its "composite" is the frame.
TEST_CASE("a frame resolved tile by tile is the G-buffer frame's bytes, leaf pixel counts included",
          "[regions]") {
    const Scene& s = scene();
    auto o = region_preset("oil");
    REQUIRE(o);
    for (BranchStyle b : {BranchStyle::Palette, BranchStyle::Hidden})
        for (int threads : {1, 3})
            for (bool scalar : {false, true}) {
                RegionOptions v = *o;
                v.branches = b;
                raster::ThreadPool pool(threads);
                RegionRenderOptions ro;
                ro.trace_leaves = true;
                ro.scalar_reference = scalar;
                auto tiles = render_regions(s.model, v, s.camera, pool, nullptr, ro);
                RegionPasses ps;
                auto gbuf = render_regions(s.model, v, s.camera, pool, &ps, ro);
                REQUIRE(tiles);
                REQUIRE(gbuf);
                REQUIRE(ps.images.back().name == "composite");
                CHECK(ps.images.back().image.pixels == tiles->image.pixels);
                CHECK(gbuf->image.pixels == tiles->image.pixels);
                CHECK(gbuf->leaf_pixels == tiles->leaf_pixels);
                CHECK(gbuf->leaf_layer == tiles->leaf_layer);
                size_t covered = 0, opaque = 0;
                for (uint32_t n : tiles->leaf_pixels) covered += n;
                for (size_t i = 3; i < tiles->image.pixels.size(); i += 4)
                    opaque += tiles->image.pixels[i] != 0;
                CHECK(covered > 500);     // the crown fills much of the 96x96 frame
                CHECK(covered <= opaque); // leaves, plus branches when drawn
                if (b == BranchStyle::Hidden) CHECK(covered == opaque);
            }
}

TEST_CASE("prepared geometry refuses another eye, facing rate or branch style", "[regions]") {
    const Scene& s = scene();
    auto o = region_preset("oil");
    REQUIRE(o);
    auto geo = prepare_region_geometry(s.model, *o, s.camera);
    REQUIRE(geo);
    raster::ThreadPool pool(1);
    raster::Camera moved = s.camera;
    moved.eye.x += 0.5f;
    auto e = render_regions(*geo, *o, moved, pool);
    REQUIRE_FALSE(e);
    CHECK(e.error().message == "regions: the camera's eye is not the one the geometry was prepared for");
    raster::Camera turned = s.camera;
    turned.view[3][0] += 0.25f; // same eye field, another view
    e = render_regions(*geo, *o, turned, pool);
    REQUIRE_FALSE(e);
    CHECK(e.error().message == "regions: the camera's view is not the one the geometry was prepared for");
    RegionOptions f = *o;
    f.facing_rate = 0.5;
    e = render_regions(*geo, f, s.camera, pool);
    REQUIRE_FALSE(e);
    CHECK(e.error().message == "regions: the facing rate is not the one the geometry was prepared for");
    RegionOptions h = *o;
    h.branches = BranchStyle::Hidden;
    e = render_regions(*geo, h, s.camera, pool);
    REQUIRE_FALSE(e);
    CHECK(e.error().message == "regions: the branch style is not the one the geometry was prepared for");
    RegionOptions bad = *o;
    bad.facing_rate = 2.0;
    auto g = prepare_region_geometry(s.model, bad, s.camera);
    REQUIRE_FALSE(g);
    CHECK(g.error().message == "regions: facing rate must be in [0, 1], got 2.000000");
}

// A shading prepared once for the shot (prepare_region_shading) against one
// made every frame: the same bytes for every eye of a turntable, facing rate
// and branch style, still and in wind with the SLFs on the rest pose.
TEST_CASE("a shot's prepared shading gives every frame's bytes", "[regions][shading]") {
    const Scene& s = scene();
    auto o = region_preset("paper");
    REQUIRE(o);
    // The broadleaf, and its first leaf alone: a one-leaf cluster's spherical
    // sum vanishes, and its fallback normal follows the leaf's facing.
    plant::TreeModel one = s.model;
    one.leaves.resize(1);
    raster::ThreadPool pool(2);
    const plant::TreeModel* trees[] = {&s.model, &one};
    for (const plant::TreeModel* tree : trees) {
        auto shading = prepare_region_shading(*tree);
        REQUIRE(shading);
        CHECK(shading->leaves == tree->leaves.size());
        size_t fallbacks = 0;
        for (const auto& g : shading->fixed.fallback)
            for (uint8_t f : g) fallbacks += f;
        CHECK(fallbacks == (tree == &one ? 4u : 0u));
        plant::WindParams wind;
        wind.strength = 1.5;
        auto rig = plant::rig_tree(*tree, wind);
        REQUIRE(rig);
        const plant::TreeModel posed = plant::posed_tree(*tree, plant::pose_at(*rig, 0.7));
        for (double azimuth : {0.0, 100.0, 230.0})
            for (double rate : {0.0, 0.6, 1.0}) {
                INFO("leaves " << tree->leaves.size() << ", azimuth " << azimuth << ", facing rate " << rate);
                RegionOptions v = *o;
                v.facing_rate = rate;
                const double a = azimuth * 3.14159265358979 / 180.0;
                const auto b = plant::bounds_of(s.model);
                const raster::Camera cam = raster::frame_bounds(
                    glm::vec3(b.min), glm::vec3(b.max),
                    glm::vec3(float(std::sin(a)), 0.2f, float(std::cos(a))), {0, 1, 0}, 35.0f, 96, 96);
                RegionRenderOptions each, once;
                once.shading = &*shading;
                RegionPasses p1, p2; // every SLF's pass, so a change in any shows
                auto a1 = render_regions(*tree, v, cam, pool, &p1, each);
                auto a2 = render_regions(*tree, v, cam, pool, &p2, once);
                REQUIRE(a1);
                REQUIRE(a2);
                CHECK(a1->image.pixels == a2->image.pixels);
                REQUIRE(p1.images.size() == p2.images.size());
                for (size_t k = 0; k < p1.images.size(); ++k) {
                    INFO(p1.images[k].name);
                    CHECK(p1.images[k].image.pixels == p2.images[k].image.pixels);
                }
                // In wind, the SLFs on the rest pose.
                each.shading_tree = once.shading_tree = tree;
                p1.images.clear();
                p2.images.clear();
                auto w1 = render_regions(posed, v, cam, pool, &p1, each);
                auto w2 = render_regions(posed, v, cam, pool, &p2, once);
                REQUIRE(w1);
                REQUIRE(w2);
                CHECK(w1->image.pixels == w2->image.pixels);
                for (size_t k = 0; k < p1.images.size(); ++k) {
                    INFO(p1.images[k].name);
                    CHECK(p1.images[k].image.pixels == p2.images[k].image.pixels);
                }
            }
    }
    // A shading of another tree's leaf count is refused.
    auto shading = prepare_region_shading(one);
    REQUIRE(shading);
    RegionRenderOptions wrong;
    wrong.shading = &*shading;
    auto e = render_regions(s.model, *o, s.camera, pool, nullptr, wrong);
    REQUIRE_FALSE(e);
    CHECK(e.error().message ==
          "regions: the prepared shading has 1 leaves, the tree " + std::to_string(s.model.leaves.size()));
}
