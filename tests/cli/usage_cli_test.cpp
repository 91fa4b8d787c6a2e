// Every number on the command line is a finite float (issue 15: NaN passed
// CLI11's ranges and drew a blank image with exit code 0).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_run.hpp"

using canopy::test::run_canopy;

namespace {
// The options whose value is a FLOAT in `canopy SUB --help`.
std::vector<std::string> float_options(const std::string& sub) {
    std::string out, err;
    REQUIRE(run_canopy(sub + " --help", &err, &out) == 0);
    std::vector<std::string> flags;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string flag, type;
        words >> flag >> type;
        flag = flag.substr(0, flag.find(',')); // "--photo-ambient,--ambient": the name, then its alias
        if (flag.rfind("--", 0) == 0 && type.rfind("FLOAT", 0) == 0) flags.push_back(flag);
    }
    return flags;
}
} // namespace

TEST_CASE("every float option refuses nan, inf and values out of float range", "[cli][numbers]") {
    const auto render = float_options("render");
    CHECK(render.size() >= 20); // the camera's, and the photo, blob and region styles'
    for (const std::string& flag : render) {
        INFO(flag);
        std::string err;
        CHECK(run_canopy("render --size 8x8 " + flag + " nan -o /tmp/never-written.png", &err) == 2);
        CHECK(err == "canopy: " + flag + ": 'nan' is not a finite number (see --help)\n");
        CHECK(run_canopy("render --size 8x8 " + flag + " -inf -o /tmp/never-written.png", &err) == 2);
    }
    for (const std::string& flag : float_options("lsystem")) {
        std::string err;
        CHECK(run_canopy("lsystem --stats " + flag + " inf", &err) == 2);
        CHECK(err == "canopy: " + flag + ": 'inf' is not a finite number (see --help)\n");
    }
    std::string err;
    CHECK(run_canopy("render --size 8x8 --style blobs --scene-ambient 1e39 -o /tmp/never-written.png",
                     &err) == 2);
    CHECK(err == "canopy: --blobs-scene-ambient: '1e39' is out of float range (see --help)\n");
    CHECK(run_canopy("render --size 8x8 --style blobs --blend-light 1,nan,1 -o /tmp/never-written.png",
                     &err) == 2);
}

TEST_CASE("usage errors are one line with the canopy: prefix and exit code 2", "[cli][numbers]") {
    std::string err;
    CHECK(run_canopy("render --size 0x5", &err) == 2);
    CHECK(err == "canopy: --size: expected WxH with each side 1 to 16384, got '0x5' (see --help)\n");
    CHECK(run_canopy("render --fov 500", &err) == 2);
    CHECK(err == "canopy: --fov: Value 500 not in range 5.000000 to 120.000000 (see --help)\n");
    CHECK(run_canopy("render -o ''", &err) == 2);
    CHECK(err == "canopy: --output: the file name is empty (see --help)\n");
    CHECK(run_canopy("render --no-such-flag", &err) == 2);
    CHECK(err.rfind("canopy: ", 0) == 0);
    CHECK(err.find('\n') == err.size() - 1);
}

TEST_CASE("style options from a scene file keep file:line:col:key", "[cli][scene]") {
    const std::string scene = canopy::test::tmp("style-errors.toml");
    auto refusal = [&](const std::string& text) {
        { std::ofstream(scene) << text; }
        std::string err;
        CHECK(run_canopy("render " + scene + " --size 8x8 -o /tmp/never-written.png", &err) == 3);
        return err;
    };
    CHECK(
        refusal("style = \"blobs\"\n[blobs]\ncontrol_points = 1\n") ==
        "canopy: " + scene +
            ":3:1: blobs.control_points: --blobs-control-points: control points: expected 3 to 512, got 1\n");
    CHECK(refusal("[blobs]\n\ndivision_diameter = -1\n") ==
          "canopy: " + scene +
              ":3:1: blobs.division_diameter: --blobs-division-diameter: expected a positive number, got "
              "'-1'\n");
    CHECK(refusal("[blobs]\nblend_light = [0, 0, 0]\n") ==
          "canopy: " + scene +
              ":2:1: blobs.blend_light: --blobs-blend-light: blend light: expected a nonzero direction and "
              "finite "
              "shares\n");
    CHECK(refusal("[blobs]\nscene_ambient = 1e39\n") ==
          "canopy: " + scene +
              ":2:1: blobs.scene_ambient: --blobs-scene-ambient: '1e+39' is out of float range\n");
    CHECK(refusal("[[regions.layers]]\nname = \"A\"\nopacity = 7\n") ==
          "canopy: " + scene +
              ":2:1: regions.layers[1].name: --regions-layer: 'A:opacity=7': opacity must be in [0, 1], got "
              "7.000000\n");
    std::remove(scene.c_str());
}

TEST_CASE("a mesh that cannot be framed is refused with a message about the mesh", "[cli][mesh]") {
    // These gave a NaN camera: a blank image with exit 0 in the photo and blob
    // styles, "the camera's view is not the one the geometry was prepared
    // for" in the region style.
    const std::string zero = canopy::test::tmp("zero.obj"), huge = canopy::test::tmp("huge.obj");
    { std::ofstream(zero) << "o Leaf\nv 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"; }
    { std::ofstream(huge) << "o Leaf\nv 1e30 0 0\nv 1e30 1e30 0\nv 0 1e30 0\nf 1 2 3\n"; }
    for (const char* style : {"photo", "blobs", "regions"}) {
        INFO(style);
        std::string err;
        const std::string args = std::string(" --style ") + style + " --size 16x16 -o /tmp/never-written.png";
        CHECK(run_canopy("render " + zero + args, &err) == 3);
        CHECK(err == "canopy: " + zero + ": every point is at one place (zero extent): nothing to frame\n");
        CHECK(run_canopy("render " + huge + args, &err) == 3);
        CHECK(err ==
              "canopy: " + huge + ": coordinates up to 1e+30 are too large to frame (the limit is 1e+18)\n");
    }
    std::remove(zero.c_str());
    std::remove(huge.c_str());
}

