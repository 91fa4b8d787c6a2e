// `canopy render --style regions`: per-layer flags, the [regions] file and
// the painting scale, through the real program.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "io/image_io.hpp"

using namespace canopy;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
    static const fs::path d = [] {
        fs::path p = fs::temp_directory_path() / ("canopy_regions_cli_" + std::to_string(::getpid()));
        fs::create_directories(p);
        return p;
    }();
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs canopy render with the regions style at 64x64; returns the exit code.
int render(const std::string& args, const std::string& out, std::string* err = nullptr) {
    const fs::path e = dir() / "stderr.txt";
    const std::string cmd = std::string("'") + CANOPY_BINARY +
                            "' render --style regions --size 64x64 --threads 1 -o '" +
                            (dir() / out).string() + "' " + args + " 2> '" + e.string() + "'";
    const int rc = std::system(cmd.c_str());
    if (err) *err = slurp(e);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

} // namespace

TEST_CASE("regions: a [regions] file and the same layer flags give the same bytes", "[regions][cli]") {
    std::ofstream(dir() / "glow.toml")
        << "[regions]\npreset = \"oil\"\nbase_color = \"#203040\"\n"
           "[[regions.layers]]\nname = \"Glow\"\ncolor = \"#ffeeaa\"\n"
           "spherical = [1, 0.5, 0, 0]\ncontrast = [0.4, 0.6]\nopacity = 0.75\n";
    REQUIRE(render("--regions-file '" + (dir() / "glow.toml").string() + "'", "file.png") == 0);
    REQUIRE(
        render("--regions-clear-layers --base-color 203040 --regions-layer "
               "'Glow:color=FFEEAA;spherical=1,0.5,0,0' --regions-layer 'glow:contrast=0.4,0.6;opacity=0.75'",
               "flags.png") == 0);
    REQUIRE(render("", "oil.png") == 0);
    const std::string a = slurp(dir() / "file.png"), b = slurp(dir() / "flags.png"),
                      c = slurp(dir() / "oil.png");
    CHECK(a.size() > 100);
    CHECK(a == b);
    CHECK(a != c);
    // Editing a preset layer by number changes the picture; editing it back restores it.
    REQUIRE(render("--regions-layer '3:color=FF0000'", "red.png") == 0);
    REQUIRE(render("--regions-layer '3:color=FF0000' --regions-layer 'Highlight:color=BEDEA0'", "back.png") ==
            0);
    CHECK(slurp(dir() / "red.png") != c);
    CHECK(slurp(dir() / "back.png") == c);
}

TEST_CASE("regions: bad layer edits and file keys are errors with exact messages", "[regions][cli]") {
    std::string err;
    // Syntax and values are usage errors while parsing (exit 2); a layer
    // number is checked against the chosen preset at render time (exit 3).
    CHECK(render("--regions-layer 'Highlight:colour=FFFFFF'", "x.png", &err) == 2);
    CHECK(err ==
          "canopy: --regions-layer: 'Highlight:colour=FFFFFF': unknown key 'colour' (known: color, diffuse, "
          "spherical, centre, age, view, contrast, opacity, name) (see --help)\n");
    CHECK(render("--regions-layer '7:opacity=1'", "x.png", &err) == 3);
    CHECK(err == "canopy: --regions-layer '7:opacity=1': layer number 7 out of range (there are 3 layers)\n");
    CHECK(render("--regions-layer '7:opacity=x'", "x.png", &err) == 2);
    CHECK(err ==
          "canopy: --regions-layer: '7:opacity=x': opacity: expected a number, got 'x' (see --help)\n");
    CHECK(render("--regions-layer 'Highlight:age=1,2,3'", "x.png", &err) == 2);
    CHECK(err == "canopy: --regions-layer: 'Highlight:age=1,2,3': age: expected W1,W2,W3,W4, got '1,2,3' "
                 "(see --help)\n");
    CHECK(render("--regions-layer 'Highlight'", "x.png", &err) == 2);
    CHECK(err ==
          "canopy: --regions-layer: 'Highlight': expected LAYER:KEY=VALUE[;KEY=VALUE...] (see --help)\n");
    CHECK(render("--regions-layer 'Highlight:opacity=2'", "x.png", &err) == 2);
    CHECK(err == "canopy: --regions-layer: 'Highlight:opacity=2': opacity must be in [0, 1], got 2.000000 "
                 "(see --help)\n");
    const fs::path bad = dir() / "bad.toml";
    std::ofstream(bad) << "[regions]\nfacing_rate = 0.5\nfacing = 1\n";
    CHECK(render("--regions-file '" + bad.string() + "'", "x.png", &err) == 3);
    CHECK(err == "canopy: " + bad.string() + ":3:1: regions: unknown key 'facing'\n");
    CHECK_FALSE(fs::exists(dir() / "x.png"));
}

TEST_CASE("regions: --painting-scale resizes the painting under the tree", "[regions][cli]") {
    raster::ImageRGBA8 painting(40, 30);
    for (size_t i = 0; i < painting.pixels.size(); i += 4) {
        painting.pixels[i] = 200;
        painting.pixels[i + 1] = 180;
        painting.pixels[i + 2] = 120;
        painting.pixels[i + 3] = 255;
    }
    const fs::path p = dir() / "painting.png";
    REQUIRE(io::write_png(p.string(), painting).ok());
    REQUIRE(render("--painting '" + p.string() + "' --painting-scale 2.5", "over.png") == 0);
    auto img = io::read_image((dir() / "over.png").string());
    REQUIRE(img);
    CHECK(img->width == 100);
    CHECK(img->height == 75);
    // A corner is far from the tree: the painting's colour, scaled exactly.
    CHECK(img->at(0, 0)[0] == 200);
    CHECK(img->at(0, 0)[1] == 180);
    CHECK(img->at(0, 0)[2] == 120);
    CHECK(img->at(0, 0)[3] == 255);
}
