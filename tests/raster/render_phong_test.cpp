// render_phong (rasterize and shade fused tile by tile) gives exactly the
// bytes of rasterize followed by shade_phong: on every scene, region,
// scissor, triangle subset, thread count and path, and on an empty draw.
#include <catch2/catch.hpp>

#include <vector>

#include "scenes.hpp"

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
