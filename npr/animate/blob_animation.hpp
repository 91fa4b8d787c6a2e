// npr/animate/blob_animation: one frame of a blob-style shot, with paper
// A's inter-frame coherence (keyframes.hpp) or without it.
//
// render_blob_frame(f) needs only the shot and f: the keyframes it uses are
// computed through the shot's cameras (camera_path.hpp) and kept in a cache
// that changes the speed, never the bytes, so a frame rendered alone (one
// shard, a resumed run) is bit-identical to the same frame of a whole run.
// Coherence::None shrink-wraps every frame afresh (what the paper avoids),
// for comparison.
#pragma once

#include <functional>
#include <map>
#include <vector>

#include "core/status.hpp"
#include "npr/animate/camera_path.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "plant/skin.hpp"

namespace canopy::npr::animate {

enum class Coherence { Keyframes, None };

struct BlobAnimation {
    Coherence coherence = Coherence::Keyframes;
    int keyframe_every = 8; // paper: "every nth frame"; 1..limits::kMaxKeyframeEvery
    int samples = 1;        // per pixel of each frame (blobs::BlobRenderOptions::samples)
};

// What a run keeps from frame to frame: keyframe index -> shapes (frames
// rendered in ascending order reuse them; keyframes behind the current
// segment are dropped), and the frames' workspace, so that a frame does not
// allocate and first-touch its buffers again (at 1024x1024 that was a third
// of a blob frame). Neither changes a frame's bytes.
struct KeyframeCache {
    std::map<int, std::vector<blobs::BlobShape>> keys;
    int computed = 0; // keyframes computed so far (for reports)
    blobs::BlobWorkspace workspace;
};

Status validate_blob_animation(const BlobAnimation& a);

// The scene at a shot frame, for a tree that moves (wind: the groups ride on
// their branches, posed_blob_scene). The keyframes take the scene at their
// own frames, so the interpolated outlines follow the sway.
using BlobSceneAt = std::function<Result<blobs::BlobScene>(int frame)>;

// `rest` with its mesh moved by `pose` (skinned by `skin`, plant/skin.hpp)
// and its groups' centres and bounds taken from `posed`, the tree in the same
// pose. The grouping and ids stay the rest pose's: a group keeps its id.
blobs::BlobScene posed_blob_scene(const blobs::BlobScene& rest, const plant::MeshSkin& skin,
                                  const plant::TreePose& pose, const plant::TreeModel& posed,
                                  raster::ThreadPool* pool = nullptr);

// With a `budget` (raster/work_budget.hpp), the frame and each keyframe it
// computes are charged against fresh budgets of its limit and message, never
// against one shared by the run: whether a frame passes is the same whichever
// frames were rendered before it (a shard, a resumed run). `budget` itself
// is only read.
Result<blobs::BlobFrame> render_blob_frame(const blobs::BlobScene& scene, const blobs::BlobOptions& options,
                                           const Shot& shot, const Framing& framing,
                                           const BlobAnimation& animation, int frame, KeyframeCache& cache,
                                           raster::ThreadPool& pool, blobs::CompositeTrace* trace = nullptr,
                                           const raster::WorkBudget* budget = nullptr,
                                           const BlobSceneAt* scene_at = nullptr);

} // namespace canopy::npr::animate
