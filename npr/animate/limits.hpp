// npr/animate/limits: the fixed bounds of animation, together, with reasons.
#pragma once

namespace canopy::npr::animate::limits {

// Frames in one shot: an hour at 24 fps is 86 400; a bound keeps a frame
// list (and a manifest) a few megabytes at most.
inline constexpr int kMaxFrames = 100000;

// Shards of one shot: no farm array we know of is larger (Slurm's default
// MaxArraySize is 1001), and each shard has at least one frame anyway.
inline constexpr int kMaxShards = 100000;

// Keyframe spacing of the blob coherence (paper §5: "every nth frame").
inline constexpr int kMaxKeyframeEvery = 1000;

// Keyed cameras ([[animate.camera]]) of one shot.
inline constexpr int kMaxCameraKeys = 10000;

// Frames per second.
inline constexpr double kMaxFps = 1000.0;

// Text of a frame list, in bytes.
inline constexpr size_t kMaxFrameListBytes = 1 << 16;

} // namespace canopy::npr::animate::limits
