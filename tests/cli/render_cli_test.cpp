// The canopy program itself: identical files at any thread count, clear
// errors with documented exit codes, and outputs never clobbered.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "io/image_io.hpp"
#include "support/cli_run.hpp"

using canopy::test::run_canopy;
using canopy::test::slurp;
using canopy::test::tmp;

TEST_CASE("canopy render writes identical files with 1 and 2 threads", "[cli]") {
    const std::string a = tmp("t1.png"), b = tmp("t2.png");
    REQUIRE(run_canopy("render --size 192x160 --threads 1 -o " + a) == 0);
    REQUIRE(run_canopy("render --size 192x160 --threads 2 -o " + b) == 0);
    const std::string pa = slurp(a), pb = slurp(b);
    CHECK(pa.size() > 1000);
    CHECK(pa.substr(1, 3) == "PNG");
    CHECK(pa == pb);
    std::remove(a.c_str());
    std::remove(b.c_str());
}

TEST_CASE("bad arguments give one line and a documented exit code", "[cli]") {
    std::string err;
    CHECK(run_canopy("render --size 0x5 -o /tmp/never-written.png", &err) == 2);
    CHECK(err == "canopy: --size: expected WxH with each side 1 to 16384, got '0x5' (see --help)\n");
    CHECK(run_canopy("render --preset nope -o /tmp/never-written.png", &err) == 3);
    CHECK(err == "canopy: unknown preset 'nope' (presets: broadleaf, honda, sympodial, ternary, bush)\n");
    CHECK(run_canopy("render --no-such-flag", &err) == 2);
    CHECK(run_canopy("render /nonexistent/tree.l -o /tmp/never-written.png", &err) == 5);
    CHECK(err.rfind("canopy: /nonexistent/tree.l: cannot open", 0) == 0);
    std::string out;
    CHECK(run_canopy("--version", &err, &out) == 0);
    // The version, the compiler and flags, the SIMD targets compiled and in use, stb and libdeflate.
    CHECK(out.rfind("canopy ", 0) == 0);
    CHECK(out.find("\nbuilt by ") != std::string::npos);
    CHECK(out.find(", C++20, -ffp-contract=off -fno-fast-math\n") != std::string::npos);
    CHECK(out.find("\nSIMD targets compiled: ") != std::string::npos);
    CHECK(out.find("; in use on this CPU: ") != std::string::npos);
    CHECK(out.find("\nstb_image ") != std::string::npos);
    CHECK(out.find(", libdeflate ") != std::string::npos);
    CHECK(out.find("unknown") == std::string::npos);
}

TEST_CASE("a failed write leaves the existing file untouched", "[cli]") {
    // A grammar error after the output exists: the old bytes must survive.
    const std::string out = tmp("keep.png"), bad = tmp("bad.l");
    { std::ofstream(out) << "precious"; }
    { std::ofstream(bad) << "Axiom: F\nderivation length: 1\nF --> F(1.2.3)\nendlsystem\n"; }
    std::string err;
    CHECK(run_canopy("render " + bad + " -o " + out, &err) == 3);
    CHECK(err.find(bad + ":") != std::string::npos);
    CHECK(slurp(out) == "precious");
    // A folder that cannot be written: the error names the path, nothing is left behind.
    CHECK(run_canopy("render --size 32x32 -o /proc/canopy.png", &err) == 5);
    CHECK(err == "canopy: /proc/canopy.png: cannot create a file in /proc: No such file or directory\n");
    std::remove(out.c_str());
    std::remove(bad.c_str());
}

TEST_CASE("a tree cut off by a --painting smaller than it is said, not silent", "[cli][regions]") {
    const std::string painting = tmp("small-painting.png"), out = tmp("over-painting.png");
    canopy::raster::ImageRGBA8 img(64, 64);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = (i % 4 == 3) ? 255 : 200;
    REQUIRE(canopy::io::write_png(painting, img));
    std::string err;
    CHECK(run_canopy("render --style regions --size 128x128 --painting " + painting + " -o " + out, &err) ==
          0);
    CHECK(err.find("canopy: warning: --painting: ") == 0);
    CHECK(err.find(" pixels of the tree fall outside the 64x64 painting and are cut off (enlarge it with "
                   "--painting-scale, or place the tree with --tree-x/--tree-y)\n") != std::string::npos);
    // Scaled up to hold the tree: no word.
    CHECK(run_canopy("render --style regions --size 128x128 --painting " + painting +
                         " --painting-scale 2.5 -o " + out,
                     &err) == 0);
    CHECK(canopy::test::without_wrote(err).empty());
    std::remove(painting.c_str());
    std::remove(out.c_str());
}

