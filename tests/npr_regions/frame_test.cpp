// Whole frames: golden bytes, thread-count invariance, SIMD targets vs the
// scalar reference, passes and the background.
#include <catch2/catch.hpp>

#include <cstring>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include "npr/regions/lookup.hpp"
#include "npr/regions/palette.hpp"
#include "npr/regions/render_regions.hpp"
#include "plant/presets.hpp"
#include "support/golden.hpp"

using namespace canopy;
using namespace canopy::npr::regions;

namespace {

const plant::TreeModel& tree() {
    static const plant::TreeModel m = [] {
        auto t = plant::grow_preset(*plant::find_preset("broadleaf"));
        REQUIRE(t);
        return t->model;
    }();
    return m;
}

raster::Camera camera(int size) {
    auto b = plant::bounds_of(tree());
    return raster::frame_bounds(glm::vec3(b.min), glm::vec3(b.max),
                                glm::vec3(plant::find_preset("broadleaf")->camera_direction), {0, 1, 0},
                                35.0f, size, size);
}

raster::ImageRGBA8 frame(const std::string& preset, int threads, bool scalar, RegionPasses* passes = nullptr,
                         int samples = 1) {
    auto o = region_preset(preset);
    REQUIRE(o);
    raster::ThreadPool pool(threads);
    RegionRenderOptions ro;
    ro.scalar_reference = scalar;
    ro.samples = samples;
    auto f = render_regions(tree(), *o, camera(160), pool, passes, ro);
    REQUIRE(f);
    return f->image;
}

} // namespace

TEST_CASE("region frames match their golden images at 1 and 2 threads", "[regions][golden]") {
    for (std::string preset : {"paper", "oil", "watercolor"}) {
        INFO(preset);
        auto one = frame(preset, 1, false);
        auto two = frame(preset, 2, false);
        CHECK(one.pixels == two.pixels);
        CHECK(test::check_golden("regions_" + preset + "_160", one) == "");
    }
}

TEST_CASE("multisampled region frames: golden, any thread count, every target, the reference",
          "[regions][golden][msaa]") {
    const auto one = frame("oil", 1, false, nullptr, 4);
    CHECK(test::check_golden("regions_oil_160_4x", one) == "");
    CHECK(frame("oil", 2, false, nullptr, 4).pixels == one.pixels);
    CHECK(frame("oil", 1, true, nullptr, 4).pixels == one.pixels);
    for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        (void)hwy::SupportedTargets();
        INFO("target " << hwy::TargetName(target));
        CHECK(frame("oil", 2, false, nullptr, 16).pixels == frame("oil", 1, true, nullptr, 16).pixels);
    }
    hwy::SetSupportedTargetsForTest(0);
    // Pixels inside a leaf keep the one-sample colour; edges are mixed.
    const auto single = frame("oil", 1, false);
    size_t same = 0, partial = 0;
    for (size_t i = 0; i < one.pixels.size(); i += 4) {
        same += std::memcmp(&one.pixels[i], &single.pixels[i], 4) == 0;
        partial += one.pixels[i + 3] != 0 && one.pixels[i + 3] != 255;
    }
    CHECK(same > one.pixels.size() / 4 / 2);
    CHECK(partial > 100);
    // The passes of a multisampled frame: its grey passes and shares from a
    // one-sample G-buffer beside it (the same as at one sample), its
    // composite the multisampled frame itself.
    RegionPasses p4, p1;
    const auto with4 = frame("oil", 1, false, &p4, 4);
    const auto with1 = frame("oil", 1, false, &p1, 1);
    CHECK(with4.pixels == one.pixels);
    CHECK(with1.pixels == single.pixels);
    REQUIRE(p4.images.size() == p1.images.size());
    for (size_t k = 0; k < p4.images.size(); ++k) {
        INFO(p4.images[k].name);
        CHECK(p4.images[k].name == p1.images[k].name);
        if (p4.images[k].name == "composite")
            CHECK(p4.images[k].image.pixels == one.pixels);
        else
            CHECK(p4.images[k].image.pixels == p1.images[k].image.pixels);
    }
    CHECK(p4.shares.covers == p1.shares.covers);
    CHECK(p4.shares.dominant == p1.shares.dominant);
}

