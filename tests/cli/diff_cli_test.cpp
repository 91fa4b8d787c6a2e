// canopy diff and canopy hash through the program: exit codes, the one line,
// the JSON's exact fields, the heat map's exact pixels, and a pixel hash that
// does not depend on how the PNG was encoded.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

#include "core/hash.hpp"
#include "io/image_io.hpp"
#include "io/manifest.hpp"
#include "io/png_encode.hpp"
#include "io/texture_bind.hpp"
#include "support/cli_run.hpp"

using canopy::test::run_canopy;
using canopy::test::slurp;
using canopy::test::tmp;
using namespace canopy;

namespace {

raster::ImageRGBA8 image(int w, int h, const std::vector<std::array<uint8_t, 4>>& px) {
    raster::ImageRGBA8 im(w, h);
    for (size_t i = 0; i < px.size(); ++i)
        for (size_t c = 0; c < 4; ++c) im.pixels[i * 4 + c] = px[i][c];
    return im;
}

// The 3x2 case of tests/io_image/image_diff_test.cpp: B differs from A at
// (1,0) by 1 in red, at (0,1) by 255 in red, at (2,1) by 127 in alpha.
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

struct Files {
    std::string a = tmp("diff-a.png"), b = tmp("diff-b.png"), a2 = tmp("diff-a2.png"),
                tall = tmp("diff-tall.png"), corrupt = tmp("diff-corrupt.png"), text = tmp("diff-text.png"),
                heat = tmp("diff-heat.png");
    Files() {
        REQUIRE(io::write_png(a, a_image()).ok());
        REQUIRE(io::write_png(b, b_image()).ok());
        REQUIRE(io::write_png(a2, a_image()).ok());
        REQUIRE(io::write_png(tall, raster::ImageRGBA8(2, 3)).ok());
        // A's PNG with its IDAT cut short: a damaged file, not a missing one.
        const std::string png = slurp(a);
        { std::ofstream(corrupt, std::ios::binary) << png.substr(0, png.size() - 20); }
        { std::ofstream(text) << "not an image\n"; }
    }
    ~Files() {
        for (const std::string* f : {&a, &b, &a2, &tall, &corrupt, &text, &heat}) std::remove(f->c_str());
    }
};

} // namespace

TEST_CASE("canopy diff: equal images exit 0 with one line", "[cli][diff]") {
    Files f;
    std::string err, out;
    CHECK(run_canopy("diff " + f.a + " " + f.a2, &err, &out) == 0);
    CHECK(out == "equal: 3x2, identical pixels\n");
    CHECK(err.empty());
}

TEST_CASE("canopy diff: different images exit 1 and say how", "[cli][diff]") {
    Files f;
    std::string err, out;
    CHECK(run_canopy("diff " + f.a + " " + f.b, &err, &out) == 1);
    CHECK(out == "different: 3x2, 3 of 6 pixels differ (max difference r 255 g 0 b 0 a 127, PSNR 12.84 dB, "
                 "box 0,0 3x2)\n");
    CHECK(err.empty());
}

TEST_CASE("canopy diff: near images are equal within --tolerance and --max-pixels", "[cli][diff]") {
    Files f;
    std::string err, out;
    // Off by 1 in one pixel: --tolerance 1 forgives it, the two others remain.
    CHECK(run_canopy("diff --tolerance 1 " + f.a + " " + f.b, &err, &out) == 1);
    CHECK(out.rfind("different: 3x2, 2 of 6 pixels differ by more than 1 (", 0) == 0);
    CHECK(run_canopy("diff --tolerance 1 --max-pixels 2 " + f.a + " " + f.b, &err, &out) == 0);
    CHECK(out == "equal: 3x2, 2 of 6 pixels differ by more than 1 (2 allowed)\n");
    CHECK(run_canopy("diff --max-pixels 3 " + f.a + " " + f.b, &err, &out) == 0);
    CHECK(out == "equal: 3x2, 3 of 6 pixels differ (3 allowed)\n");
    CHECK(run_canopy("diff --tolerance 255 " + f.a + " " + f.b, &err, &out) == 0);
    CHECK(out == "equal: 3x2, 0 of 6 pixels differ by more than 255 (0 allowed)\n");
}

