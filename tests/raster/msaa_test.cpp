// Multisampling (DrawOptions::samples, raster/samples.hpp): each sample is
// exactly a one-sample draw of the scene moved by the sample's offset; two
// triangles sharing an edge cover every sample once; the resolve counts
// samples exactly; every SIMD target, thread count and the scalar reference
// give the same bytes; draws that cannot take samples refuse them.
#include <catch2/catch.hpp>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <mutex>
#include <vector>

#include "core/rng.hpp"
#include "raster/limits.hpp"
#include "raster/pipeline.hpp"
#include "raster/samples.hpp"
#include "raster/shade.hpp"
#include "scenes.hpp"
#include "support/raster_fixtures.hpp"
#include "support/sha256.hpp"

using namespace canopy;
using namespace canopy::test;

namespace {

// The tiles of a draw written back into one G-buffer per sample.
struct SampleSink final : raster::detail::TileSink {
    mutable std::vector<raster::GBuffer> g;
    mutable std::mutex m;
    void put(const raster::detail::TileBuffer& t, raster::GBuffer& out, int x, int y, int w, int h) const {
        for (int r = 0; r < h; ++r)
            for (int c = 0; c < w; ++c) {
                const size_t i = size_t(r) * raster::detail::kTileStride + size_t(c);
                const size_t o = out.index(x + c, y + r);
                out.depth[o] = t.depth[i];
                out.prim[o] = t.prim[i];
                out.b1[o] = t.prim[i] ? t.b1[i] : 0.0f;
                out.b2[o] = t.prim[i] ? t.b2[i] : 0.0f;
            }
    }
    void covered(const raster::detail::TileBuffer& t, int x, int y, int w, int h, int) const override {
        std::lock_guard<std::mutex> lock(m);
        put(t, g[0], x, y, w, h);
    }
    void covered_samples(const raster::detail::TileBuffer* const* t, int samples, int x, int y, int w, int h,
                         int) const override {
        std::lock_guard<std::mutex> lock(m);
        for (int k = 0; k < samples; ++k) put(*t[k], g[size_t(k)], x, y, w, h);
    }
    void empty(int, int, int, int, int) const override {} // the buffers start cleared
};

std::vector<raster::GBuffer> sample_buffers(const raster::ClipMesh& cm, raster::DrawOptions d,
                                            raster::ThreadPool& pool) {
    SampleSink sink;
    sink.g.resize(size_t(d.samples));
    for (raster::GBuffer& g : sink.g) g.resize(cm.camera.width, cm.camera.height);
    REQUIRE(raster::detail::draw_tiles(cm, d, sink, pool));
    return sink.g;
}

// A small-triangle soup over a 150x130 frame (partial tiles, triangles over
// the edges, depth fights), as the stamp-kernel test draws.
raster::Mesh soup(int count, double min_size = 0.5, double max_size = 30.0) {
    canopy::Rng rng(23);
    raster::Mesh m;
    for (int i = 0; i < count; ++i) {
        const float x = float(rng.uniform(-4.0, 154.0)), y = float(rng.uniform(-4.0, 134.0));
        const float z = float(rng.uniform(-0.4, 0.4));
        const float s = float(rng.uniform(min_size, max_size));
        for (int k = 0; k < 3; ++k)
            m.positions.push_back({x + float(rng.uniform(0.0, s)), y + float(rng.uniform(0.0, s)),
                                   z + float(rng.uniform(-0.05, 0.05))});
        const uint32_t b = uint32_t(i) * 3;
        m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
        m.object_ids.push_back(uint32_t(i % 7) + 1);
    }
    return m;
}

raster::Mesh rectangle(float x0, float y0, float x1, float y1) {
    return triangles({{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y0, 0}, {x1, y1, 0}, {x0, y1, 0}});
}

// Every sample of a multisampled draw of `m` over a w x h frame against the
// one-sample draw of the scene moved by minus the sample's offset (both
// under `scissor`, when it has an area).
void check_samples_are_moved_draws(const raster::Mesh& m, int w, int h, raster::Rect scissor = {}) {
    raster::ThreadPool pool(2);
    const raster::ClipMesh cm = raster::transform(m, pixel_camera(w, h), pool);
    for (int samples : {4, 8, 16}) {
        const auto pattern = raster::sample_pattern(samples);
        REQUIRE(pattern.size() == size_t(samples));
        for (bool scalar : {false, true}) {
            INFO(samples << " samples, scalar " << scalar);
            raster::DrawOptions d;
            d.samples = samples;
            d.scalar_reference = scalar;
            d.scissor = scissor;
            const std::vector<raster::GBuffer> got = sample_buffers(cm, d, pool);
            for (int k = 0; k < samples; ++k) {
                // The scene moved by minus the offset has its pixel centres on the sample.
                raster::ClipMesh moved = cm;
                for (raster::ClipMesh::Screen& s : moved.screen) {
                    s.x -= pattern[size_t(k)].x * (raster::limits::kSubpixel / 16);
                    s.y -= pattern[size_t(k)].y * (raster::limits::kSubpixel / 16);
                }
                raster::DrawOptions one;
                one.scalar_reference = scalar;
                one.scissor = scissor;
                raster::GBuffer ref;
                REQUIRE(raster::rasterize(moved, one, ref, pool));
                INFO("sample " << k);
                CHECK(sha256(got[size_t(k)].depth) == sha256(ref.depth));
                CHECK(sha256(got[size_t(k)].prim) == sha256(ref.prim));
                CHECK(sha256(got[size_t(k)].b1) == sha256(ref.b1));
                CHECK(sha256(got[size_t(k)].b2) == sha256(ref.b2));
            }
        }
    }
}

} // namespace

