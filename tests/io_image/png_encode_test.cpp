// io/png_encode (libdeflate): every PNG it writes decodes with stb_image to
// the very pixels given, for every filter, level and channel count; the
// chunks are well formed (lengths, CRCs, order); the same input gives the
// same bytes.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include <stb/stb_image.h>

#include "io/image_io.hpp"
#include "io/png_encode.hpp"
#include "io/texture_bind.hpp"

using namespace canopy;

namespace {

// A reference CRC-32 (PNG's, bit by bit), independent of libdeflate's.
uint32_t crc32_ref(const uint8_t* p, size_t n) {
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

uint32_t get32(const std::string& s, size_t at) {
    const auto* p = reinterpret_cast<const uint8_t*>(s.data() + at);
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

// The chunk types in order, checking each length and CRC.
std::vector<std::string> chunks(const std::string& png) {
    std::vector<std::string> types;
    REQUIRE(png.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
    size_t at = 8;
    while (at < png.size()) {
        REQUIRE(at + 12 <= png.size());
        const uint32_t len = get32(png, at);
        REQUIRE(at + 12 + len <= png.size());
        types.push_back(png.substr(at + 4, 4));
        const uint32_t crc = get32(png, at + 8 + len);
        CHECK(crc == crc32_ref(reinterpret_cast<const uint8_t*>(png.data() + at + 4), len + 4));
        at += 12 + len;
    }
    CHECK(at == png.size());
    return types;
}

// Pixels with smooth runs, edges and noise, like a render and unlike one.
std::vector<uint8_t> test_pixels(int w, int h, int channels, uint64_t seed) {
    std::vector<uint8_t> px(size_t(w) * size_t(h) * size_t(channels));
    uint64_t s = seed;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) {
                s = s * 6364136223846793005ull + 1442695040888963407ull;
                const bool noisy = (x / 7 + y / 5) % 3 == 0;
                const int v = noisy ? int(s >> 56) : (x * 3 + y * 5 + c * 40) & 255;
                px[(size_t(y) * size_t(w) + size_t(x)) * size_t(channels) + size_t(c)] = uint8_t(v);
            }
    return px;
}

std::vector<uint8_t> stb_decode(const std::string& png, int channels, int* w, int* h) {
    int comp = 0;
    stbi_uc* d = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()), int(png.size()), w, h,
                                       &comp, channels);
    REQUIRE(d != nullptr);
    CHECK(comp == channels);
    std::vector<uint8_t> out(d, d + size_t(*w) * size_t(*h) * size_t(channels));
    stbi_image_free(d);
    return out;
}

} // namespace

TEST_CASE("encode_png: stb_image decodes every filter, level and channel count to the same pixels",
          "[io][png]") {
    const io::PngFilter filters[] = {io::PngFilter::None, io::PngFilter::Sub, io::PngFilter::Up,
                                     io::PngFilter::Average, io::PngFilter::Paeth};
    const int sizes[][2] = {{1, 1}, {2, 3}, {17, 9}, {64, 1}, {1, 40}, {100, 37}};
    int encoded = 0;
    for (int channels : {1, 2, 3, 4})
        for (const auto& sz : sizes)
            for (io::PngFilter f : filters)
                for (int level : {0, 1, 2, 6, 12}) {
                    INFO("channels " << channels << " size " << sz[0] << "x" << sz[1] << " filter " << int(f)
                                     << " level " << level);
                    const auto px = test_pixels(sz[0], sz[1], channels, uint64_t(sz[0] * 131 + channels));
                    auto png = io::encode_png(px.data(), sz[0], sz[1], channels, size_t(sz[0] * channels),
                                              {f, level});
                    REQUIRE(png.ok());
                    CHECK(chunks(*png) == std::vector<std::string>{"IHDR", "IDAT", "IEND"});
                    int w = 0, h = 0;
                    CHECK(stb_decode(*png, channels, &w, &h) == px);
                    CHECK(w == sz[0]);
                    CHECK(h == sz[1]);
                    ++encoded;
                }
    CHECK(encoded == 4 * 6 * 5 * 5);
}

TEST_CASE("encode_png: a row stride longer than the row is honoured", "[io][png]") {
    const int w = 5, h = 4, stride = 32;
    std::vector<uint8_t> padded(size_t(stride * h), 0xEE), tight;
    for (int y = 0; y < h; ++y)
        for (int i = 0; i < w * 3; ++i) {
            padded[size_t(y * stride + i)] = uint8_t(y * 40 + i);
            tight.push_back(uint8_t(y * 40 + i));
        }
    auto png = io::encode_png(padded.data(), w, h, 3, size_t(stride));
    REQUIRE(png.ok());
    int dw = 0, dh = 0;
    CHECK(stb_decode(*png, 3, &dw, &dh) == tight);
}