TEST_CASE("canopy diff: images of different sizes are different, with no heat map", "[cli][diff]") {
    Files f;
    std::string err, out;
    CHECK(run_canopy("diff --tolerance 255 --max-pixels 100 " + f.a + " " + f.tall + " --heatmap " + f.heat,
                     &err, &out) == 1);
    CHECK(out == "different: " + f.a + " is 3x2, " + f.tall + " is 2x3\n");
    CHECK(err == "canopy: " + f.heat + ": no heat map written: the images differ in size\n");
    CHECK_FALSE(std::ifstream(f.heat).good());
}

TEST_CASE("canopy diff: unreadable, corrupt and non-image files exit with their documented codes",
          "[cli][diff]") {
    Files f;
    std::string err, out;
    CHECK(run_canopy("diff " + f.a + " " + f.corrupt, &err, &out) == 3);
    CHECK(err.rfind("canopy: " + f.corrupt + ": corrupt image: ", 0) == 0);
    CHECK(err.find('\n') == err.size() - 1);
    CHECK(out.empty());
    CHECK(run_canopy("diff " + f.text + " " + f.a, &err) == 6);
    CHECK(err == "canopy: " + f.text + ": not a PNG or JPEG file (the image formats Canopy reads)\n");
    CHECK(run_canopy("diff /nonexistent/a.png " + f.a, &err) == 5);
    CHECK(err.rfind("canopy: /nonexistent/a.png: cannot open", 0) == 0);
    const std::string big = std::string(CANOPY_TEST_DATA) + "/images/limits/black_8193x8193_1bit.png";
    CHECK(run_canopy("diff " + f.a + " " + big, &err) == 4);
    CHECK(err == "canopy: " + big + ": image is 8193x8193; the limit is 67108864 pixels and 32768 a side\n");
}

TEST_CASE("canopy diff: bad usage exits 2", "[cli][diff]") {
    Files f;
    std::string err;
    CHECK(run_canopy("diff " + f.a, &err) == 2);
    CHECK(run_canopy("diff --tolerance 256 " + f.a + " " + f.b, &err) == 2);
    CHECK(err.find("--tolerance") != std::string::npos);
    CHECK(run_canopy("diff --max-pixels -1 " + f.a + " " + f.b, &err) == 2);
    CHECK(run_canopy("diff --heatmap '' " + f.a + " " + f.b, &err) == 2);
}

// `text` with each @A@, @B@ and @H@ replaced by the file names.
static std::string with_names(std::string text, const Files& f, const std::string& b) {
    for (auto [mark, name] : {std::pair<std::string, std::string>{"@A@", f.a}, {"@B@", b}, {"@H@", f.heat}})
        for (size_t at; (at = text.find(mark)) != std::string::npos;) text.replace(at, mark.size(), name);
    return text;
}

TEST_CASE("canopy diff --json: the exact fields", "[cli][diff]") {
    Files f;
    std::string err, out;
    CHECK(run_canopy("diff --json --tolerance 1 " + f.a + " " + f.b + " --heatmap " + f.heat, &err, &out) ==
          1);
    CHECK(out == with_names(R"({
    "a" : "@A@",
    "b" : "@B@",
    "bounding_box" : {
        "height" : 1,
        "width" : 3,
        "x" : 0,
        "y" : 1
    },
    "changed_pixels" : 3,
    "differing_pixels" : 2,
    "equal" : false,
    "heatmap" : "@H@",
    "max_difference" : {
        "a" : 127,
        "b" : 0,
        "g" : 0,
        "r" : 255
    },
    "max_pixels" : 0,
    "pixels" : 6,
    "psnr" : 12.8398,
    "same_size" : true,
    "size_a" : {
        "height" : 2,
        "width" : 3
    },
    "size_b" : {
        "height" : 2,
        "width" : 3
    },
    "tolerance" : 1
}
)",
                            f, f.b));
    // Identical images: PSNR is infinite, written "Infinity"; the box is empty.
    CHECK(run_canopy("diff --json " + f.a + " " + f.a2, &err, &out) == 0);
    CHECK(out.find("\"psnr\" : \"Infinity\",") != std::string::npos);
    CHECK(out.find("\"equal\" : true,") != std::string::npos);
    CHECK(out.find("\"width\" : 0,") != std::string::npos);
    // Different sizes: no pixel statistics at all.
    CHECK(run_canopy("diff --json " + f.a + " " + f.tall, &err, &out) == 1);
    CHECK(out == with_names(R"({
    "a" : "@A@",
    "b" : "@B@",
    "equal" : false,
    "max_pixels" : 0,
    "same_size" : false,
    "size_a" : {
        "height" : 2,
        "width" : 3
    },
    "size_b" : {
        "height" : 3,
        "width" : 2
    },
    "tolerance" : 0
}
)",
                            f, f.tall));
}

