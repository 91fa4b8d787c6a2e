// render_phong (rasterize and shade fused tile by tile) gives exactly the
// bytes of rasterize followed by shade_phong: on every scene, region,
// scissor, triangle subset, thread count and path, and on an empty draw.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <limits>
#include <vector>

#include "raster/limits.hpp"
#include "raster/primitives.hpp"
#include "scenes.hpp"
#include "support/raster_fixtures.hpp"

using namespace canopy;
using namespace canopy::test;

namespace {

raster::ImageRGBA8 two_calls(const raster::ClipMesh& cm, const raster::DrawOptions& d, const Scene& s,
                             const raster::ShadeOptions& so, raster::ThreadPool& pool) {
    raster::GBuffer g;
    REQUIRE(raster::rasterize(cm, d, g, pool));
    raster::ImageRGBA8 img;
    raster::shade_phong(cm, g, s.lights, so, img, pool);
    return img;
}

// Pixels where the two images differ (0 = identical).
size_t differing(const raster::ImageRGBA8& a, const raster::ImageRGBA8& b) {
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    size_t n = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4)
        n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] ||
             a.pixels[i + 2] != b.pixels[i + 2] || a.pixels[i + 3] != b.pixels[i + 3];
    return n;
}

} // namespace

TEST_CASE("render_phong gives rasterize + shade_phong's bytes", "[raster][render_phong]") {
    // 150 pixels: tiles of 64, 64 and 22 columns, so partial tiles are covered.
    const std::vector<Scene> scenes = {lit_sphere(150), cutout_quad(150), interpenetrating(150)};
    const std::vector<uint32_t> subset = {5, 0, 3, 900, 901, 902, 1200, 64, 65};
    raster::ShadeOptions so;
    so.background = {0.1f, 0.2f, 0.3f, 0.5f};
    for (size_t k = 0; k < scenes.size(); ++k) {
        const Scene& s = scenes[k];
        for (int threads : {1, 3}) {
            raster::ThreadPool pool(threads);
            const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
            for (int variant = 0; variant < 5; ++variant) {
                raster::DrawOptions d;
                if (variant == 1) d.region = {37, 20, 90, 100};
                if (variant == 2) d.scissor = {30, 70, 50, 41};
                if (variant == 3 && s.mesh.triangle_count() > 902) d.triangles = subset;
                if (variant == 4) d.cull = raster::Cull::Back;
                for (bool scalar : {false, true}) {
                    d.scalar_reference = scalar;
                    so.scalar_reference = scalar;
                    INFO("scene " << k << ", threads " << threads << ", variant " << variant << ", scalar "
                                  << scalar);
                    const raster::ImageRGBA8 ref = two_calls(cm, d, s, so, pool);
                    raster::ImageRGBA8 fused(3, 3); // the wrong size: render_phong resizes it
                    REQUIRE(raster::render_phong(cm, d, s.lights, so, fused, pool));
                    CHECK(differing(ref, fused) == 0);
                }
            }
        }
    }
}

TEST_CASE("flat colours: those objects' pixels take their colour unlit, the others are shaded as before",
          "[raster][render_phong]") {
    const Scene s = interpenetrating(150);
    raster::ThreadPool pool(2);
    const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
    raster::GBuffer g;
    REQUIRE(raster::rasterize(cm, {}, g, pool));
    uint32_t max_id = 0;
    for (uint32_t id : g.id) max_id = std::max(max_id, id);
    REQUIRE(max_id >= 2); // some objects flat (ids below 2), some lit
    const std::vector<uint32_t> flat = {0xdeadbeefu, 0x11223344u};
    for (bool scalar : {false, true}) {
        raster::ShadeOptions so;
        so.background = {0.1f, 0.2f, 0.3f, 0.5f};
        so.scalar_reference = scalar;
        raster::ImageRGBA8 lit;
        raster::shade_phong(cm, g, s.lights, so, lit, pool);
        so.flat_colours = flat;
        raster::ImageRGBA8 got, shaded;
        REQUIRE(raster::render_phong(cm, {}, s.lights, so, got, pool));
        raster::shade_phong(cm, g, s.lights, so, shaded, pool);
        CHECK(differing(got, shaded) == 0);
        size_t flat_pixels = 0, lit_pixels = 0;
        for (size_t i = 0; i < g.prim.size(); ++i) {
            uint32_t want;
            std::memcpy(&want, &lit.pixels[4 * i], 4);
            if (g.prim[i] != 0 && g.id[i] < flat.size()) {
                want = flat[g.id[i]];
                ++flat_pixels;
            } else if (g.prim[i] != 0) {
                ++lit_pixels;
            }
            uint32_t have;
            std::memcpy(&have, &got.pixels[4 * i], 4);
            if (have != want) FAIL("pixel " << i);
        }
        CHECK(flat_pixels > 1000);
        CHECK(lit_pixels > 1000);
    }
}

