// Every image of the shared data (tests/data/images, copied from
// /work/shared/data/images) is decoded or refused with a clear message:
// PngSuite's x*.png are corrupt on purpose, monkey12.jpg is 12-bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "io/image_io.hpp"

using namespace canopy;
namespace fs = std::filesystem;

TEST_CASE("every shared image decodes or is refused clearly", "[io][image]") {
    // file -> "WxH" when it decodes, else the message after "<path>: ".
    const std::map<std::string, std::string> want = {
        {"ez-tree-leaves/ash_color.png", "1024x1024"},
        {"ez-tree-leaves/aspen_color.png", "1024x1024"},
        {"ez-tree-leaves/oak_color.png", "1024x1024"},
        {"limits/black_8193x8193_1bit.png",
         "image is 8193x8193; the limit is 67108864 pixels and 32768 a side"},
        {"libjpeg-turbo/monkey12.jpg", "not a JPEG stb_image reads: 12-bit JPEG (8-bit only)"},
        {"libjpeg-turbo/testimgari.jpg", "not a JPEG stb_image reads: arithmetic-coded JPEG"},
        {"libjpeg-turbo/testimgint.jpg", "227x149"},
        {"libjpeg-turbo/testorig.jpg", "227x149"},
        {"pngsuite/png/basi0g01.png", "32x32"},
        {"pngsuite/png/basi6a08.png", "32x32"},
        {"pngsuite/png/basn0g08.png", "32x32"},
        {"pngsuite/png/basn2c08.png", "32x32"},
        {"pngsuite/png/basn2c16.png", "32x32"},
        {"pngsuite/png/basn3p01.png", "32x32"},
        {"pngsuite/png/basn3p08.png", "32x32"},
        {"pngsuite/png/basn4a08.png", "32x32"},
        {"pngsuite/png/basn4a16.png", "32x32"},
        {"pngsuite/png/basn6a08.png", "32x32"},
        {"pngsuite/png/basn6a16.png", "32x32"},
        {"pngsuite/png/s01n3p01.png", "1x1"},
        {"pngsuite/png/s09n3p02.png", "9x9"},
        {"pngsuite/png/tbbn3p08.png", "32x32"},
        {"pngsuite/png/tbrn2c08.png", "32x32"},
        {"pngsuite/png/tp1n3p08.png", "32x32"},
        {"pngsuite/png/xc1n0g08.png", "corrupt image: invalid PNG header (IHDR)"},
        {"pngsuite/png/xcrn0g04.png",
         "corrupt image: damaged PNG signature (sent through a text-mode transfer?)"},
        {"pngsuite/png/xcsn0g01.png", "32x32"},
        {"pngsuite/png/xd0n2c08.png", "corrupt image: invalid PNG header (IHDR)"},
        {"pngsuite/png/xdtn0g01.png", "corrupt image: no IDAT"},
        {"pngsuite/png/xhdn0g08.png", "32x32"},
        {"pngsuite/png/xlfn0g04.png",
         "corrupt image: damaged PNG signature (sent through a text-mode transfer?)"},
        {"pngsuite/png/xs1n0g01.png", "not a PNG or JPEG file (the image formats Canopy reads)"},
        {"pngsuite/png/xs4n0g01.png", "not a PNG or JPEG file (the image formats Canopy reads)"},
        {"pngsuite/png/z00n2c08.png", "32x32"},
        {"pngsuite/png/z09n2c08.png", "32x32"},
    };
    const fs::path root = fs::path(CANOPY_TEST_DATA) / "images";
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        const std::string ext = e.path().extension().string();
        if (ext == ".png" || ext == ".jpg") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    CHECK(files.size() == want.size());
    for (const auto& f : files) {
        const std::string name = fs::relative(f, root).string();
        auto img = io::read_image(f.string());
        std::string got;
        if (img)
            got = std::to_string(img->width) + "x" + std::to_string(img->height);
        else
            got = img.error().message;
        INFO(name);
        REQUIRE(want.count(name) == 1);
        CHECK(got == want.at(name));
        if (!img) CHECK(img.error().file == f.string());
    }
}