TEST_CASE("canopy diff --heatmap: the exact pixels of a small case", "[cli][diff]") {
    Files f;
    std::string err, out;
    CHECK(run_canopy("diff " + f.a + " " + f.b + " --heatmap " + f.heat, &err, &out) == 1);
    auto h = io::read_image(f.heat);
    REQUIRE(h.ok());
    REQUIRE(h->width == 3);
    REQUIRE(h->height == 2);
    const std::vector<uint8_t> want = {
        195, 195, 195, 255, // unchanged (10,20,30): a faded grey of A
        0,   0,   255, 255, // off by 1: blue
        254, 254, 254, 255, // unchanged, transparent: nearly white
        255, 0,   0,   255, // off by 255: red
        191, 191, 191, 255, // unchanged black
        255, 0,   171, 255, // off by 127: between magenta and red
    };
    CHECK(h->pixels == want);
    // To standard output: the PNG on stdout, the line on stderr.
    CHECK(run_canopy("diff " + f.a + " " + f.b + " --heatmap -", &err, &out) == 1);
    CHECK(err.rfind("different: 3x2, 3 of 6 pixels differ", 0) == 0);
    auto piped = io::decode_texture(out, "stdout");
    REQUIRE(piped.ok());
    CHECK(piped->rgba == want);
    // Equal images still get their heat map (all grey) when asked.
    CHECK(run_canopy("diff " + f.a + " " + f.a2 + " --heatmap " + f.heat, &err, &out) == 0);
    auto g = io::read_image(f.heat);
    REQUIRE(g.ok());
    CHECK(g->pixels[4] == 222); // (200,100,50) as faded grey
}

TEST_CASE("canopy hash: the same pixels encoded three ways hash the same", "[cli][hash]") {
    const raster::ImageRGBA8 im = b_image();
    const std::string ours = tmp("hash-ours.png"), stb = tmp("hash-stb.png"), chunk = tmp("hash-chunk.png"),
                      text = tmp("hash-text.png");
    REQUIRE(io::write_png(ours, im).ok());
    // stb_image_write, the encoder Canopy used before, at its own level and filters.
    REQUIRE(stbi_write_png(stb.c_str(), im.width, im.height, 4, im.pixels.data(), im.width * 4) != 0);
    // Paeth at level 12, and a tEXt chunk after IHDR (with its CRC).
    auto png = io::encode_png(im, {io::PngFilter::Paeth, 12});
    REQUIRE(png.ok());
    {
        auto crc = [](const std::string& s) {
            uint32_t c = 0xffffffffu;
            for (unsigned char ch : s) {
                c ^= ch;
                for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
            }
            return c ^ 0xffffffffu;
        };
        auto be32 = [](uint32_t v) {
            return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
        };
        const std::string body = std::string("tEXt") + "Comment" + '\0' + "another encoder";
        const std::string text_chunk = be32(uint32_t(body.size() - 4)) + body + be32(crc(body));
        std::ofstream(chunk, std::ios::binary) << png->substr(0, 33) + text_chunk + png->substr(33);
    }
    CHECK(slurp(ours) != slurp(stb));
    CHECK(slurp(ours) != slurp(chunk));
    CHECK(slurp(stb) != slurp(chunk));
    const std::string h = hex64(io::pixel_hash(im));
    std::string err, out;
    CHECK(run_canopy("hash " + ours + " " + stb + " " + chunk, &err, &out) == 0);
    CHECK(out == h + "  " + ours + "\n" + h + "  " + stb + "\n" + h + "  " + chunk + "\n");
    CHECK(err.empty());
    CHECK(run_canopy("diff " + ours + " " + chunk, &err, &out) == 0);
    // A file that cannot be read is reported, the others still hashed.
    { std::ofstream(text) << "hello\n"; }
    CHECK(run_canopy("hash " + text + " " + ours, &err, &out) == 6);
    CHECK(out == h + "  " + ours + "\n");
    CHECK(err == "canopy: " + text + ": not a PNG or JPEG file (the image formats Canopy reads)\n");
    CHECK(run_canopy("hash", &err, &out) == 2);
    for (const std::string* f : {&ours, &stb, &chunk, &text}) std::remove(f->c_str());
}
