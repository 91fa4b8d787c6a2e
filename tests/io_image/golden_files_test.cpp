// tests/golden: each NAME.png beside HASHES decodes to the pixels its HASHES
// line names, so the picture kept for eyes (and the "old" side of `make
// update-goldens`' heat maps) is the golden itself. Pixels, not bytes: the
// files may come from any PNG encoder.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "io/image_io.hpp"
#include "support/hashes.hpp"
#include "support/sha256.hpp"

using namespace canopy;

TEST_CASE("every golden PNG decodes to its HASHES line", "[io][golden]") {
    const auto all = test::read_hashes(std::string(CANOPY_GOLDEN) + "/HASHES");
    REQUIRE(all.size() >= 20);
    for (const auto& h : all) {
        INFO(h.name);
        const std::string png = std::string(CANOPY_GOLDEN) + "/" + h.name + ".png";
        REQUIRE(std::filesystem::exists(png));
        auto img = io::read_image(png);
        REQUIRE(img.ok());
        CHECK(std::to_string(img->width) + "x" + std::to_string(img->height) == h.size);
        CHECK(test::sha256(img->pixels) == h.sha256);
    }
}
