// A run keeps its workspace and keyframes from frame to frame
// (KeyframeCache): every frame of a run must be the frame rendered alone,
// with a cache of its own, byte for byte. The frames that start a segment
// compute a keyframe into the kept workspace before drawing, so the
// keyframes' buffers and the frames' share storage here.
#include <catch2/catch.hpp>

#include <vector>

#include "npr/animate/blob_animation.hpp"
#include "npr/animate/camera_path.hpp"
#include "plant/presets.hpp"

using namespace canopy;
namespace anim = canopy::npr::animate;

TEST_CASE("a blob run's frames are the frames rendered alone, kept workspace and all", "[animate][blobs]") {
    const plant::Preset* preset = plant::find_preset("broadleaf");
    auto grown = plant::grow_preset(*preset);
    REQUIRE(grown.ok());
    npr::blobs::BlobOptions bo;
    bo.division_diameter = preset->division_diameter;
    auto scene = npr::blobs::build_blob_scene(grown->model, bo);
    REQUIRE(scene.ok());
    const plant::Bounds b = plant::bounds_of(grown->model);
    const std::vector<glm::vec3> pts = {glm::vec3(b.min), glm::vec3(b.max)};
    anim::Shot shot;
    shot.frame_count = 40;
    shot.width = 112;
    shot.height = 96;
    shot.path.to.azimuth = shot.path.from.azimuth + 200.0;
    const anim::Framing framing = anim::frame_shot(shot, pts, 0.0f);
    for (const int samples : {1, 4}) {
        anim::BlobAnimation ba;
        ba.keyframe_every = 4;
        ba.samples = samples;
        raster::ThreadPool pool(2);
        anim::KeyframeCache run;
        // Frames 0-9 in order: segment starts at 0, 4 and 8.
        for (int f = 0; f < 10; ++f) {
            auto in_run = anim::render_blob_frame(*scene, bo, shot, framing, ba, f, run, pool);
            REQUIRE(in_run.ok());
            anim::KeyframeCache own;
            auto alone = anim::render_blob_frame(*scene, bo, shot, framing, ba, f, own, pool);
            REQUIRE(alone.ok());
            INFO("frame " << f << ", " << samples << " samples");
            CHECK(in_run->image.pixels == alone->image.pixels);
            CHECK(in_run->blobs.size() == alone->blobs.size());
        }
        CHECK(run.computed == 5); // keyframes 0-4 for segments 0-2 (four each, the first clamped at 0)
    }
}
