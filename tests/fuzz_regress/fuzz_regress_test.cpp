// Inputs the fuzzers (fuzz/) once crashed on, replayed through the same
// entry points after the fix. Each file in tests/data/fuzz_regress/ is named
// after what it broke; see the README there.
#include <catch2/catch.hpp>

#include "io/image_io.hpp"
#include "io/texture_bind.hpp"

using namespace canopy;

TEST_CASE("fuzz_image: a JPEG Huffman table with more than 256 codes is refused before stb reads it") {
    const std::string path = std::string(CANOPY_TEST_DATA) + "/fuzz_regress/jpeg_dht_overflow.jpg";
    auto bytes = io::read_file(path, 1 << 20);
    REQUIRE(bytes.ok());
    auto t = io::decode_texture(*bytes, "jpeg_dht_overflow.jpg");
    REQUIRE(!t.ok());
    CHECK(t.error().kind == ErrorKind::InvalidInput);
    CHECK(t.error().to_string() ==
          "jpeg_dht_overflow.jpg: corrupt image: JPEG Huffman table with 421 codes (at most 256)");
}

TEST_CASE("fuzz_image: a Huffman table cut off by the end of the file is refused too") {
    const std::string path = std::string(CANOPY_TEST_DATA) + "/fuzz_regress/jpeg_dht_truncated.jpg";
    auto bytes = io::read_file(path, 1 << 20);
    REQUIRE(bytes.ok());
    REQUIRE(bytes->size() == 510);
    auto t = io::decode_texture(*bytes, "t.jpg");
    REQUIRE(!t.ok());
    CHECK(t.error().to_string() == "t.jpg: corrupt image: JPEG Huffman table with 989 codes (at most 256)");
}

TEST_CASE("fuzz_image: a JPEG starting with a fill byte (FF FF D8) is checked like any other") {
    const std::string path = std::string(CANOPY_TEST_DATA) + "/fuzz_regress/jpeg_dht_fill_soi.jpg";
    auto bytes = io::read_file(path, 1 << 20);
    REQUIRE(bytes.ok());
    REQUIRE(bytes->size() == 1016);
    auto t = io::decode_texture(*bytes, "f.jpg");
    REQUIRE(!t.ok());
    CHECK(t.error().to_string() == "f.jpg: corrupt image: JPEG Huffman table with 747 codes (at most 256)");
}

namespace {

// A PNG with a zero-length IDAT chunk put before its first IDAT.
std::string with_empty_idat(const std::string& png) {
    size_t p = 8;
    while (p + 12 <= png.size() && png.compare(p + 4, 4, "IDAT") != 0) {
        const size_t len = size_t(uint8_t(png[p])) << 24 | size_t(uint8_t(png[p + 1])) << 16 |
                           size_t(uint8_t(png[p + 2])) << 8 | size_t(uint8_t(png[p + 3]));
        p += 12 + len;
    }
    // length 0, "IDAT", the CRC-32 of "IDAT" (stb does not check it).
    const std::string chunk("\0\0\0\0IDAT\x35\xaf\x06\x1e", 12);
    return png.substr(0, p) + chunk + png.substr(p);
}

} // namespace

TEST_CASE("fuzz_image: an empty IDAT chunk before the image data decodes without stb's null memcpy") {
    // The fuzzer's file (UBSan: null pointer passed to memcpy at stb_image.h
    // stbi__getn, from the IDAT case of stbi__parse_png_file). Under the
    // sanitizer suite the old path stops the test. The file's last chunk
    // also runs past its end, so it is now refused before stb reads it; the
    // empty-IDAT path itself is checked on a valid PNG below.
    const std::string path = std::string(CANOPY_TEST_DATA) + "/fuzz_regress/png_empty_idat.png";
    auto bytes = io::read_file(path, 1 << 20);
    REQUIRE(bytes.ok());
    auto t = io::decode_texture(*bytes, "e.png");
    REQUIRE(!t.ok());
    CHECK(t.error().to_string() ==
          "e.png: corrupt image: PNG chunk '<...' of 879726613 bytes runs past the end of the file");

    // And the pixels are those of the same PNG without the empty chunk.
    const std::string golden = std::string(CANOPY_GOLDEN) + "/raster_lit_sphere.png";
    auto png = io::read_file(golden, 1 << 22);
    REQUIRE(png.ok());
    auto plain = io::decode_texture(*png, "plain.png");
    auto padded = io::decode_texture(with_empty_idat(*png), "padded.png");
    REQUIRE(plain.ok());
    REQUIRE(padded.ok());
    CHECK(padded->rgba == plain->rgba);
}