TEST_CASE("encode_png: a real render re-encodes to its pixels, the same bytes every time", "[io][png]") {
    // A golden image (written by whichever encoder was current): decode,
    // encode with the default options, decode through Canopy's own reader.
    auto golden = io::read_image(std::string(CANOPY_GOLDEN) + "/blobs_broadleaf_256.png");
    REQUIRE(golden.ok());
    auto a = io::encode_png(*golden), b = io::encode_png(*golden);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(*a == *b);
    auto back = io::decode_texture(*a, "re-encoded.png");
    REQUIRE(back.ok());
    CHECK(back->width == golden->width);
    CHECK(back->height == golden->height);
    CHECK(back->rgba == golden->pixels);
    // The defaults: no filter, libdeflate level 1, opaque as RGB (bench/png).
    const io::PngEncodeOptions def;
    CHECK(def.filter == io::PngFilter::None);
    CHECK(def.level == 1);
    CHECK(def.opaque_as_rgb);
}

TEST_CASE("encode_png: an opaque RGBA image is written as RGB and decodes to the same RGBA pixels",
          "[io][png]") {
    const io::PngFilter filters[] = {io::PngFilter::None, io::PngFilter::Sub, io::PngFilter::Up,
                                     io::PngFilter::Average, io::PngFilter::Paeth};
    for (int w : {1, 5, 33})
        for (io::PngFilter f : filters)
            for (int level : {0, 1, 6}) {
                INFO("width " << w << " filter " << int(f) << " level " << level);
                const int h = 7;
                raster::ImageRGBA8 im(w, h);
                im.pixels = test_pixels(w, h, 4, uint64_t(w));
                for (size_t i = 3; i < im.pixels.size(); i += 4) im.pixels[i] = 255;
                auto png = io::encode_png(im, {f, level});
                REQUIRE(png.ok());
                CHECK(uint8_t((*png)[25]) == 2); // RGB
                int dw = 0, dh = 0, comp = 0;
                stbi_uc* d = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png->data()),
                                                   int(png->size()), &dw, &dh, &comp, 4);
                REQUIRE(d != nullptr);
                CHECK(comp == 3);
                CHECK(std::vector<uint8_t>(d, d + im.pixels.size()) == im.pixels);
                stbi_image_free(d);
                auto back = io::decode_texture(*png, "rgb.png");
                REQUIRE(back.ok());
                CHECK(back->rgba == im.pixels);
                // One alpha below 255, or the option off: RGBA.
                CHECK(uint8_t((*io::encode_png(im, {f, level, false}))[25]) == 6);
                im.pixels[im.pixels.size() - 1] = 254;
                auto rgba = io::encode_png(im, {f, level});
                REQUIRE(rgba.ok());
                CHECK(uint8_t((*rgba)[25]) == 6);
                CHECK(io::decode_texture(*rgba, "rgba.png")->rgba == im.pixels);
            }
}

TEST_CASE("encode_png: grey images are colour type 0; IHDR says what was written", "[io][png]") {
    raster::ImageGray8 g(3, 2);
    for (size_t i = 0; i < g.pixels.size(); ++i) g.pixels[i] = uint8_t(i * 50);
    auto png = io::encode_png(g);
    REQUIRE(png.ok());
    CHECK(get32(*png, 16) == 3); // width
    CHECK(get32(*png, 20) == 2); // height
    CHECK(uint8_t((*png)[24]) == 8);
    CHECK(uint8_t((*png)[25]) == 0);
    int w = 0, h = 0;
    CHECK(stb_decode(*png, 1, &w, &h) == g.pixels);
}

TEST_CASE("encode_png refuses what it cannot encode, with one message", "[io][png]") {
    const uint8_t px[4] = {1, 2, 3, 4};
    auto empty = io::encode_png(px, 0, 1, 4, 4);
    REQUIRE_FALSE(empty.ok());
    CHECK(empty.error().to_string() == "could not encode PNG: empty image");
    auto level = io::encode_png(px, 1, 1, 4, 4, {io::PngFilter::Up, 13});
    REQUIRE_FALSE(level.ok());
    CHECK(level.error().to_string() == "could not encode PNG: compression level outside 0..12");
    auto stride = io::encode_png(px, 2, 1, 4, 4);
    REQUIRE_FALSE(stride.ok());
    CHECK(stride.error().to_string() == "could not encode PNG: row stride shorter than a row");
    auto ch = io::encode_png(px, 1, 1, 5, 5);
    REQUIRE_FALSE(ch.ok());
    CHECK(ch.error().to_string() == "could not encode PNG: unsupported channel count 5");
    CHECK(io::write_png("/tmp/never-written.png", raster::ImageRGBA8{}).error().to_string() ==
          "/tmp/never-written.png: empty image");
}
