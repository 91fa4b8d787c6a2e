// io/image_diff: counts, tolerance, max-pixels, bounding box, PSNR and the
// heat map's exact pixels on a 3x2 case worked out by hand.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "io/image_diff.hpp"

using namespace canopy;

namespace {

raster::ImageRGBA8 image(int w, int h, const std::vector<std::array<uint8_t, 4>>& px) {
    raster::ImageRGBA8 im(w, h);
    for (size_t i = 0; i < px.size(); ++i)
        for (size_t c = 0; c < 4; ++c) im.pixels[i * 4 + c] = px[i][c];
    return im;
}

// A: row 0 (10,20,30,255) (200,100,50,255) (0,0,0,0)
//    row 1 (255,255,255,255) (0,0,0,255) (128,64,32,128)
// B differs at (1,0) by 1 in red, at (0,1) by 255 in red, at (2,1) by 127 in alpha.
raster::ImageRGBA8 a_image() {
    return image(3, 2,
                 {{10, 20, 30, 255},
                  {200, 100, 50, 255},
                  {0, 0, 0, 0},
                  {255, 255, 255, 255},
                  {0, 0, 0, 255},
                  {128, 64, 32, 128}});
}
raster::ImageRGBA8 b_image() {
    return image(3, 2,
                 {{10, 20, 30, 255},
                  {201, 100, 50, 255},
                  {0, 0, 0, 0},
                  {0, 255, 255, 255},
                  {0, 0, 0, 255},
                  {128, 64, 32, 255}});
}

} // namespace

TEST_CASE("compare_images: equal images", "[io][diff]") {
    const auto a = a_image();
    const io::ImageDiff d = io::compare_images(a, a, {});
    CHECK(d.same_size);
    CHECK(d.equal);
    CHECK(d.pixels == 6);
    CHECK(d.differing == 0);
    CHECK(d.changed == 0);
    CHECK(d.max_diff == std::array<int, 4>{0, 0, 0, 0});
    CHECK(d.box.width == 0);
    CHECK(std::isinf(io::psnr_db(d)));
}

TEST_CASE("compare_images: counts, maxima, box and PSNR of a small case", "[io][diff]") {
    const io::ImageDiff d = io::compare_images(a_image(), b_image(), {});
    CHECK_FALSE(d.equal);
    CHECK(d.differing == 3);
    CHECK(d.changed == 3);
    CHECK(d.max_diff == std::array<int, 4>{255, 0, 0, 127});
    CHECK(d.squared_error == 1 + 255 * 255 + 127 * 127);
    CHECK(d.box.x == 0);
    CHECK(d.box.y == 0);
    CHECK(d.box.width == 3);
    CHECK(d.box.height == 2);
    CHECK(io::psnr_db(d) == 12.8398); // 10 log10(255^2 / (81155 / 24)), to 1e-4
}

TEST_CASE("compare_images: --tolerance and --max-pixels", "[io][diff]") {
    // Tolerance 1 forgives the red off by 1: two pixels differ, in row 1 only.
    const io::ImageDiff t = io::compare_images(a_image(), b_image(), {1, 0});
    CHECK_FALSE(t.equal);
    CHECK(t.differing == 2);
    CHECK(t.changed == 3);
    CHECK(t.box.x == 0);
    CHECK(t.box.y == 1);
    CHECK(t.box.width == 3);
    CHECK(t.box.height == 1);
    CHECK(io::compare_images(a_image(), b_image(), {1, 2}).equal);
    CHECK_FALSE(io::compare_images(a_image(), b_image(), {1, 1}).equal);
    CHECK(io::compare_images(a_image(), b_image(), {0, 3}).equal);
    CHECK(io::compare_images(a_image(), b_image(), {255, 0}).equal);
    CHECK(io::compare_images(a_image(), b_image(), {254, 0}).differing == 1);
}

TEST_CASE("compare_images: different sizes are different", "[io][diff]") {
    const raster::ImageRGBA8 a(3, 2), b(2, 3);
    const io::ImageDiff d = io::compare_images(a, b, {255, 1000});
    CHECK_FALSE(d.same_size);
    CHECK_FALSE(d.equal);
    CHECK(d.pixels == 0);
    CHECK(io::diff_heatmap(a, b, {}).pixels.empty());
}

TEST_CASE("diff_heatmap: the exact pixels of the small case", "[io][diff]") {
    const raster::ImageRGBA8 h = io::diff_heatmap(a_image(), b_image(), {});
    REQUIRE(h.width == 3);
    REQUIRE(h.height == 2);
    const std::vector<uint8_t> want = {
        195, 195, 195, 255, // unchanged (10,20,30): luma 18 -> 191 + 18/4
        0,   0,   255, 255, // off by 1: blue
        254, 254, 254, 255, // unchanged, transparent: white -> 191 + 255/4
        255, 0,   0,   255, // off by 255: red
        191, 191, 191, 255, // unchanged black
        255, 0,   171, 255, // off by 127: between magenta (64) and red (255)
    };
    CHECK(h.pixels == want);
    // With tolerance 1 the pixel off by 1 is a faded grey of A's (200,100,50).
    const raster::ImageRGBA8 t = io::diff_heatmap(a_image(), b_image(), {1, 0});
    CHECK(std::vector<uint8_t>(t.pixels.begin() + 4, t.pixels.begin() + 8) ==
          std::vector<uint8_t>{222, 222, 222, 255});
}

TEST_CASE("heat_colour runs blue, magenta, red; faded_grey stays pale", "[io][diff]") {
    CHECK(io::heat_colour(1) == std::array<uint8_t, 3>{0, 0, 255});
    CHECK(io::heat_colour(64) == std::array<uint8_t, 3>{255, 0, 255});
    CHECK(io::heat_colour(255) == std::array<uint8_t, 3>{255, 0, 0});
    CHECK(io::heat_colour(32) == std::array<uint8_t, 3>{125, 0, 255});
    CHECK(io::faded_grey(0, 0, 0, 255) == 191);
    CHECK(io::faded_grey(255, 255, 255, 255) == 254);
    CHECK(io::faded_grey(128, 64, 32, 128) == 232);
}
