// Draws without barycentrics (DrawOptions::barycentrics = false) and draws
// into no G-buffer (rasterize_tiles): the colour-region style's fast path.
// Depth, id and prim must be a full draw's bytes on every SIMD target and
// the scalar reference; b1 and b2 must not be written at all.
#include <catch2/catch.hpp>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <atomic>
#include <limits>
#include <mutex>
#include <vector>

#include "core/rng.hpp"
#include "raster/limits.hpp"
#include "raster/primitives.hpp"
#include "scenes.hpp"
#include "support/raster_fixtures.hpp"
#include "support/sha256.hpp"

using namespace canopy;
using namespace canopy::test;

namespace {

// Triangles of 1 to 7 pixels at random depths (the stamp kernel and the
// scalar walk), as in simd_targets_test.
Scene small_triangles() {
    canopy::Rng rng(5);
    Scene s;
    for (int i = 0; i < 6000; ++i) {
        const float x = float(rng.uniform(-4.0, 154.0)), y = float(rng.uniform(-4.0, 134.0));
        const float z = float(rng.uniform(-0.4, 0.4));
        for (int k = 0; k < 3; ++k)
            s.mesh.positions.push_back({x + float(rng.uniform(0.0, 7.0)), y + float(rng.uniform(0.0, 7.0)),
                                        z + float(rng.uniform(-0.05, 0.05))});
        const uint32_t b = uint32_t(i) * 3;
        s.mesh.indices.insert(s.mesh.indices.end(), {b, b + 1, b + 2});
        s.mesh.object_ids.push_back(uint32_t(i % 7) + 1);
    }
    s.camera = pixel_camera(150, 130);
    return s;
}

// A coarse sphere: triangles tens of pixels wide (the row and two-row kernels).
Scene coarse_sphere() {
    Scene s = lit_sphere(150);
    s.mesh = raster::uv_sphere(6, 12, 1.0f);
    return s;
}

std::vector<Scene> scenes() {
    return {lit_sphere(150), coarse_sphere(), cutout_quad(150), interpenetrating(150), small_triangles()};
}

// The frame a TileConsumer sees, put back into G-buffer planes.
struct Collect final : raster::TileConsumer {
    raster::GBuffer* g = nullptr;
    std::vector<int>* seen = nullptr; // per tile, how often consumed
    std::mutex* lock = nullptr;
    void consume(const raster::TileView& v) const override {
        {
            std::lock_guard<std::mutex> l(*lock);
            ++(*seen)[size_t((v.y / raster::limits::kTileSize) * ((g->width + 63) / 64) +
                             v.x / raster::limits::kTileSize)];
        }
        for (int r = 0; r < v.height; ++r)
            for (int c = 0; c < v.width; ++c) {
                const size_t i = g->index(v.x + c, v.y + r), j = size_t(r) * v.stride + size_t(c);
                if (!v.prim) {
                    g->depth[i] = std::numeric_limits<float>::infinity();
                    g->prim[i] = g->id[i] = 0;
                    g->b1[i] = g->b2[i] = 0.0f;
                    continue;
                }
                g->depth[i] = v.depth[j];
                g->prim[i] = v.prim[j];
                g->id[i] = v.prim[j] ? v.id[j] : 0;
                if (v.b1) {
                    g->b1[i] = v.prim[j] ? v.b1[j] : 0.0f;
                    g->b2[i] = v.prim[j] ? v.b2[j] : 0.0f;
                }
            }
    }
};

} // namespace

TEST_CASE("a draw without barycentrics gives a full draw's depth, ids and prims, and writes no b1, b2",
          "[raster][simd][depth_id]") {
    const auto all = scenes();
    for (size_t k = 0; k < all.size(); ++k) {
        const Scene& s = all[k];
        raster::ThreadPool pool(2);
        const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
        for (int variant = 0; variant < 2; ++variant) {
            raster::DrawOptions opt;
            if (variant == 1) {
                opt.region = {3, 61, 140, 66};
                opt.scissor = {10, 64, 100, 50};
            }
            raster::GBuffer full;
            opt.scalar_reference = true;
            REQUIRE(raster::rasterize(cm, opt, full, pool));
            const std::string ref = sha256(full.depth) + sha256(full.prim) + sha256(full.id);
            size_t drawn = 0;
            for (uint32_t p : full.prim) drawn += p != 0;
            CHECK(drawn > 500);
            opt.barycentrics = false;
            for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
                hwy::SetSupportedTargetsForTest(target);
                for (bool scalar : {false, true}) {
                    INFO("scene " << k << ", variant " << variant << ", target " << hwy::TargetName(target)
                                  << ", scalar " << scalar);
                    opt.scalar_reference = scalar;
                    raster::GBuffer g;
                    g.resize(full.width, full.height);
                    std::fill(g.b1.begin(), g.b1.end(), 7.0f);
                    std::fill(g.b2.begin(), g.b2.end(), -3.0f);
                    REQUIRE(raster::rasterize(cm, opt, g, pool));
                    CHECK(sha256(g.depth) + sha256(g.prim) + sha256(g.id) == ref);
                    size_t touched = 0;
                    for (size_t i = 0; i < g.b1.size(); ++i) touched += g.b1[i] != 7.0f || g.b2[i] != -3.0f;
                    CHECK(touched == 0);
                }
            }
            hwy::SetSupportedTargetsForTest(0);
        }
    }
}

TEST_CASE("rasterize_tiles hands every tile over once with rasterize's values", "[raster][depth_id]") {
    const auto all = scenes();
    for (size_t k = 0; k < all.size(); ++k) {
        const Scene& s = all[k];
        for (int threads : {1, 3}) {
            raster::ThreadPool pool(threads);
            const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
            for (bool bary : {true, false}) {
                INFO("scene " << k << ", threads " << threads << ", barycentrics " << bary);
                raster::DrawOptions opt;
                opt.barycentrics = bary;
                opt.scissor = {10, 20, 120, 90};
                raster::GBuffer ref;
                REQUIRE(raster::rasterize(cm, opt, ref, pool));
                raster::GBuffer got;
                got.resize(ref.width, ref.height);
                if (!bary) got.b1 = ref.b1, got.b2 = ref.b2; // not written either way
                const int tiles = ((ref.width + 63) / 64) * ((ref.height + 63) / 64);
                std::vector<int> seen(size_t(tiles), 0);
                std::mutex lock;
                Collect c;
                c.g = &got;
                c.seen = &seen;
                c.lock = &lock;
                REQUIRE(raster::rasterize_tiles(cm, opt, c, pool));
                CHECK(seen == std::vector<int>(size_t(tiles), 1));
                CHECK(got.depth == ref.depth);
                CHECK(got.prim == ref.prim);
                CHECK(got.id == ref.id);
                CHECK(got.b1 == ref.b1);
                CHECK(got.b2 == ref.b2);
            }
        }
    }
}

TEST_CASE("rasterize_tiles refuses more triangles than one batch", "[raster][depth_id]") {
    const Scene s = lit_sphere(32);
    raster::ThreadPool pool(1);
    const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
    const std::vector<uint32_t> many(size_t(raster::limits::kBatchTriangles) + 1, 0u);
    raster::DrawOptions opt;
    opt.triangles = many;
    struct Nothing final : raster::TileConsumer {
        void consume(const raster::TileView&) const override {}
    } nothing;
    const Status st = raster::rasterize_tiles(cm, opt, nothing, pool);
    REQUIRE_FALSE(st);
    CHECK(st.error().kind == ErrorKind::LimitExceeded);
    CHECK(st.error().message == "rasterize_tiles: 1048577 triangles, more than one batch (1048576)");
}