TEST_CASE("colours: #rrggbb, rrggbb, #rrggbbaa or a CSS name on every colour option; one default page",
          "[cli]") {
    std::string err;
    const std::string a = tmp("c1.png"), b = tmp("c2.png"), c = tmp("c3.png");
    // The same colour three ways: the same pixels.
    REQUIRE(
        run_canopy("render --style regions --size 64x64 --background ForestGreen --base-color tomato -o " + a,
                   &err) == 0);
    REQUIRE(
        run_canopy("render --style regions --size 64x64 --background 228b22 --base-color '#FF6347' -o " + b,
                   &err) == 0);
    CHECK(slurp(a) == slurp(b));
    auto img = canopy::io::read_image(a);
    REQUIRE(img);
    CHECK(img->at(0, 0)[0] == 0x22);
    CHECK(img->at(0, 0)[1] == 0x8b);
    CHECK(img->at(0, 0)[2] == 0x22);
    // Every style's default background: opaque white.
    for (const char* style : {"photo", "blobs", "regions"}) {
        REQUIRE(run_canopy(std::string("render --size 48x48 --style ") + style + " -o " + c, &err) == 0);
        auto d = canopy::io::read_image(c);
        REQUIRE(d);
        CHECK(std::vector<uint8_t>(d->at(0, 0), d->at(0, 0) + 4) == std::vector<uint8_t>{255, 255, 255, 255});
    }
    CHECK(run_canopy("render --size 48x48 --background nocolour -o " + c, &err) == 2);
    CHECK(
        err.find("expected #rrggbb, rrggbb, #rrggbbaa, a CSS colour name or 'transparent', got 'nocolour'") !=
        std::string::npos);
    // Ink the colour of the page is said.
    REQUIRE(run_canopy("render --size 48x48 --style blobs --outline-color white -o " + c, &err) == 0);
    CHECK(canopy::test::without_wrote(err) ==
          "canopy: warning: --outline-color is the background's colour: the outlines will not show against "
          "it (change --outline-color or --background)\n");
    REQUIRE(run_canopy("render --size 48x48 --style blobs --outline-color white --background black -o " + c,
                       &err) == 0);
    CHECK(canopy::test::without_wrote(err).empty());
    for (const std::string& f : {a, b, c}) std::remove(f.c_str());
}

TEST_CASE("the output format follows -o's extension or --format; others are refused, nothing written",
          "[cli]") {
    std::string err;
    const std::string jpg = tmp("f.JPG"), png = tmp("f.png"), tif = tmp("f.tif");
    std::remove(tif.c_str());
    REQUIRE(run_canopy("render --size 48x40 -o " + jpg, &err) == 0);
    const std::string j = slurp(jpg);
    REQUIRE(j.size() > 100);
    CHECK((uint8_t(j[0]) == 0xFF && uint8_t(j[1]) == 0xD8)); // a JPEG, by its bytes
    auto decoded = canopy::io::read_image(jpg);
    REQUIRE(decoded);
    CHECK(decoded->width == 48);
    REQUIRE(run_canopy("render --size 48x40 --format jpeg -o " + png, &err) == 0); // --format wins
    CHECK(uint8_t(slurp(png)[0]) == 0xFF);
    CHECK(run_canopy("render --size 48x40 -o " + tif, &err) == 3);
    CHECK(err ==
          "canopy: " + tif +
              ": output: '.tif' is not a format Canopy writes (.png, .jpg, .jpeg); give one, or --format "
              "png|jpeg\n");
    CHECK(slurp(tif).empty());
    CHECK(run_canopy("animate --frames 0-1 --size 32x32 -o " + tmp("anim_%02d.jpg"), &err) == 3);
    CHECK(err.find("canopy animate writes PNG frames") != std::string::npos);
    for (const std::string& f : {jpg, png}) std::remove(f.c_str());
}