TEST_CASE("msaa: each sample is the one-sample draw moved by its offset", "[raster][msaa]") {
    check_samples_are_moved_draws(soup(3000), 150, 130);
}

TEST_CASE("msaa: big triangles: each sample is the one-sample draw moved by its offset", "[raster][msaa]") {
    // Triangles 60 to 300 pixels a side over a 300x260 frame: boxes wider
    // than int32 edge values allow (the samples' reference walk beside the
    // shared row kernel), many tiles each.
    check_samples_are_moved_draws(soup(60, 60.0, 300.0), 300, 260);
}

TEST_CASE("msaa: under a scissor, each sample is the one-sample draw moved by its offset", "[raster][msaa]") {
    // The scissor's edges inside tiles, so the samples' boxes (and their union)
    // are cut to it within a tile.
    check_samples_are_moved_draws(soup(3000, 0.5, 40.0), 150, 130, raster::Rect{7, 11, 120, 97});
}

TEST_CASE("msaa: clipped triangles: each sample is the one-sample draw at its points", "[raster][msaa]") {
    // Floors crossing the near plane, quads far past the guard band, and
    // small triangles beside them: clipped set-ups are one sample's each.
    raster::Mesh m = soup(400);
    const float f = 1e6f;
    const raster::Mesh big = triangles({{-3, -1, 3},
                                        {3, -1, 3},
                                        {3, -1, -30},
                                        {-3, -1, 3},
                                        {3, -1, -30},
                                        {-3, -1, -30},
                                        {-f, -f, -2},
                                        {f, -f, -2},
                                        {f, f, -2.5f},
                                        {0.2f, 0.3f, 0.5f},
                                        {0.9f, -0.2f, -6},
                                        {-0.7f, 0.1f, -4}});
    for (size_t i = 0; i < m.positions.size(); ++i)
        m.positions[i] = {(m.positions[i].x - 75.0f) / 40.0f, (m.positions[i].y - 65.0f) / 40.0f,
                          -2.0f - m.positions[i].z * 4.0f};
    const uint32_t base = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), big.positions.begin(), big.positions.end());
    for (uint32_t i : big.indices) m.indices.push_back(base + i);
    m.object_ids.resize(m.triangle_count(), 9);
    raster::ThreadPool pool(2);
    const raster::Camera cam =
        raster::look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0f, 150, 130, 0.1f, 100.0f);
    const raster::ClipMesh cm = raster::transform(m, cam, pool);
    size_t clipped = 0;
    for (size_t t = 0; t < m.triangle_count(); ++t) {
        uint32_t any = 0;
        for (int k = 0; k < 3; ++k) any |= cm.screen[m.indices[3 * t + size_t(k)]].outcode;
        clipped += (any & raster::detail::kNeedsClip) ? 1 : 0;
    }
    REQUIRE(clipped >= 4);
    for (int samples : {4, 16}) {
        const auto pattern = raster::sample_pattern(samples);
        for (bool scalar : {false, true}) {
            INFO(samples << " samples, scalar " << scalar);
            raster::DrawOptions d;
            d.samples = samples;
            d.scalar_reference = scalar;
            d.cull = raster::Cull::None;
            const std::vector<raster::GBuffer> got = sample_buffers(cm, d, pool);
            for (int k = 0; k < samples; ++k) {
                raster::DrawOptions one = d;
                one.samples = 1;
                SampleSink sink;
                sink.g.resize(1);
                sink.g[0].resize(cam.width, cam.height);
                REQUIRE(raster::detail::draw_tiles_at(cm, one, pattern[size_t(k)], sink, pool));
                const raster::GBuffer& ref = sink.g[0];
                INFO("sample " << k);
                size_t covered = 0;
                for (uint32_t p : ref.prim) covered += p != 0;
                CHECK(covered > 10000);
                CHECK(sha256(got[size_t(k)].depth) == sha256(ref.depth));
                CHECK(sha256(got[size_t(k)].prim) == sha256(ref.prim));
                CHECK(sha256(got[size_t(k)].b1) == sha256(ref.b1));
                CHECK(sha256(got[size_t(k)].b2) == sha256(ref.b2));
            }
        }
    }
}