TEST_CASE("multisampled photoreal bark: lit once per pixel and triangle, leaves their flat paint",
          "[regions][msaa]") {
    auto o = region_preset("oil");
    REQUIRE(o);
    o->branches = BranchStyle::Photoreal;
    const auto draw = [&](int samples, int threads, bool scalar, RegionPasses* passes = nullptr) {
        raster::ThreadPool pool(threads);
        RegionRenderOptions ro;
        ro.samples = samples;
        ro.scalar_reference = scalar;
        ro.trace_leaves = true;
        auto f = render_regions(tree(), *o, camera(160), pool, passes, ro);
        REQUIRE(f);
        return std::move(*f);
    };
    const RegionFrame one = draw(1, 1, false), four = draw(4, 1, false);
    CHECK(draw(4, 2, false).image.pixels == four.image.pixels);
    CHECK(draw(4, 1, true).image.pixels == four.image.pixels);
    // The leaves' counts come from pixel centres, as at one sample.
    CHECK(four.leaf_pixels == one.leaf_pixels);
    // Inside a leaf or the bark the one-sample colour; the edges mixed; the
    // bark lit (many colours), not flat paint.
    size_t same = 0, partial = 0;
    for (size_t i = 0; i < one.image.pixels.size(); i += 4) {
        same += std::memcmp(&one.image.pixels[i], &four.image.pixels[i], 4) == 0;
        partial += four.image.pixels[i + 3] != 0 && four.image.pixels[i + 3] != 255;
    }
    CHECK(same > one.image.pixels.size() / 4 * 8 / 10);
    CHECK(partial > 100);
    CHECK(same < one.image.pixels.size() / 4);
    RegionPasses p4;
    const RegionFrame with = draw(4, 1, false, &p4);
    CHECK(with.image.pixels == four.image.pixels);
    REQUIRE(!p4.images.empty());
    CHECK(p4.images.back().name == "composite");
    CHECK(p4.images.back().image.pixels == four.image.pixels);
}

TEST_CASE("resolve_ids: every SIMD target gives the scalar bytes", "[regions][simd]") {
    std::vector<uint32_t> ids(1037), table(300);
    uint64_t x = 12345;
    for (auto& id : ids) {
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        id = uint32_t(x >> 33) % 400; // a quarter beyond the table: left as they are
    }
    for (size_t i = 0; i < table.size(); ++i) table[i] = uint32_t(i * 2654435761u);
    std::vector<uint8_t> want(ids.size() * 4, 7);
    resolve_ids_scalar(ids.data(), ids.size(), table.data(), uint32_t(table.size()), want.data());
    size_t kept = 0;
    for (size_t i = 0; i < ids.size(); ++i) kept += ids[i] >= table.size() && want[4 * i] == 7;
    CHECK(kept == size_t(std::count_if(ids.begin(), ids.end(), [](uint32_t v) { return v >= 300; })));
    auto reference = frame("paper", 2, true);
    const auto targets = hwy::SupportedAndGeneratedTargets();
    for (int64_t target : targets) {
        hwy::SetSupportedTargetsForTest(target);
        (void)hwy::SupportedTargets();
        INFO("target " << hwy::TargetName(target));
        std::vector<uint8_t> got(ids.size() * 4, 7);
        resolve_ids(ids.data(), ids.size(), table.data(), uint32_t(table.size()), got.data());
        CHECK(got == want);
        CHECK(frame("paper", 2, false).pixels == reference.pixels);
    }
    hwy::SetSupportedTargetsForTest(0);
    CHECK(targets.size() >= 2);
}

TEST_CASE("resolve_tile_row: every SIMD target gives the scalar bytes, ids and watched flag",
          "[regions][simd]") {
    // Rows of 1 to 70 pixels (vector bodies and scalar tails); prim 0 (not
    // drawn) on about a third, ids beyond the table on about a quarter.
    std::vector<uint32_t> id(70), prim(70), table(300);
    for (size_t i = 0; i < table.size(); ++i) table[i] = uint32_t(i * 2654435761u);
    uint64_t x = 777;
    const auto next = [&] {
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        return uint32_t(x >> 33);
    };
    size_t watched_rows = 0, rows = 0;
    for (size_t n = 1; n <= id.size(); ++n)
        for (int rep = 0; rep < 4; ++rep) {
            for (size_t i = 0; i < n; ++i) {
                id[i] = next() % 400;
                prim[i] = next() % 3 == 0 ? 0u : next() | 1u;
            }
            const uint32_t watch = rep == 3 ? 0u : 250u + uint32_t(rep);
            std::vector<uint8_t> want(n * 4, 7);
            std::vector<uint32_t> want_ids(n, 99);
            const bool want_seen =
                resolve_tile_row_scalar(id.data(), prim.data(), n, table.data(), uint32_t(table.size()),
                                        want.data(), want_ids.data(), watch);
            for (size_t i = 0; i < n; ++i) {
                CHECK(want_ids[i] == (prim[i] ? id[i] : 0u));
                if (prim[i] != 0 && want_ids[i] < table.size())
                    CHECK(std::memcmp(&want[4 * i], &table[want_ids[i]], 4) == 0);
                else
                    CHECK(want[4 * i] == 7);
            }
            ++rows;
            watched_rows += want_seen;
            for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
                hwy::SetSupportedTargetsForTest(target);
                INFO("target " << hwy::TargetName(target) << ", n " << n << ", rep " << rep);
                std::vector<uint8_t> got(n * 4, 7);
                std::vector<uint32_t> got_ids(n, 99);
                const bool seen = resolve_tile_row(id.data(), prim.data(), n, table.data(),
                                                   uint32_t(table.size()), got.data(), got_ids.data(), watch);
                CHECK(seen == want_seen);
                CHECK(got == want);
                CHECK(got_ids == want_ids);
            }
            hwy::SetSupportedTargetsForTest(0);
        }
    // Both answers of the watched flag occur.
    CHECK(watched_rows > 20);
    CHECK(watched_rows < rows);
}

