// canopy render of a mesh file: the five textured Quaternius trees drawn
// photoreal with their textures (bound by material name, Bark by an explicit
// binding since no file is named after it), as golden images; the painterly
// styles run on the tree inferred from each.
#include <catch2/catch.hpp>

#include <cstring>

#include <string>

#include "io/image_io.hpp"
#include "support/cli_run.hpp"
#include "support/golden.hpp"

using canopy::test::run_canopy;
using canopy::test::tmp;

namespace {

const std::string kObj = std::string(CANOPY_TEST_DATA) + "/obj/meshes/quaternius-trees/OBJ/";
const std::string kTextures = std::string(CANOPY_TEST_DATA) + "/meshes/quaternius-trees/Textures";

struct Tree {
    const char* name;
    const char* bark; // --texture binding for the material named Bark, or ""
};
const Tree kTrees[] = {{"Tree_1", "Bark=Tree_Bark.jpg"},
                       {"Tree_3", "Bark=Tree_Bark.jpg"},
                       {"Pine_1", "Bark=Tree_Bark.jpg"},
                       {"Birch_3", ""},
                       {"DeadTree_1", "Bark=Tree_Bark.jpg"}}; // the pack's Bark_Dead.png is not in tests/data

std::string args(const Tree& t, const std::string& out) {
    std::string a =
        "render " + kObj + t.name + ".obj --textures-dir " + kTextures + " --size 128x128 --threads 1";
    if (*t.bark) a += std::string(" --texture ") + t.bark;
    return a + " -o " + out;
}

// Pixels whose four bytes differ between two images of one size.
size_t differing_pixels(const canopy::raster::ImageRGBA8& a, const canopy::raster::ImageRGBA8& b) {
    REQUIRE(a.pixels.size() == b.pixels.size());
    size_t n = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 4) n += std::memcmp(&a.pixels[i], &b.pixels[i], 4) != 0;
    return n;
}

} // namespace

TEST_CASE("the Quaternius trees render photoreal with their textures", "[mesh][cli]") {
    for (const Tree& t : kTrees) {
        INFO(t.name);
        const std::string out = tmp(std::string(t.name) + ".png");
        std::string err;
        REQUIRE(run_canopy(args(t, out), &err) == 0);
        CHECK(canopy::test::without_wrote(err).empty());
        auto img = canopy::io::read_image(out);
        REQUIRE(img.ok());
        CHECK(canopy::test::check_golden(std::string("mesh_photo_") + t.name + "_128", *img) == "");
        // Without the textures the picture is a different one: they are used.
        const std::string plain = tmp(std::string(t.name) + "-plain.png");
        REQUIRE(run_canopy("render " + kObj + t.name + ".obj --size 128x128 --threads 1 -o " + plain) == 0);
        auto p = canopy::io::read_image(plain);
        REQUIRE(p.ok());
        CHECK(p->pixels != img->pixels);
        std::remove(out.c_str());
        std::remove(plain.c_str());
    }
}

TEST_CASE("a Quaternius tree renders photoreal at 8 samples per pixel", "[mesh][cli][msaa]") {
    const Tree& t = kTrees[0];
    REQUIRE(std::string(t.name) == "Tree_1");
    const std::string out = tmp("Tree_1-8x.png");
    std::string err;
    REQUIRE(run_canopy(args(t, out) + " --samples 8", &err) == 0);
    CHECK(canopy::test::without_wrote(err).empty());
    auto img = canopy::io::read_image(out);
    REQUIRE(img.ok());
    CHECK(canopy::test::check_golden("mesh_photo_Tree_1_128_8x", *img) == "");
    // The one-sample picture differs (its edges), in a minority of pixels.
    const std::string single = tmp("Tree_1-1x.png");
    REQUIRE(run_canopy(args(t, single) + " --samples 1") == 0);
    auto one = canopy::io::read_image(single);
    REQUIRE(one.ok());
    const size_t differ = differing_pixels(*one, *img);
    CHECK(differ > 100);
    CHECK(differ < one->pixels.size() / 4 / 4);
    std::remove(out.c_str());
    std::remove(single.c_str());
}

TEST_CASE("a Quaternius tree in the blob style at 4 samples per pixel", "[mesh][cli][msaa]") {
    const Tree& t = kTrees[0];
    const std::string four = tmp("Tree_1-blobs-4x.png"), one = tmp("Tree_1-blobs-1x.png");
    std::string err;
    REQUIRE(run_canopy(args(t, four) + " --style blobs --samples 4", &err) == 0);
    CHECK(canopy::test::without_wrote(err).empty());
    REQUIRE(run_canopy(args(t, one) + " --style blobs --samples 1") == 0);
    auto a = canopy::io::read_image(four), b = canopy::io::read_image(one);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    const size_t differ = differing_pixels(*a, *b);
    CHECK(differ > 100);
    CHECK(differ < a->pixels.size() / 4 / 4);
    CHECK(run_canopy("render --style blobs --samples 3 --size 64x64 -o " + tmp("refused.png"), &err) != 0);
    std::remove(four.c_str());
    std::remove(one.c_str());
}

TEST_CASE("the painterly styles draw a mesh's own triangles", "[mesh][cli]") {
    // Regions: each leaf part in its leaf's colour, the leaves keeping the
    // modeller's pose (facing rate 0 for meshes unless asked).
    for (const Tree& t : {kTrees[0], kTrees[3]}) {
        INFO(t.name);
        const std::string out = tmp(std::string(t.name) + "-regions.png");
        REQUIRE(run_canopy(args(t, out) + " --style regions") == 0);
        auto img = canopy::io::read_image(out);
        REQUIRE(img.ok());
        CHECK(canopy::test::check_golden(std::string("mesh_regions_") + t.name + "_128", *img) == "");
        std::remove(out.c_str());
    }
    // Blobs: the leaf cards of each group are the blob's detail, the mesh's
    // trunk the structure.
    for (const Tree& t : {kTrees[0], kTrees[3]}) {
        INFO(t.name);
        const std::string out = tmp(std::string(t.name) + "-blobs.png");
        REQUIRE(run_canopy(args(t, out) + " --style blobs") == 0);
        auto img = canopy::io::read_image(out);
        REQUIRE(img.ok());
        CHECK(canopy::test::check_golden(std::string("mesh_blobs_") + t.name + "_128", *img) == "");
        std::remove(out.c_str());
    }
}

TEST_CASE("a mesh and a preset at once is one tree too many", "[mesh][cli]") {
    std::string err;
    CHECK(run_canopy("render --preset bush --mesh " + kObj + "Tree_1.obj -o /dev/null", &err) == 3);
    CHECK(err == "canopy: give one tree: a preset, an L-system file or a mesh, not 2\n");
    CHECK(run_canopy("render " + kObj + "Tree_1.obj --texture Nope=x.png -o /dev/null", &err) == 3);
    CHECK(err == "canopy: texture binding 'Nope=x.png': the mesh has no material 'Nope' (it has 'Bark', "
                 "'Tree_Leaves')\n");
}