TEST_CASE("msaa: a shared edge covers every sample once, and edge pixels count their samples",
          "[raster][msaa]") {
    raster::ThreadPool pool(1);
    // A rectangle over x < 50.25 of a 100x100 frame, split along its diagonal.
    const raster::Mesh m = rectangle(-10.0f, -10.0f, 50.25f, 110.0f);
    const raster::ClipMesh cm = raster::transform(m, pixel_camera(100, 100), pool);
    raster::LightSet lights;
    lights.ambient = glm::vec3(1.0f);
    raster::ShadeOptions so;
    so.background = glm::vec4(0.0f);
    for (int samples : {1, 4, 8, 16}) {
        INFO(samples << " samples");
        raster::DrawOptions d;
        d.samples = samples;
        raster::ImageRGBA8 img;
        REQUIRE(raster::render_phong(cm, d, lights, so, img, pool));
        // Column 50 (centre 50.5) is covered by the samples left of 50.25:
        // dx < -4/16. Each pattern has a quarter of them: alpha 64.
        int left = 0;
        for (const raster::SampleOffset& o : raster::sample_pattern(samples)) left += o.x < -4;
        const int expect50 = samples == 1 ? 0 : 64;
        CHECK((255 * left + samples / 2) / samples == expect50);
        for (int y = 0; y < 100; ++y) {
            INFO("row " << y);
            CHECK(int(img.at(49, y)[3]) == 255); // every sample once: the diagonal is watertight
            CHECK(int(img.at(50, y)[3]) == expect50);
            // Over a transparent background an edge keeps the triangle's colour.
            if (samples > 1)
                for (int c = 0; c < 3; ++c) CHECK(img.at(50, y)[c] == img.at(49, y)[c]);
            CHECK(int(img.at(51, y)[3]) == 0);
        }
        for (int x = 0; x < 49; ++x) CHECK(int(img.at(x, 37)[3]) == 255);
    }
}

TEST_CASE("msaa: render_phong's samples are the same bytes on every target, thread count and the reference",
          "[raster][msaa][simd]") {
    std::vector<Scene> scenes = {lit_sphere(150), cutout_quad(130), interpenetrating(100)};
    Scene sp;
    sp.mesh = soup(6000);
    sp.camera = pixel_camera(150, 130);
    sp.lights = raster::default_lights();
    scenes.push_back(sp);
    raster::ShadeOptions so;
    so.background = {0.1f, 0.2f, 0.3f, 0.5f};
    for (int samples : {4, 8, 16}) {
        std::vector<std::string> reference;
        for (const Scene& s : scenes) {
            raster::ThreadPool one(1);
            const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, one);
            raster::DrawOptions d;
            d.samples = samples;
            d.scalar_reference = true;
            raster::ImageRGBA8 img;
            REQUIRE(raster::render_phong(cm, d, s.lights, so, img, one));
            reference.push_back(sha256(img.pixels));
        }
        const auto targets = hwy::SupportedAndGeneratedTargets();
        for (int64_t target : targets) {
            hwy::SetSupportedTargetsForTest(target);
            (void)hwy::SupportedTargets();
            for (size_t i = 0; i < scenes.size(); ++i)
                for (int threads : {1, 3}) {
                    INFO(samples << " samples, target " << hwy::TargetName(target) << ", scene " << i << ", "
                                 << threads << " threads");
                    raster::ThreadPool pool(threads);
                    const raster::ClipMesh cm = raster::transform(scenes[i].mesh, scenes[i].camera, pool);
                    raster::DrawOptions d;
                    d.samples = samples;
                    raster::ImageRGBA8 img;
                    REQUIRE(raster::render_phong(cm, d, scenes[i].lights, so, img, pool));
                    CHECK(sha256(img.pixels) == reference[i]);
                }
        }
        hwy::SetSupportedTargetsForTest(0);
    }
}

