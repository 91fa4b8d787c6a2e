// Every compiled SIMD target gives the scalar reference's bytes.
#include <catch2/catch.hpp>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <vector>

#include "core/rng.hpp"
#include "raster/pipeline.hpp"
#include "scenes.hpp"
#include "support/raster_fixtures.hpp"
#include "support/sha256.hpp"

using namespace canopy;
using namespace canopy::test;

TEST_CASE("each SIMD target matches the scalar reference bit for bit", "[raster][simd]") {
    std::vector<Scene> scenes = {lit_sphere(160), cutout_quad(130), interpenetrating(100), textured_mix(150)};
    std::vector<Rendered> reference;
    for (const auto& s : scenes) reference.push_back(render(s, 1, true));
    const auto targets = hwy::SupportedAndGeneratedTargets();
    REQUIRE(!targets.empty());
    for (int64_t target : targets) {
        hwy::SetSupportedTargetsForTest(target);
        (void)hwy::SupportedTargets();
        INFO("target " << hwy::TargetName(target));
        for (size_t i = 0; i < scenes.size(); ++i) {
            auto r = render(scenes[i], 2, false);
            CHECK(sha256(r.g.depth) == sha256(reference[i].g.depth));
            CHECK(sha256(r.g.prim) == sha256(reference[i].g.prim));
            CHECK(sha256(r.g.b1) == sha256(reference[i].g.b1));
            CHECK(sha256(r.g.b2) == sha256(reference[i].g.b2));
            CHECK(sha256(r.image.pixels) == sha256(reference[i].image.pixels));
        }
    }
    hwy::SetSupportedTargetsForTest(0);
    CHECK(targets.size() >= 2); // this x86-64 machine runs at least SSSE3/SSE4 and AVX2
}

TEST_CASE("small overlapping triangles give the scalar reference's bytes on every target",
          "[raster][simd][stamp]") {
    // 20 000 triangles of 1 to 7 pixels a side at random depths and windings,
    // over a 150x130 frame (partial tiles at the right and bottom), some
    // hanging over the frame's edges: the stamp kernel's boxes of 1 to 4
    // columns, tall and short, with depth fights between neighbours.
    canopy::Rng rng(11);
    raster::Mesh m;
    for (int i = 0; i < 20000; ++i) {
        const float x = float(rng.uniform(-4.0, 154.0)), y = float(rng.uniform(-4.0, 134.0));
        const float z = float(rng.uniform(-0.4, 0.4));
        for (int k = 0; k < 3; ++k)
            m.positions.push_back({x + float(rng.uniform(0.0, 7.0)), y + float(rng.uniform(0.0, 7.0)),
                                   z + float(rng.uniform(-0.05, 0.05))});
        const uint32_t b = uint32_t(i) * 3;
        m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
        m.object_ids.push_back(uint32_t(i % 7) + 1);
    }
    raster::ThreadPool pool(2);
    const raster::ClipMesh cm = raster::transform(m, pixel_camera(150, 130), pool);
    for (int variant = 0; variant < 2; ++variant) {
        raster::DrawOptions opt;
        if (variant == 1) {
            opt.region = {3, 61, 140, 66}; // tiles not aligned with the frame's
            opt.scissor = {10, 64, 100, 50};
        }
        const auto hashes = [&](bool scalar) {
            opt.scalar_reference = scalar;
            raster::GBuffer g;
            REQUIRE(raster::rasterize(cm, opt, g, pool));
            return sha256(g.depth) + sha256(g.prim) + sha256(g.b1) + sha256(g.b2) + sha256(g.id);
        };
        const std::string ref = hashes(true);
        for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
            hwy::SetSupportedTargetsForTest(target);
            INFO("target " << hwy::TargetName(target) << ", variant " << variant);
            CHECK(hashes(false) == ref);
        }
        hwy::SetSupportedTargetsForTest(0);
    }
}

TEST_CASE("differing_samples: the pixels whose samples hold another triangle, on every target",
          "[raster][simd][msaa]") {
    // Sample planes where each pixel agrees or not at random (a differing
    // sample anywhere from 1 to the last), for every row width 1 to 64 and
    // 4 and 16 samples, against a plain loop.
    canopy::Rng rng(5);
    std::vector<raster::detail::TileBuffer> tiles(16);
    const raster::detail::TileBuffer* t[16];
    for (int k = 0; k < 16; ++k) t[k] = &tiles[size_t(k)];
    for (size_t i = 0; i < sizeof tiles[0].prim / sizeof(uint32_t); ++i) {
        const uint32_t p0 = uint32_t(rng.uniform(0.0, 3.0));
        tiles[0].prim[i] = p0;
        const int odd = rng.uniform(0.0, 1.0) < 0.3 ? 1 + int(rng.uniform(0.0, 15.0)) : 0;
        for (int k = 1; k < 16; ++k) tiles[size_t(k)].prim[i] = k == odd ? p0 ^ (1u << (k + 8)) : p0;
    }
    const auto targets = hwy::SupportedAndGeneratedTargets();
    for (int64_t target : targets) {
        hwy::SetSupportedTargetsForTest(target);
        INFO("target " << hwy::TargetName(target));
        for (int samples : {4, 16})
            for (int r = 0; r < raster::limits::kTileSize; r += 7)
                for (int w = 1; w <= raster::limits::kTileSize; ++w) {
                    const size_t row = size_t(r) * raster::detail::kTileStride;
                    uint64_t want = 0;
                    for (int x = 0; x < w; ++x)
                        for (int k = 1; k < samples; ++k)
                            if (t[k]->prim[row + size_t(x)] != t[0]->prim[row + size_t(x)])
                                want |= uint64_t(1) << x;
                    INFO(samples << " samples, row " << r << ", width " << w);
                    CHECK(raster::detail::differing_samples(t, samples, row, w) == want);
                }
    }
    hwy::SetSupportedTargetsForTest(0);
}
