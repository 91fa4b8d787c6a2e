// io::read_image goes through the same checks as decode_texture (the files
// fuzz_image found are refused or decoded alike), and reads good images.
#include <catch2/catch.hpp>

#include <filesystem>

#include "io/image_io.hpp"
#include "io/texture_bind.hpp"

using namespace canopy;

TEST_CASE("read_image gives decode_texture's outcome on every file the image fuzzer found", "[io][image]") {
    // The checks in front of stb (JPEG tables, PNG chunks, PNG/JPEG only)
    // guard both ways in: each file is refused by both with one message, or
    // decoded by both to the same pixels.
    int files = 0, refused = 0;
    for (const auto& e :
         std::filesystem::directory_iterator(std::string(CANOPY_TEST_DATA) + "/fuzz_regress")) {
        if (e.path().extension() == ".md") continue;
        ++files;
        const std::string path = e.path().string();
        INFO(path);
        auto r = io::read_image(path);
        auto bytes = io::read_file(path, 1 << 20);
        REQUIRE(bytes.ok());
        auto t = io::decode_texture(*bytes, path);
        REQUIRE(r.ok() == t.ok());
        if (r.ok()) {
            CHECK(r->width == t->width);
            CHECK(r->pixels == t->rgba);
        } else {
            ++refused;
            CHECK(r.error().to_string() == t.error().to_string());
            CHECK(r.error().to_string().rfind(path + ":", 0) == 0);
        }
    }
    CHECK(files == 8);
    CHECK(refused == 7);
}

TEST_CASE("read_image reads a PNG and a JPEG", "[io][image]") {
    const std::string dir = std::string(CANOPY_TEST_DATA) + "/meshes/quaternius-trees/Textures/";
    auto png = io::read_image(dir + "Tree_Leaves.png");
    auto jpg = io::read_image(dir + "Tree_Bark.jpg");
    REQUIRE(png.ok());
    REQUIRE(jpg.ok());
    CHECK(png->width > 0);
    CHECK(png->pixels.size() == size_t(png->width) * size_t(png->height) * 4);
    CHECK(jpg->pixels.size() == size_t(jpg->width) * size_t(jpg->height) * 4);
}

TEST_CASE("a valid image over the pixel limit is 'over the limit', not corrupt", "[io][image]") {
    const std::string path = std::string(CANOPY_TEST_DATA) + "/images/limits/black_8193x8193_1bit.png";
    auto r = io::read_image(path);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().kind == ErrorKind::LimitExceeded);
    CHECK(r.error().to_string() ==
          path + ": image is 8193x8193; the limit is 67108864 pixels and 32768 a side");
}