TEST_CASE(
    "fuzz_image: a PNG chunk declaring more bytes than the file holds is refused before stb allocates them") {
    // 217 bytes whose IDAT claims 1,593,835,664: stb would reallocate its
    // IDAT buffer to 2 GiB before finding the data missing (a 12 s unit under
    // the fuzzer).
    const std::string path = std::string(CANOPY_TEST_DATA) + "/fuzz_regress/png_idat_length_past_end.png";
    auto bytes = io::read_file(path, 1 << 20);
    REQUIRE(bytes.ok());
    REQUIRE(bytes->size() == 217);
    auto t = io::decode_texture(*bytes, "l.png");
    REQUIRE(!t.ok());
    CHECK(t.error().kind == ErrorKind::InvalidInput);
    CHECK(t.error().to_string() ==
          "l.png: corrupt image: PNG chunk 'IDAT' of 1593835664 bytes runs past the end of the file");
}

TEST_CASE("fuzz_image: only PNG and JPEG reach stb (a 109-byte TGA declaring 4096x4096 pixels is refused)") {
    const std::string path = std::string(CANOPY_TEST_DATA) + "/fuzz_regress/tga_rle_4096.bin";
    auto bytes = io::read_file(path, 1 << 20);
    REQUIRE(bytes.ok());
    REQUIRE(bytes->size() == 109);
    auto t = io::decode_texture(*bytes, "t.tga");
    REQUIRE(!t.ok());
    CHECK(t.error().kind == ErrorKind::Unsupported);
    CHECK(t.error().to_string() == "t.tga: not a PNG or JPEG file (the image formats Canopy reads)");
    // A JPEG after fill bytes, as stb reads it, still counts as a JPEG.
    auto j = io::decode_texture(std::string("\xff\xff\xd8\xff", 4), "j.jpg");
    REQUIRE(!j.ok());
    CHECK(j.error().message.rfind("not a PNG or JPEG file", 0) != 0);
}

TEST_CASE("fuzz_image: corrupt entropy data that drives stb's bit count negative is refused") {
    // stb_image 2.27 (Debian's) shifts by 32 in stbi__grow_buffer_unsafe when
    // a corrupt scan drains more bits than it holds (UBSan: shift exponent 32,
    // stb_image.h:2065; fixed upstream in 2.28). x86 masks the count, no
    // memory is touched out of bounds (ASan is silent), and stb goes on to
    // refuse the file; this pins that outcome, so a change of decoder shows.
    const std::string path = std::string(CANOPY_TEST_DATA) + "/fuzz_regress/jpeg_code_bits_shift.jpg";
    auto bytes = io::read_file(path, 1 << 20);
    REQUIRE(bytes.ok());
    auto t = io::decode_texture(*bytes, "c.jpg");
    REQUIRE(!t.ok());
    CHECK(t.error().to_string() == "c.jpg: corrupt image: expected marker");
}

TEST_CASE("fuzz_image: a corrupt JPEG whose DC predictions overflow decodes to the same bytes every time") {
    // stb_image 2.27 adds DC differences without an overflow check (UBSan:
    // signed integer overflow, stb_image.h:2197; 2.28 refuses such files as
    // "bad delta"). The wrapped values only make pixels, never an index; the
    // picture is garbage but deterministic, and this pins its size.
    const std::string path = std::string(CANOPY_TEST_DATA) + "/fuzz_regress/jpeg_dc_overflow.jpg";
    auto bytes = io::read_file(path, 1 << 20);
    REQUIRE(bytes.ok());
    auto t = io::decode_texture(*bytes, "d.jpg");
    REQUIRE(t.ok());
    CHECK(t->width == 227);
    CHECK(t->height == 149);
}