TEST_CASE("msaa: a multisampled interior pixel is its one-sample colour when its samples agree",
          "[raster][msaa]") {
    // A flat, ambient-lit rectangle: one colour wherever it is drawn, so
    // inside it the resolve must give exactly the one-sample bytes.
    raster::ThreadPool pool(1);
    raster::Mesh m = rectangle(10.0f, 10.0f, 90.0f, 90.0f);
    raster::Material mat;
    mat.diffuse = {0.8f, 0.4f, 0.2f};
    mat.specular = glm::vec3(0.0f);
    m.materials.push_back(mat);
    const raster::ClipMesh cm = raster::transform(m, pixel_camera(100, 100), pool);
    raster::LightSet lights;
    lights.ambient = glm::vec3(1.0f);
    raster::ShadeOptions so;
    raster::ImageRGBA8 one, four;
    raster::DrawOptions d;
    REQUIRE(raster::render_phong(cm, d, lights, so, one, pool));
    d.samples = 4;
    REQUIRE(raster::render_phong(cm, d, lights, so, four, pool));
    for (int y = 11; y < 89; ++y)
        for (int x = 11; x < 89; ++x)
            for (int c = 0; c < 4; ++c) REQUIRE(four.at(x, y)[c] == one.at(x, y)[c]);
    // Its edges are pixel edges: every sample of a pixel agrees there too.
    CHECK(std::equal(one.pixels.begin(), one.pixels.end(), four.pixels.begin()));
}

TEST_CASE("msaa: sample counts and draws that cannot take samples are refused", "[raster][msaa]") {
    raster::ThreadPool pool(1);
    const Scene s = lit_sphere(64);
    const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
    raster::ImageRGBA8 img;
    raster::GBuffer g;
    for (int bad : {0, 2, 3, 5, 32, -4}) {
        raster::DrawOptions d;
        d.samples = bad;
        const Status st = raster::render_phong(cm, d, s.lights, {}, img, pool);
        REQUIRE(!st);
        CHECK(st.error().message == "rasterize: samples must be 1, 4, 8 or 16, not " + std::to_string(bad));
    }
    raster::DrawOptions d;
    d.samples = 4;
    const Status st = raster::rasterize(cm, d, g, pool);
    REQUIRE(!st);
    CHECK(st.error().message ==
          "rasterize: a multisampled draw goes to tiles (render_phong), not a G-buffer");
    struct Nothing final : raster::TileConsumer {
        void consume(const raster::TileView&) const override {}
    } nothing;
    CHECK(!raster::rasterize_tiles(cm, d, nothing, pool));
    CHECK(raster::sample_pattern(2).empty());
    CHECK(raster::valid_sample_count(16));
    CHECK(!raster::valid_sample_count(12));
}

TEST_CASE("over_straight: blend_over's bytes over an opaque pixel; two partial layers by their weights",
          "[raster][msaa]") {
    canopy::Rng rng(5);
    for (int i = 0; i < 20000; ++i) {
        uint8_t s[4], d[4];
        for (int c = 0; c < 4; ++c) {
            s[c] = uint8_t(rng.uniform(0.0, 256.0));
            d[c] = uint8_t(rng.uniform(0.0, 256.0));
        }
        d[3] = 255;
        uint8_t a[4], b[4];
        std::copy_n(d, 4, a);
        std::copy_n(d, 4, b);
        raster::blend_over(s, a);
        raster::over_straight(s, b);
        REQUIRE(std::equal(a, a + 4, b));
    }
    // Half-covered red over half-covered blue: alpha 0.5 + 0.25, colour 2:1.
    const uint8_t red[4] = {255, 0, 0, 128};
    uint8_t blue[4] = {0, 0, 255, 128};
    raster::over_straight(red, blue);
    CHECK(int(blue[3]) == 192);
    CHECK(int(blue[0]) == 170);
    CHECK(int(blue[2]) == 85);
    // Over nothing: the pixel itself; nothing over nothing: nothing.
    uint8_t none[4] = {0, 0, 0, 0};
    raster::over_straight(red, none);
    CHECK(std::equal(red, red + 4, none));
    uint8_t zero[4] = {9, 9, 9, 0};
    const uint8_t clear[4] = {1, 2, 3, 0};
    raster::over_straight(clear, zero);
    CHECK(int(zero[3]) == 0);
}
