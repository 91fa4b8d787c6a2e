// scene::animate, the library's shot: its frames are `canopy animate`'s to
// the byte (the anim_* goldens, and the command's own files for the other
// styles, a zoom and wind), a frame alone is the same frame of a run, and
// bad shots and the cancel flag end in errors, not images.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdio>
#include <string>
#include <vector>

#include "io/image_io.hpp"
#include "scene/animate.hpp"
#include "support/cli_run.hpp"
#include "support/golden.hpp"

using namespace canopy;
using canopy::test::run_canopy;
using canopy::test::TmpDir;

namespace {

// Frames `frames` of the shot through one renderer, in that order.
std::vector<raster::ImageRGBA8> library_frames(const scene::Scene& s, const scene::LoadedScene& loaded,
                                               const scene::AnimSpec& spec, const std::vector<int>& frames,
                                               raster::ThreadPool& pool) {
    scene::AnimateOptions o;
    o.pool = &pool;
    auto renderer = scene::animate(s, loaded, spec, o);
    INFO((renderer ? std::string() : renderer.error().to_string()));
    REQUIRE(renderer);
    std::vector<raster::ImageRGBA8> out;
    for (int f : frames) {
        auto fr = (*renderer)(f);
        INFO((fr ? std::string() : fr.error().to_string()));
        REQUIRE(fr);
        CHECK(fr->camera.width == s.width);
        out.push_back(std::move(fr->image));
    }
    return out;
}

// `canopy animate ARGS --frames F` read back as pixels.
raster::ImageRGBA8 cli_frame(const std::string& args, int frame, const TmpDir& dir) {
    std::string err;
    const std::string pattern = dir.path + "/f_%03d.png";
    INFO(args);
    REQUIRE(run_canopy("animate " + args + " --quiet --frames " + std::to_string(frame) + " -o " + pattern,
                       &err) == 0);
    char file[32];
    std::snprintf(file, sizeof file, "/f_%03d.png", frame);
    auto img = io::read_image(dir.path + file);
    REQUIRE(img);
    return *img;
}

// The goldens' hash: the SHA-256 of the RGBA8 pixels, with the size.
std::string hash_of(const raster::ImageRGBA8& img) {
    return canopy::test::image_size(img) + " " + canopy::test::sha256(img.pixels);
}

} // namespace

TEST_CASE("scene::animate draws the anim_* goldens of canopy animate", "[scene][animate][golden]") {
    // The golden shot (tests/cli_animate): the default tree in blobs at
    // 128x128, a 12-frame turntable, a keyframe every 4 frames.
    scene::Scene s;
    s.style = scene::Style::Blobs;
    s.width = s.height = 128;
    auto loaded = scene::load_scene(s);
    REQUIRE(loaded);
    scene::AnimSpec spec;
    spec.shot = scene::turntable(s, **loaded, 12);
    spec.blobs.keyframe_every = 4;
    raster::ThreadPool one(1), two(2);
    const std::vector<int> frames = {0, 5, 11};
    const auto run = library_frames(s, **loaded, spec, frames, one);
    for (size_t i = 0; i < frames.size(); ++i) {
        INFO("frame " << frames[i]);
        CHECK(canopy::test::check_golden("anim_blobs_turntable_128_f" + std::to_string(frames[i]), run[i]) ==
              "");
    }
    // Frame 5 alone, another pool: the same bytes as in the run.
    const auto alone = library_frames(s, **loaded, spec, {5}, two);
    CHECK(hash_of(alone[0]) == hash_of(run[1]));
}

