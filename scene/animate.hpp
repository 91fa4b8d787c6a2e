// scene/animate: a shot of frames (a turntable, a zoom, keyed cameras, a
// tree in the wind) of a loaded scene, in any style. animate() sets the shot
// up once (options checked, the tree meshed, grouped or rigged) and returns a
// FrameRenderer; calling it with a shot frame gives exactly the pixels
// `canopy animate` writes for that frame with the same settings (the CLI
// calls it), so a program that embeds Canopy and a render farm agree to the
// byte.
//
//     canopy::scene::Scene s;                  // canopy render's defaults
//     s.style = canopy::scene::Style::Blobs;
//     s.width = s.height = 512;
//     auto loaded = canopy::scene::load_scene(s);
//     canopy::scene::AnimSpec spec;
//     spec.shot = canopy::scene::turntable(s, **loaded, 48);   // one turn in 48 frames
//     auto frames = canopy::scene::animate(s, **loaded, spec);
//     for (int f = 0; frames && f < 48; ++f) {
//         auto frame = (*frames)(f);           // Result<AnimFrame>: its image, its camera
//         if (!frame) break;
//     }
//
// A frame is a pure function of the shot and its index: frame f alone (one
// shard of a farm, a resumed run) is the same frame as in a whole run;
// ascending frames are only faster (the blob style's keyframes are kept).
// The timeline, the cameras, the blob coherence and the wind are the
// library's (npr/animate); this module chooses the style's path through
// them, one for the command and every embedder.
//
// Thread safety: animate() touches no global state, and a LoadedScene is
// only read, so several renderers may run at once from one (each with its
// own pool). One FrameRenderer keeps state between frames (its keyframe
// cache, buffers): call it from one thread at a time. The LoadedScene, a
// given pool and the cancel flag must outlive the renderer. Errors are
// values: nothing is thrown out of animate() or a frame (an allocation
// failure is reported as ErrorKind::LimitExceeded).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.hpp"
#include "npr/animate/blob_animation.hpp"
#include "npr/animate/camera_path.hpp"
#include "npr/animate/flicker.hpp"
#include "npr/animate/region_stability.hpp"
#include "npr/blobs/composite.hpp"
#include "plant/wind.hpp"
#include "raster/camera.hpp"
#include "raster/image.hpp"
#include "raster/thread_pool.hpp"
#include "scene/draw.hpp"
#include "scene/load_scene.hpp"
#include "scene/scene.hpp"

namespace canopy::scene {

// What a shot adds to a Scene (whose style, options, size, background and
// max_work it draws with; max_work bounds each frame, and each blob
// keyframe, on its own).
struct AnimSpec {
    // The timeline and the cameras; width and height must be the Scene's
    // (turntable() fills them, with the Scene's fov and margin).
    npr::animate::Shot shot;
    npr::animate::BlobAnimation blobs; // blob style: keyframe coherence (Dudley & Grimm §5)
    plant::WindParams wind;            // strength 0 = still air
    bool slf_rest_pose = true;         // regions under wind: SLFs on the rest pose (else the frame's own)
    bool trace = false;                // fill AnimFrame's traces (what flicker reports measure)
};

struct AnimFrame {
    raster::ImageRGBA8 image;
    raster::Camera camera;                             // the shot's camera at this frame
    std::map<uint32_t, std::vector<glm::vec2>> points; // blob style: control points by group id
    std::map<uint32_t, int> rank;                      // blob style: painter's position by group id
    npr::blobs::CompositeTrace trace;                  // blob style, with AnimSpec::trace
    bool has_trace = false;
    int keyframes_computed = 0; // blob style: keyframes computed so far by this renderer
    // Regions style, with AnimSpec::trace: per leaf its dominant layer,
    // colour and pixels (the wind's stability figures).
    std::vector<uint8_t> leaf_layer;
    std::vector<uint32_t> leaf_colour, leaf_pixels;
};

// Renders shot frame f (any int; ascending f is fastest).
using FrameRenderer = std::function<Result<AnimFrame>(int frame)>;

struct AnimateOptions {
    // Worker threads when no pool is given: 0 = one per core (the renderer
    // keeps its pool). The pixels do not depend on it.
    int threads = 0;
    raster::ThreadPool* pool = nullptr; // the caller's pool (then `threads` is unused)
    WarnFn warn;                        // the style's warnings; empty = dropped
    // Set from any thread to stop: the frame being drawn (and every later
    // one) ends with ErrorKind::Cancelled.
    const std::atomic<bool>* cancel = nullptr;
};

// The shot `canopy animate` starts from: the Scene's size, fov and margin,
// frame_count frames at fps, one turn about the tree from the loaded
// scene's camera direction (azimuth to = from + 360) at distance 1.
[[nodiscard]] npr::animate::Shot turntable(const Scene& scene, const LoadedScene& loaded,
                                           int frame_count = 240, double fps = 24.0);

// The shot's framing (target, unit distance, near and far), chosen once for
// the whole path from what the loaded scene's framing holds. animate() uses
// this one; camera_at(shot, framing, f) is frame f's camera.
[[nodiscard]] npr::animate::Framing shot_framing(const npr::animate::Shot& shot, const LoadedScene& loaded);

// Sets up the shot of `scene` (its style decides how) over `loaded`
// (load_scene of the same scene).
[[nodiscard]] Result<FrameRenderer> animate(const Scene& scene, const LoadedScene& loaded,
                                            const AnimSpec& spec, const AnimateOptions& options = {});

// What `canopy animate --report` measures, fed one drawn frame (of a shot
// set up with AnimSpec::trace): its flicker (npr/animate/flicker.hpp) and,
// for the region style, how still its colour regions stay
// (npr/animate/region_stability.hpp). `framing` is the shot's.
void observe_frame(const AnimFrame& frame, int index, const npr::animate::Framing& framing,
                   npr::animate::FlickerMeter& flicker, npr::animate::RegionStabilityMeter& stability);

} // namespace canopy::scene