TEST_CASE("a view file's function files are read beside the L-system, and no further", "[cli][lsystem]") {
    const std::string dir = tmp("fn") + "/model"; // its parent is this test's own
    std::filesystem::create_directories(dir);
    const std::string l = dir + "/fn.l", v = dir + "/fn.v", f = dir + "/len.func", png = dir + "/fn.png";
    { std::ofstream(l) << "Axiom: F(func(len, 0.5))\n"; }
    { std::ofstream(f) << "fver 1 1\nname: len\nsamples: 10\nflip: off\npoints: 2\n0 3\n1 3\n"; }
    { std::ofstream(v) << "function: len.func 100\nline style: cylinder\n"; }
    std::string err, out;
    CHECK(run_canopy("lsystem " + l + " --view-file " + v + " --print", &err, &out) == 0);
    CHECK(out == "F(3)\n");
    { std::ofstream(v) << "function: ../len.func\n"; }
    std::filesystem::copy_file(f, dir + "/../len.func", std::filesystem::copy_options::overwrite_existing);
    CHECK(run_canopy("render " + l + " --view-file " + v + " --size 32x32 -o " + png, &err) == 3);
    CHECK(err == "canopy: " + v +
                     ":1: '../len.func' is outside the L-system file's folder; --allow-outside-paths "
                     "reads it\n");
    // --functions names files as cpfg's command line does.
    CHECK(run_canopy("lsystem " + l + " --functions " + f + " --print", &err, &out) == 0);
    CHECK(out == "F(3)\n");
}

TEST_CASE("one 'wrote' line, --quiet, --verbose and --json say what was drawn", "[cli]") {
    canopy::test::TmpDir dir("messages");
    const std::string a = dir.path + "/a.png";
    std::string err, out;
    REQUIRE(run_canopy("render --size 40x30 --style blobs -o " + a, &err, &out) == 0);
    CHECK(out.empty());
    REQUIRE(err.rfind("canopy: wrote " + a + " (40x30, blobs, ", 0) == 0);
    CHECK(err.size() > 10);
    CHECK(err.substr(err.size() - 4) == " s)\n");
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    // --quiet: nothing on success, a warning included.
    REQUIRE(run_canopy("render --size 40x30 --style blobs --outline-color white -q -o " + a, &err) == 0);
    CHECK(err.empty());
    // --verbose: the load, the draw and the write.
    REQUIRE(run_canopy("render --size 40x30 --verbose -o " + a, &err) == 0);
    CHECK(err.find("canopy: loaded broadleaf in ") == 0);
    CHECK(err.find("608 segments, 1215 leaves; camera from azimuth ") != std::string::npos);
    CHECK(err.find("\ncanopy: drew photo 40x30 in ") != std::string::npos);
    CHECK(err.find("\ncanopy: wrote ") != std::string::npos);
    // --json: one object on stdout; its pixel hash is canopy hash's.
    REQUIRE(run_canopy("render --size 40x30 --style regions --json -o " + a, &err, &out) == 0);
    CHECK(out.rfind("{\"output\": \"" + a +
                        "\", \"format\": \"png\", \"width\": 40, \"height\": 30, \"style\": "
                        "\"regions\", \"tree\": \"broadleaf\", \"groups\": ",
                    0) == 0);
    CHECK(out.find("\"leaves\": 1215, \"segments\": 608, ") != std::string::npos);
    std::string hashed;
    REQUIRE(run_canopy("hash " + a, &err, &hashed) == 0);
    CHECK(out.find("\"pixel_hash\": \"" + hashed.substr(0, 16) + "\"}\n") != std::string::npos);
    CHECK(run_canopy("render --size 40x30 --json -o -", &err, &out) == 3);
    CHECK(err == "canopy: --json: the image goes to standard output (-o -); write it to a file\n");
    CHECK(out.empty());
}

TEST_CASE("--print-scene pins a render: the printed scene draws the same pixels", "[cli]") {
    canopy::test::TmpDir dir("print-scene");
    const std::string flags =
        "--style blobs --control-points 12 --outline-direction 1,0 --azimuth 20 --size 72x64 "
        "--background lightyellow --regions-layer Highlight:color=ff0000";
    std::string err, scene;
    REQUIRE(run_canopy("render " + flags + " -o " + dir.path + "/direct.png", &err) == 0);
    REQUIRE(run_canopy("render " + flags + " -o " + dir.path + "/pinned.png --print-scene", &err, &scene) ==
            0);
    CHECK(err ==
          "canopy: warning: --regions-layer is a regions option: --style blobs ignores it\n"); // no "wrote"
    CHECK(!std::filesystem::exists(dir.path + "/pinned.png"));
    CHECK(scene.find("\n[blobs]\ncontrol_points = 12\n") != std::string::npos);
    CHECK(scene.find("\nazimuth = 20\n") != std::string::npos);
    CHECK(scene.find("\n# elevation is unset (--elevation)\n") != std::string::npos);
    CHECK(scene.find("\nlayer = [\"Highlight:color=ff0000\"]\n") != std::string::npos);
    CHECK(scene.find("\n[tree]\npreset = \"broadleaf\"\n") != std::string::npos);
    CHECK(scene.find("\nattach_branches = true\n") != std::string::npos); // a flag on by default
    CHECK(scene.find("\nsilhouettes = false\n") != std::string::npos);
    {
        std::ofstream f(dir.path + "/pinned.toml");
        f << scene;
    }
    REQUIRE(run_canopy("render " + dir.path + "/pinned.toml", &err) == 0);
    std::string diff;
    CHECK(run_canopy("diff " + dir.path + "/direct.png " + dir.path + "/pinned.png", &err, &diff) == 0);
}