TEST_CASE("render_phong of nothing is the background, and errors are rasterize's", "[raster][render_phong]") {
    Scene s = lit_sphere(70);
    raster::ThreadPool pool(2);
    const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
    raster::ShadeOptions so;
    so.background = {1.0f, 0.0f, 0.0f, 1.0f};
    raster::DrawOptions d;
    raster::Mesh empty;
    empty.materials = s.mesh.materials;
    const raster::ClipMesh ce = raster::transform(empty, s.camera, pool);
    raster::ImageRGBA8 img;
    REQUIRE(raster::render_phong(ce, d, s.lights, so, img, pool));
    REQUIRE(img.width == 70);
    REQUIRE(img.height == 70);
    size_t red = 0;
    for (size_t i = 0; i < img.pixels.size(); i += 4)
        red += img.pixels[i] == 255 && img.pixels[i + 1] == 0 && img.pixels[i + 2] == 0 &&
               img.pixels[i + 3] == 255;
    CHECK(red == 70 * 70);

    d.region = {0, 0, -4, 10};
    Status bad = raster::render_phong(cm, d, s.lights, so, img, pool);
    REQUIRE_FALSE(bad);
    CHECK(bad.error().message == "rasterize: region must be 1 to 16384 pixels a side");
    d.region = {};
    const uint32_t out_of_range = uint32_t(s.mesh.triangle_count());
    d.triangles = std::span<const uint32_t>(&out_of_range, 1);
    bad = raster::render_phong(cm, d, s.lights, so, img, pool);
    REQUIRE_FALSE(bad);
    CHECK(bad.error().message == "rasterize: triangle " + std::to_string(out_of_range) + " out of range");
}

TEST_CASE("draws of more than one batch keep what earlier batches drew", "[raster][render_phong][batch]") {
    // 1 051 250 triangles of a fine grid at depth 0.5 fill the frame (more
    // than limits::kBatchTriangles, so two batches); after them a quad in
    // front (batch 2) must show, and a quad behind must not.
    const int W = 128, H = 128, n = 725;
    raster::Mesh m = raster::grid(n, n, 0, 0, float(W), float(H));
    const uint32_t big = uint32_t(m.triangle_count());
    REQUIRE(big > raster::limits::kBatchTriangles);
    raster::Mesh front = raster::grid(1, 1, 10, 20, 50, 90), back = raster::grid(1, 1, 60, 0, 120, 128);
    for (auto& p : front.positions) p.z = 0.2f;
    for (auto& p : back.positions) p.z = -0.2f;
    raster::append(m, front);
    raster::append(m, back);
    m.material_ids.clear(); // one default material for all
    m.materials.clear();
    raster::ThreadPool pool(2);
    const raster::ClipMesh cm = raster::transform(m, pixel_camera(W, H), pool);
    raster::GBuffer g;
    const Status st = raster::rasterize(cm, {}, g, pool);
    INFO((st ? std::string() : st.error().message));
    REQUIRE(st);
    size_t in_front = 0, grid_pixels = 0, wrong = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const uint32_t tri = (g.prim[g.index(x, y)] & ~raster::kBackFaceBit) - 1;
            const bool f = x >= 10 && x < 50 && y >= 20 && y < 90; // centres strictly inside
            if (f) {
                in_front += tri == big || tri == big + 1;
                wrong += tri != big && tri != big + 1;
            } else {
                grid_pixels += tri < big;
                wrong += tri >= big;
            }
        }
    CHECK(in_front == 40 * 70);
    CHECK(grid_pixels == size_t(W * H - 40 * 70));
    CHECK(wrong == 0);
    // render_phong takes rasterize + shade_phong for a draw this big: the same bytes.
    const Scene s{m, pixel_camera(W, H), raster::default_lights()};
    raster::ImageRGBA8 fused;
    REQUIRE(raster::render_phong(cm, {}, s.lights, {}, fused, pool));
    CHECK(differing(two_calls(cm, {}, s, {}, pool), fused) == 0);
}

