// io/apng: the chunk layout of an animated PNG (order, sequence numbers,
// fcTL fields, CRCs), that frame 0 is an ordinary PNG stb_image decodes and
// that every later frame's fdAT holds that frame's pixels.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include <stb/stb_image.h>

#include "io/apng.hpp"

using canopy::Status;
using canopy::io::ApngEncoder;
using canopy::io::ApngTiming;
using canopy::io::png_crc32;
using canopy::raster::ImageRGBA8;

namespace {

struct Chunk {
    std::string type, data;
    uint32_t crc = 0;
};

uint32_t be32(const std::string& s, size_t at) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data() + at);
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

uint32_t be16(const std::string& s, size_t at) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data() + at);
    return uint32_t(p[0]) << 8 | uint32_t(p[1]);
}

std::vector<Chunk> chunks_of(const std::string& png) {
    REQUIRE(png.size() >= 8);
    REQUIRE(png.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0);
    std::vector<Chunk> out;
    size_t at = 8;
    while (at < png.size()) {
        REQUIRE(at + 12 <= png.size());
        const uint32_t len = be32(png, at);
        REQUIRE(at + 12 + len <= png.size());
        out.push_back({png.substr(at + 4, 4), png.substr(at + 8, len), be32(png, at + 8 + len)});
        at += 12 + len;
    }
    return out;
}

std::string chunk_bytes(const std::string& type, const std::string& data) {
    std::string s;
    for (int k = 3; k >= 0; --k) s += char((data.size() >> (8 * k)) & 0xff);
    s += type + data;
    const uint32_t crc = png_crc32(s.data() + 4, s.size() - 4);
    for (int k = 3; k >= 0; --k) s += char((crc >> (8 * k)) & 0xff);
    return s;
}

ImageRGBA8 frame(int w, int h, int k) {
    ImageRGBA8 im(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            uint8_t* p = im.at(x, y);
            p[0] = uint8_t(40 * k + x);
            p[1] = uint8_t(7 * y + k);
            p[2] = uint8_t((x * y + 3 * k) & 0xff);
            p[3] = uint8_t(255 - 20 * k);
        }
    return im;
}

std::vector<uint8_t> decode(const std::string& png, int& w, int& h) {
    int n = 0;
    unsigned char* px =
        stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()), int(png.size()), &w, &h, &n, 4);
    REQUIRE(px != nullptr);
    std::vector<uint8_t> v(px, px + size_t(w) * size_t(h) * 4);
    stbi_image_free(px);
    return v;
}

} // namespace

TEST_CASE("png_crc32: the check value and IEND's CRC", "[apng]") {
    CHECK(png_crc32("123456789", 9) == 0xcbf43926u);
    CHECK(png_crc32("IEND", 4) == 0xae426082u);
    // Continuing a CRC over a split buffer gives the CRC of the whole.
    CHECK(png_crc32("6789", 4, png_crc32("12345", 5)) == 0xcbf43926u);
}

