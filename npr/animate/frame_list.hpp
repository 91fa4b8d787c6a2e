// npr/animate/frame_list: which frames to render, in the syntax render farms
// use ("1-30,47,50-60x2"), and how a list is split among shards.
//
// A list is comma-separated items: N (one frame), A-B (A to B inclusive) or
// A-BxS (every S-th frame from A, up to B). Spaces around items are allowed.
// Frames are shot frame indices, 0-based, each below the shot's frame count.
// The result is ascending with duplicates merged, so the same text always
// names the same set whatever its order. Errors name the item (1-based) and
// what is wrong, in one line.
#pragma once

#include <string_view>
#include <vector>

#include "core/status.hpp"

namespace canopy::npr::animate {

// Parses `text` for a shot of `frame_count` frames (1..limits::kMaxFrames).
Result<std::vector<int>> parse_frame_list(std::string_view text, int frame_count);

// Every frame of a shot: 0 .. frame_count - 1.
std::vector<int> all_frames(int frame_count);

// The frames of shard `index` of `count` (0 <= index < count): a contiguous
// run of the list, the runs as equal as can be (the first ones one longer),
// so a shard's in-between frames share their keyframes. May be empty when
// there are more shards than frames.
std::vector<int> shard_frames(const std::vector<int>& frames, int index, int count);

} // namespace canopy::npr::animate