namespace {

// render_phong_tiles' tiles written back into an image and a depth buffer
// of the region; counts the tiles and checks each is inside the region.
struct Collect final : raster::ShadedTileConsumer {
    raster::ImageRGBA8* img;
    std::vector<float>* depth;
    std::vector<uint32_t>* prim;
    mutable std::atomic<int> tiles{0};
    void consume(const raster::ShadedTile& t) const override {
        ++tiles;
        for (int y = 0; y < t.g.height; ++y)
            for (int x = 0; x < t.g.width; ++x) {
                const size_t i = size_t(t.g.y + y) * size_t(img->width) + size_t(t.g.x + x);
                if (!t.g.prim) { // untouched: the background, empty
                    (*prim)[i] = 0;
                    continue;
                }
                const size_t k = size_t(y) * t.g.stride + size_t(x);
                (*depth)[i] = t.g.depth[k];
                (*prim)[i] = t.g.prim[k];
                std::copy_n(t.rgba + size_t(y) * t.rgba_stride + size_t(x) * 4, 4, &img->pixels[i * 4]);
            }
    }
};

} // namespace

TEST_CASE("render_phong_tiles hands on render_phong's colours and rasterize's depth",
          "[raster][render_phong]") {
    const std::vector<Scene> scenes = {lit_sphere(150), cutout_quad(150), interpenetrating(150)};
    raster::ShadeOptions so;
    so.background = {0.1f, 0.2f, 0.3f, 0.5f};
    for (size_t k = 0; k < scenes.size(); ++k) {
        const Scene& s = scenes[k];
        for (int threads : {1, 3}) {
            raster::ThreadPool pool(threads);
            const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
            for (int variant = 0; variant < 2; ++variant) {
                INFO("scene " << k << ", threads " << threads << ", variant " << variant);
                raster::DrawOptions d;
                if (variant == 1) d.region = {37, 20, 90, 100};
                const raster::ImageRGBA8 ref = two_calls(cm, d, s, so, pool);
                raster::GBuffer g;
                REQUIRE(raster::rasterize(cm, d, g, pool));
                raster::ImageRGBA8 img(ref.width, ref.height);
                // Untouched tiles are left to the caller: start from the reference there.
                const uint8_t bg[4] = {raster::to_u8(0.1f), raster::to_u8(0.2f), raster::to_u8(0.3f),
                                       raster::to_u8(0.5f)};
                for (size_t i = 0; i < img.pixels.size(); i += 4) std::copy_n(bg, 4, &img.pixels[i]);
                std::vector<float> depth(g.depth.size(), std::numeric_limits<float>::infinity());
                std::vector<uint32_t> prim(g.prim.size(), 7);
                Collect c;
                c.img = &img;
                c.depth = &depth;
                c.prim = &prim;
                REQUIRE(raster::render_phong_tiles(cm, d, s.lights, so, c, pool));
                const int tiles_x = (ref.width + 63) / 64, tiles_y = (ref.height + 63) / 64;
                CHECK(c.tiles.load() == tiles_x * tiles_y);
                CHECK(differing(ref, img) == 0);
                CHECK(prim == g.prim);
                for (size_t i = 0; i < depth.size(); ++i)
                    if (g.prim[i] != 0) REQUIRE(depth[i] == g.depth[i]);
            }
        }
    }
}