TEST_CASE("passes: each SLF per generation, each layer mask, the composite", "[regions]") {
    RegionPasses passes;
    auto img = frame("oil", 2, false, &passes);
    REQUIRE(passes.images.size() == 1 + 4 * 4 + 3 + 1);
    CHECK(passes.images[0].name == "slf_diffuse");
    CHECK(passes.images[1].name == "slf_spherical_g1");
    CHECK(passes.images[17].name == "mask_1_Inner_Darkness");
    CHECK(passes.images.back().name == "composite");
    CHECK(passes.images.back().image.pixels == img.pixels);
}

TEST_CASE("transparent background, or over a painting at a position", "[regions]") {
    auto img = frame("oil", 1, false);
    CHECK(img.at(0, 0)[3] == 0); // corner: no tree
    size_t opaque = 0;
    for (size_t i = 3; i < img.pixels.size(); i += 4) {
        CHECK((img.pixels[i] == 0 || img.pixels[i] == 255));
        opaque += img.pixels[i] == 255;
    }
    CHECK(opaque > 1000);
    raster::ImageRGBA8 bg(300, 200);
    for (size_t i = 0; i < bg.pixels.size(); i += 4) bg.pixels[i] = 200, bg.pixels[i + 3] = 255;
    auto o = region_preset("oil");
    o->background = &bg;
    o->background_x = 100;
    o->background_y = 20;
    raster::ThreadPool pool(1);
    auto f = render_regions(tree(), *o, camera(160), pool);
    REQUIRE(f);
    REQUIRE(f->image.width == 300);
    REQUIRE(f->image.height == 200);
    CHECK(std::memcmp(f->image.at(0, 0), bg.at(0, 0), 4) == 0);
    size_t moved = 0;
    for (int y = 0; y < 160; ++y)
        for (int x = 0; x < 160; ++x)
            if (img.at(x, y)[3] == 255)
                moved += std::memcmp(f->image.at(x + 100, y + 20), img.at(x, y), 4) == 0;
    CHECK(moved == opaque);
}

TEST_CASE("bad options are errors naming the field", "[regions]") {
    auto o = region_preset("oil");
    o->facing_rate = 1.5;
    raster::ThreadPool pool(1);
    auto f = render_regions(tree(), *o, camera(32), pool);
    REQUIRE(!f);
    CHECK(f.error().message == "regions: facing rate must be in [0, 1], got 1.500000");
}

TEST_CASE("the colour pipeline: the base and a palette's paint come out byte for byte", "[regions][colour]") {
    // docs/colour.md: palette colours are display colours and the style
    // lights nothing after the masks, so a leaf wholly under one paint is
    // that paint's bytes; with no layer, the base colour's.
    RegionOptions o;
    o.branches = BranchStyle::Hidden;
    o.base_color = {118, 165, 120};
    raster::ThreadPool pool(1);
    for (int layers = 0; layers < 2; ++layers) {
        if (layers) {
            RegionLayer l;
            l.name = "all";
            l.color = {12, 200, 77};
            l.contrast = {0.0f, 0.0f}; // a hard step at 0: every leaf's value reaches it
            o.layers = {l};
        }
        const Rgb8 want = layers ? Rgb8{12, 200, 77} : o.base_color;
        auto f = render_regions(tree(), o, camera(96), pool);
        REQUIRE(f);
        size_t leaf = 0, other = 0;
        for (size_t i = 0; i < f->image.pixels.size(); i += 4) {
            const uint8_t* p = &f->image.pixels[i];
            if (p[3] == 0) continue;
            ++leaf;
            other += p[0] != want[0] || p[1] != want[1] || p[2] != want[2] || p[3] != 255;
        }
        CHECK(leaf > 500);
        CHECK(other == 0);
    }
}