TEST_CASE("APNG: chunk order, sequence numbers, fcTL fields and CRCs", "[apng]") {
    const int w = 7, h = 5;
    ApngTiming t;
    t.delay_num = 1;
    t.delay_den = 12;
    t.plays = 0;
    ApngEncoder enc(t);
    std::vector<ImageRGBA8> frames;
    for (int k = 0; k < 3; ++k) {
        frames.push_back(frame(w, h, k));
        REQUIRE(enc.add(frames.back()));
    }
    CHECK(enc.frames() == 3);
    auto bytes = enc.finish();
    REQUIRE(bytes);
    const std::vector<Chunk> cs = chunks_of(*bytes);
    std::vector<std::string> types;
    for (const Chunk& c : cs) types.push_back(c.type);
    CHECK(types ==
          std::vector<std::string>{"IHDR", "acTL", "fcTL", "IDAT", "fcTL", "fdAT", "fcTL", "fdAT", "IEND"});
    for (const Chunk& c : cs) {
        const std::string td = c.type + c.data;
        CHECK(c.crc == png_crc32(td.data(), td.size()));
    }
    // IHDR: the size, 8 bits, RGBA (colour type 6), deflate, no interlace.
    REQUIRE(cs[0].data.size() == 13);
    CHECK(be32(cs[0].data, 0) == uint32_t(w));
    CHECK(be32(cs[0].data, 4) == uint32_t(h));
    CHECK(cs[0].data.substr(8) == std::string("\x08\x06\x00\x00\x00", 5));
    // acTL: 3 frames, loop forever.
    REQUIRE(cs[1].data.size() == 8);
    CHECK(be32(cs[1].data, 0) == 3u);
    CHECK(be32(cs[1].data, 4) == 0u);
    // fcTL: sequence 0, 1, 3 (fdAT take 2 and 4); whole frame at 0,0, 1/12 s, NONE, SOURCE.
    const uint32_t fctl_seq[] = {0, 1, 3};
    const size_t fctl_at[] = {2, 4, 6};
    for (int k = 0; k < 3; ++k) {
        const std::string& d = cs[fctl_at[k]].data;
        REQUIRE(d.size() == 26);
        CHECK(be32(d, 0) == fctl_seq[k]);
        CHECK(be32(d, 4) == uint32_t(w));
        CHECK(be32(d, 8) == uint32_t(h));
        CHECK(be32(d, 12) == 0u);
        CHECK(be32(d, 16) == 0u);
        CHECK(be16(d, 20) == 1u);
        CHECK(be16(d, 22) == 12u);
        CHECK(d[24] == 0);
        CHECK(d[25] == 0);
    }
    CHECK(be32(cs[5].data, 0) == 2u);
    CHECK(be32(cs[7].data, 0) == 4u);
    CHECK(cs[8].data.empty());

    // Frame 0: an ordinary PNG to a reader that knows no APNG.
    int dw = 0, dh = 0;
    CHECK(decode(*bytes, dw, dh) == frames[0].pixels);
    CHECK(dw == w);
    CHECK(dh == h);
    // Frames 1 and 2: their fdAT data (after the sequence number) as the IDAT
    // of a plain PNG with the same IHDR decodes to their pixels.
    for (int k = 1; k < 3; ++k) {
        const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + chunk_bytes("IHDR", cs[0].data) +
                                chunk_bytes("IDAT", cs[size_t(3 + 2 * k)].data.substr(4)) +
                                chunk_bytes("IEND", "");
        CHECK(decode(png, dw, dh) == frames[size_t(k)].pixels);
    }

    // Deterministic: the same frames, the same bytes.
    ApngEncoder again(t);
    for (const ImageRGBA8& f : frames) REQUIRE(again.add(f));
    CHECK(*again.finish() == *bytes);
}

TEST_CASE("APNG: one frame is a PNG with one fcTL; errors are clear", "[apng]") {
    ApngEncoder one;
    REQUIRE(one.add(frame(3, 2, 1)));
    auto b = one.finish();
    REQUIRE(b);
    std::vector<std::string> types;
    for (const Chunk& c : chunks_of(*b)) types.push_back(c.type);
    CHECK(types == std::vector<std::string>{"IHDR", "acTL", "fcTL", "IDAT", "IEND"});

    ApngEncoder none;
    auto e = none.finish();
    REQUIRE_FALSE(e);
    CHECK(e.error().message == "animated PNG: no frames");

    ApngEncoder mixed;
    REQUIRE(mixed.add(frame(3, 2, 0)));
    Status s = mixed.add(frame(2, 3, 1));
    REQUIRE_FALSE(s);
    CHECK(s.error().message == "animated PNG: frame 1 is 2x3, the first 3x2");
    CHECK(mixed.frames() == 1);
    CHECK_FALSE(mixed.add(ImageRGBA8()));
}