TEST_CASE("scene::animate gives canopy animate's frames in every style, zoomed and in the wind",
          "[scene][animate]") {
    TmpDir dir("scene-animate");
    scene::Scene s;
    s.width = 96;
    s.height = 80;
    raster::ThreadPool pool(2);
    SECTION("photo, a zoom from 0.8 to 1.3 over half a turn") {
        s.camera.azimuth = 30.0;
        auto loaded = scene::load_scene(s);
        REQUIRE(loaded);
        scene::AnimSpec spec;
        spec.shot = scene::turntable(s, **loaded, 8);
        spec.shot.path.from.distance = 0.8;
        spec.shot.path.to.distance = 1.3;
        spec.shot.path.to.azimuth = 210.0;
        const auto lib = library_frames(s, **loaded, spec, {3}, pool);
        const auto cli = cli_frame("--size 96x80 --frame-count 8 --azimuth 30 --azimuth-to 210 "
                                   "--distance-from 0.8 --distance-to 1.3",
                                   3, dir);
        CHECK(hash_of(lib[0]) == hash_of(cli));
    }
    SECTION("regions, the bush in the wind, frames 0 to 4 run and frame 4 by the command") {
        s.tree.preset = "bush";
        s.style = scene::Style::Regions;
        auto loaded = scene::load_scene(s);
        REQUIRE(loaded);
        scene::AnimSpec spec;
        spec.shot = scene::turntable(s, **loaded, 10);
        spec.wind.strength = 1.0;
        const auto lib = library_frames(s, **loaded, spec, {0, 1, 2, 3, 4}, pool);
        const auto cli = cli_frame("--preset bush --style regions --size 96x80 --frame-count 10 "
                                   "--wind-strength 1",
                                   4, dir);
        CHECK(hash_of(lib[4]) == hash_of(cli));
        CHECK(hash_of(lib[3]) != hash_of(lib[4]));
    }
    SECTION("blobs without coherence, keyed cameras") {
        s.style = scene::Style::Blobs;
        auto loaded = scene::load_scene(s);
        REQUIRE(loaded);
        scene::AnimSpec spec;
        spec.shot = scene::turntable(s, **loaded, 6);
        spec.blobs.coherence = npr::animate::Coherence::None;
        auto key = npr::animate::parse_camera_key("5:azimuth=90,elevation=30", spec.shot.path.from);
        REQUIRE(key);
        spec.shot.path.keys = {{0.0, spec.shot.path.from}, *key};
        const auto lib = library_frames(s, **loaded, spec, {2}, pool);
        const auto cli = cli_frame("--style blobs --size 96x80 --frame-count 6 --coherence none "
                                   "--camera-key 0: --camera-key 5:azimuth=90,elevation=30",
                                   2, dir);
        CHECK(hash_of(lib[0]) == hash_of(cli));
    }
}

TEST_CASE("scene::animate refuses a bad shot and stops when cancelled", "[scene][animate]") {
    scene::Scene s;
    s.width = s.height = 64;
    s.style = scene::Style::Blobs;
    auto loaded = scene::load_scene(s);
    REQUIRE(loaded);
    scene::AnimSpec spec;
    spec.shot = scene::turntable(s, **loaded, 4);
    SECTION("a shot of another size") {
        spec.shot.width = 65;
        auto r = scene::animate(s, **loaded, spec);
        REQUIRE_FALSE(r);
        CHECK(r.error().message == "scene: the shot's size 65x64 is not the scene's");
    }
    SECTION("a shot the timeline refuses") {
        spec.shot.frame_count = 0;
        auto r = scene::animate(s, **loaded, spec);
        REQUIRE_FALSE(r);
        CHECK(r.error().message == "frame count: expected 1 to 100000, got 0");
    }
    SECTION("the cancel flag, set between frames") {
        std::atomic<bool> cancel{false};
        scene::AnimateOptions o;
        o.threads = 1;
        o.cancel = &cancel;
        auto r = scene::animate(s, **loaded, spec, o);
        REQUIRE(r);
        REQUIRE((*r)(0));
        cancel = true;
        auto stopped = (*r)(1);
        REQUIRE_FALSE(stopped);
        CHECK(stopped.error().kind == ErrorKind::Cancelled);
    }
}
