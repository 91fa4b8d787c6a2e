// Golden images, compared by the SHA-256 of their pixels (PNGs in tests/golden/ for eyes).
#include <catch2/catch.hpp>

#include "scenes.hpp"
#include "support/golden.hpp"
#include "support/sha256.hpp"

using namespace canopy;
using namespace canopy::test;

TEST_CASE("golden: lit sphere", "[raster][golden]") {
    auto r = render(lit_sphere(128), 1, false);
    CHECK(check_golden("raster_lit_sphere", r.image) == "");
}

TEST_CASE("golden: textured quad with alpha cutout", "[raster][golden]") {
    auto r = render(cutout_quad(128), 1, false);
    CHECK(check_golden("raster_cutout_quad", r.image) == "");
}

TEST_CASE("golden: interpenetrating triangles", "[raster][golden]") {
    auto r = render(interpenetrating(128), 1, false);
    CHECK(check_golden("raster_interpenetrating", r.image) == "");
    raster::ImageRGBA8 ids;
    raster::shade_ids(r.g, {}, ids);
    CHECK(check_golden("raster_interpenetrating_ids", ids) == "");
}

// Multisampled (raster/samples.hpp): render_phong at 4 and 16 samples.
raster::ImageRGBA8 multisampled(const Scene& s, int samples) {
    raster::ThreadPool pool(1);
    const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
    raster::DrawOptions d;
    d.samples = samples;
    raster::ImageRGBA8 img;
    REQUIRE(raster::render_phong(cm, d, s.lights, {}, img, pool));
    return img;
}

TEST_CASE("golden: lit sphere at 4 samples, textured cutout quad at 16", "[raster][golden][msaa]") {
    CHECK(check_golden("raster_lit_sphere_4x", multisampled(lit_sphere(128), 4)) == "");
    CHECK(check_golden("raster_cutout_quad_16x", multisampled(cutout_quad(128), 16)) == "");
}

TEST_CASE("a sub-rectangle draw gives exactly the whole-frame pixels there", "[raster][region]") {
    Scene s = lit_sphere(128);
    raster::ThreadPool pool(1);
    raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
    raster::GBuffer whole, part;
    REQUIRE(raster::rasterize(cm, {}, whole, pool).ok());
    raster::DrawOptions opt;
    opt.region = {37, 21, 50, 77};
    REQUIRE(raster::rasterize(cm, opt, part, pool).ok());
    int diffs = 0;
    for (int y = 0; y < part.height; ++y)
        for (int x = 0; x < part.width; ++x) {
            size_t a = whole.index(x + 37, y + 21), b = part.index(x, y);
            diffs +=
                whole.depth[a] != part.depth[b] || whole.prim[a] != part.prim[b] || whole.b1[a] != part.b1[b];
        }
    CHECK(diffs == 0);
}

TEST_CASE("a scissor keeps the whole-frame pixels inside and leaves the rest untouched",
          "[raster][scissor]") {
    Scene s = lit_sphere(128);
    raster::ThreadPool pool(2);
    raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
    raster::GBuffer whole, cut;
    REQUIRE(raster::rasterize(cm, {}, whole, pool).ok());
    raster::DrawOptions opt;
    opt.scissor = {40, 30, 33, 71};
    REQUIRE(raster::rasterize(cm, opt, cut, pool).ok());
    int inside_diffs = 0, outside_written = 0, inside_covered = 0;
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) {
            size_t i = whole.index(x, y);
            bool in = x >= 40 && x < 73 && y >= 30 && y < 101;
            if (in) {
                inside_diffs += whole.prim[i] != cut.prim[i] || whole.depth[i] != cut.depth[i];
                inside_covered += cut.prim[i] != 0;
            } else {
                outside_written += cut.prim[i] != 0;
            }
        }
    CHECK(inside_diffs == 0);
    CHECK(inside_covered > 1000);
    CHECK(outside_written == 0);
}