TEST_CASE("a flag the chosen style ignores is said; the scene file's tables are not", "[cli]") {
    canopy::test::TmpDir dir("ignored-flags");
    const std::string out = dir.path + "/a.png";
    std::string err;
    REQUIRE(
        run_canopy("render --size 24x24 --control-points 12 --sides 5 --passes " + dir.path + "/p -o " + out,
                   &err) == 0);
    CHECK(canopy::test::without_wrote(err) ==
          "canopy: warning: --blobs-control-points is a blobs option: --style photo ignores it\n"
          "canopy: warning: --passes: the photo style has no intermediate passes\n");
    REQUIRE(run_canopy("render --size 24x24 --style regions --sides 5 --regions-preset paper -o " + out,
                       &err) == 0);
    CHECK(canopy::test::without_wrote(err) ==
          "canopy: warning: --photo-sides is a photo option: --style regions ignores it\n");
    {
        std::ofstream f(dir.path + "/s.toml");
        f << "style = \"photo\"\nsize = \"24x24\"\n[output]\nfile = \"a.png\"\n[blobs]\ncontrol_points = "
             "12\n";
    }
    CHECK(run_canopy("render " + dir.path + "/s.toml", &err) == 0);
    CHECK(canopy::test::without_wrote(err) == "");
}

TEST_CASE("- reads the tree or an image from standard input", "[cli]") {
    canopy::test::TmpDir dir("stdin");
    const std::string l = std::string(CANOPY_TEST_DATA) + "/lsystems/abop/fig1.25-bush.l";
    const std::string a = dir.path + "/a.png", b = dir.path + "/b.png";
    std::string err, out;
    REQUIRE(run_canopy("render - --input-format lsystem --size 48x40 -o " + a + " < " + l, &err) == 0);
    REQUIRE(run_canopy("render " + l + " --size 48x40 -o " + b, &err) == 0);
    CHECK(run_canopy("diff " + a + " " + b, &err, &out) == 0);
    // A scene file; its relative paths start in the folder canopy runs in.
    {
        std::ofstream f(dir.path + "/s.toml");
        f << "style = \"regions\"\nsize = \"48x40\"\n[output]\nfile = \"" << b << "\"\n[tree]\nlsystem = \""
          << l << "\"\nallow_outside_paths = true\n";
    }
    REQUIRE(run_canopy("render - --input-format toml < " + dir.path + "/s.toml", &err) == 0);
    CHECK(run_canopy("diff " + a + " " + b, &err, &out) == 1); // regions, not photo
    // Images: canopy hash - and canopy diff - B.
    std::string hashed;
    REQUIRE(run_canopy("hash - < " + a, &err, &hashed) == 0);
    std::string direct;
    REQUIRE(run_canopy("hash " + a, &err, &direct) == 0);
    CHECK(hashed.substr(0, 16) == direct.substr(0, 16));
    CHECK(hashed.substr(16) == "  -\n");
    CHECK(run_canopy("diff - " + a + " < " + a, &err, &out) == 0);
    // Without --input-format, and with it for a file: refused, nothing written.
    CHECK(run_canopy("render - -o " + dir.path + "/c.png < " + l, &err) == 3);
    CHECK(err ==
          "canopy: reading the tree from standard input (-) needs --input-format toml, lsystem or obj\n");
    CHECK(run_canopy("render " + l + " --input-format obj -o " + dir.path + "/c.png", &err) == 3);
    CHECK(err == "canopy: --input-format is for standard input (-); a file's kind is its extension\n");
    CHECK(!std::filesystem::exists(dir.path + "/c.png"));
    // Errors name standard input as compilers do.
    {
        std::ofstream f(dir.path + "/bad.l");
        f << "axiom: F\nderivation length: 1\nF -> F F(\n";
    }
    CHECK(run_canopy("render - --input-format lsystem -o " + dir.path + "/c.png < " + dir.path + "/bad.l",
                     &err) == 3);
    CHECK(err == "canopy: <stdin>:3:10: expected an expression, found the end of the line\n");
}
