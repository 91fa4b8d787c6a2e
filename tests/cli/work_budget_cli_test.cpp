// `canopy render`'s work budget (--max-work, scene/work_limits.hpp): a mesh of
// one big triangle repeated is refused in every style before it is drawn;
// --max-work raises the budget, 0 lifts it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli_run.hpp"

using canopy::test::run_canopy;
using canopy::test::slurp;
using canopy::test::tmp;

namespace {

// One leaf that fills most of the frame, `n` times over (each its own three
// vertices, so each is a leaf of its own in every style).
std::string repeated_leaf(const std::string& name, int n) {
    const std::string path = tmp(name);
    std::ofstream out(path);
    for (int i = 0; i < n; ++i) out << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    out << "usemtl Leaves\n";
    for (int i = 0; i < n; ++i) out << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
    return path;
}

} // namespace

TEST_CASE("work budget: a mesh of one leaf repeated is refused in every style", "[cli][budget]") {
    const std::string obj = repeated_leaf("repeated.obj", 1000), png = tmp("repeated.png");
    const std::string msg =
        "canopy: warning: " + obj +
        ":3002: material 'Leaves' is not defined by any material library; defaults used\n"
        "canopy: the drawing needs more than 256 times the image's 16384 pixels in pixel "
        "work (a mesh of many large overlapping triangles?); --max-work raises the budget\n";
    for (const char* style : {"photo", "blobs", "regions"}) {
        std::string err;
        INFO(style);
        CHECK(run_canopy("render " + obj + " --style " + std::string(style) + " --size 128x128 -o " + png,
                         &err) == 4);
        CHECK(err == msg);
        CHECK(!std::filesystem::exists(png));
        std::remove(png.c_str());
    }
    // Raised enough, or lifted, it renders; the budget changes no pixel.
    std::string err;
    REQUIRE(run_canopy("render " + obj + " --size 128x128 --max-work 2000 -o " + png, &err) == 0);
    const std::string raised = slurp(png);
    REQUIRE(run_canopy("render " + obj + " --size 128x128 --max-work 0 -o " + png, &err) == 0);
    CHECK(slurp(png) == raised);
    // The message names the budget in force.
    CHECK(run_canopy("render " + obj + " --size 128x128 --max-work 100.5 -o " + png, &err) == 4);
    CHECK(err.find("needs more than 100.5 times the image's 16384 pixels") != std::string::npos);
    CHECK(run_canopy("render " + obj + " --max-work -1 -o " + png, &err) == 2);
    std::remove(png.c_str());
    std::remove(obj.c_str());
}

TEST_CASE("work budget: a legitimate tree renders the same bytes with and without it", "[cli][budget]") {
    const std::string a = tmp("budget-a.png"), b = tmp("budget-b.png");
    for (const char* style : {"photo", "blobs", "regions"}) {
        INFO(style);
        REQUIRE(run_canopy("render --preset bush --size 96x96 --style " + std::string(style) + " -o " + a) ==
                0);
        REQUIRE(run_canopy("render --preset bush --size 96x96 --max-work 0 --style " + std::string(style) +
                           " -o " + b) == 0);
        CHECK(slurp(a) == slurp(b));
    }
    std::remove(a.c_str());
    std::remove(b.c_str());
}

TEST_CASE("work budget: canopy animate charges each frame, never the run", "[cli][budget][animate]") {
    const std::string obj = repeated_leaf("repeated-anim.obj", 1000), dir = tmp("budget-anim");
    std::filesystem::remove_all(dir);
    for (const char* style : {"photo", "blobs", "regions"}) {
        std::string err;
        INFO(style);
        // The hostile mesh: refused at the first frame (a blob keyframe is
        // charged like a frame), nothing written.
        CHECK(run_canopy("animate " + obj + " --quiet --style " + std::string(style) +
                             " --size 64x64 --frame-count 4 -o " + dir + "/f_%d.png",
                         &err) == 4);
        CHECK(err.find("canopy: the drawing needs more than 256 times the image's 4096 pixels") !=
              std::string::npos);
        CHECK(!std::filesystem::exists(dir + "/f_0.png"));
        // A legitimate tree over 48 frames at a budget each frame passes (a
        // 48x48 frame of the bush needs 30 to 100 times its pixels: tiny
        // triangles charge whole pixels) but the run's sum (48 times that)
        // would not: the budget is per frame.
        REQUIRE(run_canopy("animate --preset bush --quiet --style " + std::string(style) +
                               " --size 48x48 --frame-count 48 --max-work 100 -o " + dir + "/g_%d.png",
                           &err) == 0);
        CHECK(std::filesystem::exists(dir + "/g_47.png"));
        std::filesystem::remove_all(dir);
    }
    std::remove(obj.c_str());
}