TEST_CASE("a view file without an L-system file is refused, not ignored", "[cli]") {
    // It was read by nobody: `--preset broadleaf --view-file missing.v` drew
    // the preset with exit 0.
    const std::string obj = canopy::test::tmp("view-mesh.obj"), png = canopy::test::tmp("view-never.png");
    { std::ofstream(obj) << "o Leaf\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"; }
    std::string err;
    CHECK(run_canopy("render --preset broadleaf --view-file missing.v -o " + png, &err) == 3);
    CHECK(err ==
          "canopy: --view-file 'missing.v' needs an L-system file (.l); a preset brings its own view\n");
    CHECK(run_canopy("render " + obj + " --view-file missing.v -o " + png, &err) == 3);
    CHECK(err == "canopy: --view-file 'missing.v' needs an L-system file (.l); a mesh has no view\n");
    CHECK(run_canopy("lsystem --preset bush --view-file missing.v --stats", &err) == 3);
    CHECK(err ==
          "canopy: --view-file 'missing.v' needs an L-system file (.l); a preset brings its own view\n");
    CHECK_FALSE(std::filesystem::exists(png));
    std::remove(obj.c_str());
}

TEST_CASE("messages quote at most a short, escaped prefix of the input", "[cli]") {
    const std::string junk(300, 'Q'), q40 = std::string(40, 'Q') + "...", q60 = std::string(60, 'Q') + "...";
    const std::string lsys = canopy::test::tmp("long-include.l");
    { std::ofstream(lsys) << "#include \"" << junk << "\"\nAxiom: F\n"; }
    const std::pair<std::string, std::string> cases[] = {
        {"render --preset " + junk,
         "canopy: unknown preset '" + q40 + "' (presets: broadleaf, honda, sympodial, ternary, bush)\n"},
        {"render --size " + junk,
         "canopy: --size: expected WxH with each side 1 to 16384, got '" + q40 + "' (see --help)\n"},
        {"render --fov " + junk,
         "canopy: --fov: Value " + q60 + " not in range 5.000000 to 120.000000 (see --help)\n"},
        {"render --bogus" + junk, "canopy: The following argument was not expected: --bogus" +
                                      std::string(53, 'Q') + "... (see --help)\n"},
        {"render --fov '\x1b[31mred'",
         "canopy: --fov: Value \\x1b[31mred not in range 5.000000 to 120.000000 (see --help)\n"},
        {"render " + lsys + " -o /tmp/never-written.png", "canopy: " + lsys + ":1:10: #include \"" + q40 +
                                                              "\": /tmp/" + std::string(75, 'Q') +
                                                              "...: cannot open: File name too long\n"},
    };
    for (const auto& [args, want] : cases) {
        std::string err;
        CHECK(run_canopy(args, &err) != 0);
        CHECK(err == want);
    }
    std::remove(lsys.c_str());
}

TEST_CASE("a mistyped subcommand or flag gets a 'did you mean'", "[cli][usage]") {
    std::string err;
    CHECK(run_canopy("rendr --size 8x8", &err) == 2);
    CHECK(err == "canopy: A subcommand is required; did you mean 'render'? (see --help)\n");
    CHECK(run_canopy("render --stlye blobs", &err) == 2);
    CHECK(err ==
          "canopy: The following argument was not expected: --stlye; did you mean --style? (see --help)\n");
    CHECK(run_canopy("animate --wind-strenght=1", &err) == 2);
    CHECK(err == "canopy: The following argument was not expected: --wind-strenght=1; did you mean "
                 "--wind-strength? (see --help)\n");
    // Nothing close: no guess.
    CHECK(run_canopy("render --zzzzzz", &err) == 2);
    CHECK(err == "canopy: The following argument was not expected: --zzzzzz (see --help)\n");
}

TEST_CASE("every style option is --STYLE-KEY, its scene key; the older names still work", "[cli]") {
    std::string err, keys;
    REQUIRE(run_canopy("render --list-keys", &err, &keys) == 0);
    std::istringstream in(keys);
    int style_keys = 0;
    for (std::string key, flag; in >> key >> flag;) {
        std::string rest;
        std::getline(in, rest);
        const size_t dot = key.find('.');
        if (dot == std::string::npos) continue;
        const std::string table = key.substr(0, dot);
        if (table != "photo" && table != "blobs" && table != "regions") continue;
        std::string expected = "--" + key;
        for (char& c : expected)
            if (c == '.' || c == '_') c = '-';
        INFO(key);
        CHECK(flag == expected);
        ++style_keys;
    }
    CHECK(style_keys == 47);
    canopy::test::TmpDir dir("aliases");
    REQUIRE(
        run_canopy("render --size 40x40 --style blobs --blobs-control-points 12 --regions-tree-x 0.4 -q -o " +
                       dir.path + "/new.png",
                   &err) == 0);
    REQUIRE(run_canopy("render --size 40x40 --style blobs --control-points 12 --tree-x 0.4 -q -o " +
                           dir.path + "/old.png",
                       &err) == 0);
    std::string out;
    CHECK(run_canopy("diff " + dir.path + "/new.png " + dir.path + "/old.png", &err, &out) == 0);
}
