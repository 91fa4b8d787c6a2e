// `canopy render scene.toml`: a scene file is the same render as its flags,
// flags win over the file, paths start at the file's folder, and every
// mistake names the file, line, column and key.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_run.hpp"

using canopy::test::run_canopy;
using canopy::test::slurp;
using canopy::test::tmp;
namespace fs = std::filesystem;

namespace {

// Writes `text` to a fresh folder's scene.toml; returns the file's path.
std::string scene(const std::string& name, const std::string& text) {
    const fs::path dir = tmp("scene-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path p = dir / "scene.toml";
    std::ofstream(p) << text;
    return p.string();
}

std::string folder(const std::string& path) {
    return fs::path(path).parent_path().string();
}

} // namespace

TEST_CASE("a scene file renders the same bytes as the same flags", "[cli][scene]") {
    const std::string s = scene("same", R"(style = "blobs"
size = [96, 80]
threads = 1

[tree]
preset = "bush"

[camera]
azimuth = 20
fov = 40

[output]
file = "out.png"

[blobs]
control_points = 20
blend_light = [0.5, 0.8, 1]
outline_color = "#203020"
silhouettes = true
texture = "leaves"
)");
    REQUIRE(run_canopy("render " + s) == 0);
    const std::string flags = tmp("same-flags.png");
    REQUIRE(
        run_canopy("render --preset bush --style blobs --size 96x80 --threads 1 --azimuth 20 --fov 40 -o " +
                   flags +
                   " --control-points 20 --blend-light 0.5,0.8,1 --outline-color '#203020' --silhouettes "
                   "--blobs-texture leaves") == 0);
    const std::string a = slurp(folder(s) + "/out.png"), b = slurp(flags);
    CHECK(a.size() > 1000);
    CHECK(a == b);
    fs::remove(flags);
}

TEST_CASE("flags on the command line win over the file", "[cli][scene]") {
    const std::string s = scene("override", "size = \"64x48\"\n[tree]\npreset = \"bush\"\n[output]\nfile = "
                                            "\"file.png\"\n[camera]\nazimuth = 90\n");
    const std::string out = tmp("override.png"), ref = tmp("override-ref.png");
    REQUIRE(run_canopy("render " + s + " --size 40x30 --preset ternary -o " + out) == 0);
    REQUIRE(run_canopy("render --size 40x30 --preset ternary --azimuth 90 -o " + ref) == 0);
    CHECK(slurp(out) == slurp(ref));
    CHECK_FALSE(fs::exists(folder(s) + "/file.png")); // -o replaced [output] file
    fs::remove(out);
    fs::remove(ref);
}

TEST_CASE("[[regions.layers]] replace the preset's layers, like the layer flags", "[cli][scene]") {
    const std::string s = scene("layers", R"(style = "regions"
size = "64x64"
[tree]
preset = "bush"
[regions]
preset = "oil"
[[regions.layers]]
name = "Base"
color = "#3a6b35"
diffuse = [1, 1, 1, 1]
contrast = [0.2, 0.6]
[[regions.layers]]
name = "Light"
color = "#c8e08a"
view = [0.5, 0.5, 0.5, 0.5]
opacity = 0.8
[output]
file = "layers.png"
)");
    REQUIRE(run_canopy("render " + s) == 0);
    const std::string ref = tmp("layers-ref.png");
    REQUIRE(
        run_canopy(
            "render --style regions --size 64x64 --preset bush --regions-preset oil --regions-clear-layers "
            "--regions-layer 'Base:color=3a6b35;diffuse=1,1,1,1;contrast=0.2,0.6' --regions-layer "
            "'Light:color=c8e08a;view=0.5,0.5,0.5,0.5;opacity=0.8' -o " +
            ref) == 0);
    CHECK(slurp(folder(s) + "/layers.png") == slurp(ref));
    fs::remove(ref);
}

TEST_CASE("scene-file mistakes name the file, line, column and key", "[cli][scene]") {
    struct Case {
        const char* text;
        int code;
        const char* message; // after "canopy: <file>:"
    };
    const Case cases[] = {
        {"[camera]\nfvo = 3\n", 3,
         "2:1: camera.fvo: unknown key (every key is a flag of `canopy render`; see docs/scenes.md)"},
        {"style = 3\n", 3, "1:1: style: expected a string, got an integer"},
        {"[camera]\nfov = \"wide\"\n", 3, "2:1: camera.fov: expected a number, got a string"},
        {"[camera]\nfov = 200\n", 3, "2:1: camera.fov: --fov: Value 200 not in range 5.000000 to 120.000000"},
        {"[blobs]\nblend_light = [1, 2]\n", 3,
         "2:1: blobs.blend_light: --blobs-blend-light: expected 3 comma-separated numbers, got '1,2'"},
        {"[blobs]\nsilhouettes = 1\n", 3, "2:1: blobs.silhouettes: expected true or false, got an integer"},
        {"[tree]\nsteps = 1.5\n", 3, "2:1: tree.steps: expected an integer, got a number"},
        {"[lights]\nx = 1\n", 3,
         "2:1: lights.x: unknown table [lights] (tables: tree, camera, output, photo, blobs, regions, "
         "animate, wind)"},
        {"[[regions.layers]]\ncolor = \"#ffffff\"\n", 3,
         "2:1: regions.layers[1].name: every layer needs a name"},
        {"[[regions.layers]]\nname = \"A\"\nglow = 1\n", 3,
         "3:1: regions.layers[1].glow: unknown key (known: name, color, diffuse, spherical, centre, age, "
         "view, "
         "contrast, opacity)"},
        {"[[regions.layers]]\nname = \"A\"\ndiffuse = [1, 2]\n", 3,
         "3:1: regions.layers[1].diffuse: expected an array of 4 numbers"},
        {"[camera.extra]\nx = 1\n", 3,
         "1:1: camera.extra: tables nest two deep at most ([table] or [[table.array]])"},
        {"size = [[1, 2]]\n", 3, "1:9: size: arrays inside arrays are not scene values"},
        {"a = [\n", 3, "1:7: Error while parsing array: encountered end-of-file"},
    };
    int i = 0;
    for (const Case& c : cases) {
        const std::string s = scene("err" + std::to_string(i++), c.text);
        std::string err;
        INFO(c.text);
        CHECK(run_canopy("render " + s, &err) == c.code);
        CHECK(err == "canopy: " + s + ":" + c.message + "\n");
    }
}

TEST_CASE("a failing scene leaves an existing output untouched", "[cli][scene]") {
    const std::string s = scene("keep", "[output]\nfile = \"keep.png\"\n[camera]\nfov = 1000\n");
    const std::string out = folder(s) + "/keep.png";
    std::ofstream(out) << "precious";
    CHECK(run_canopy("render " + s) == 3);
    CHECK(slurp(out) == "precious");
}

TEST_CASE("--list-keys prints every key with its flag, and keys are unique", "[cli][scene]") {
    std::string out;
    REQUIRE(run_canopy("render --list-keys", nullptr, &out) == 0);
    CHECK(out.find("camera.fov                   --fov\n") != std::string::npos);
    CHECK(out.find("output.file                  --output\n") != std::string::npos);
    CHECK(out.find("blobs.texture                --blobs-texture\n") != std::string::npos);
    CHECK(out.find("regions.preset               --regions-preset\n") != std::string::npos);
    CHECK(out.find("tree.texture                 --texture\n") != std::string::npos);
    std::istringstream in(out);
    std::set<std::string> keys;
    std::string line;
    size_t lines = 0;
    while (std::getline(in, line)) {
        ++lines;
        keys.insert(line.substr(0, line.find(' ')));
    }
    CHECK(lines > 60);
    CHECK(keys.size() == lines);
}

TEST_CASE("a scene file's paths start at its folder", "[cli][scene]") {
    const std::string s =
        scene("paths", "[tree]\nlsystem = \"tree.l\"\n[output]\nfile = \"tree.png\"\nsize_x = 1\n");
    // The unknown key is reported before anything is read; without it the
    // L-system is looked for next to the scene.
    std::string err;
    CHECK(run_canopy("render " + s, &err) == 3);
    std::ofstream(s) << "size = \"32x32\"\n[tree]\nlsystem = \"missing.l\"\n";
    CHECK(run_canopy("render " + s, &err) == 5);
    CHECK(err.find(folder(s) + "/missing.l") != std::string::npos);
}

TEST_CASE("every scene in examples/ renders", "[cli][scene]") {
    const fs::path examples = fs::path(CANOPY_TEST_DATA) / ".." / ".." / "examples";
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(examples))
        if (e.path().extension() == ".toml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 3);
    for (const auto& f : files) {
        INFO(f.string());
        const std::string out = tmp(f.stem().string() + ".png");
        std::string err;
        CHECK(run_canopy("render " + f.string() + " --size 96x96 -o " + out, &err) == 0);
        CHECK(canopy::test::without_wrote(err).empty());
        CHECK(slurp(out).substr(1, 3) == "PNG");
        fs::remove(out);
    }
}

TEST_CASE("the photo style's lights have keys too", "[cli][scene]") {
    const std::string s =
        scene("photo", "size = \"64x64\"\n[tree]\npreset = \"bush\"\n[photo]\nkey_light = [-1, 0.5, "
                       "0.5]\nambient = 0.1\n[output]\nfile = \"p.png\"\n");
    REQUIRE(run_canopy("render " + s) == 0);
    const std::string ref = tmp("photo-ref.png"), plain = tmp("photo-plain.png");
    REQUIRE(run_canopy("render --size 64x64 --preset bush --key-light=-1,0.5,0.5 --ambient 0.1 -o " + ref) ==
            0);
    REQUIRE(run_canopy("render --size 64x64 --preset bush -o " + plain) == 0);
    CHECK(slurp(folder(s) + "/p.png") == slurp(ref));
    CHECK(slurp(ref) != slurp(plain));
    fs::remove(ref);
    fs::remove(plain);
}
