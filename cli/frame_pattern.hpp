// cli/frame_pattern: `-o out/frame_%04d.png`, the printf-style file pattern
// of an animation's frames: exactly one %d or %0Nd (N = 1..9), '%%' for a
// literal percent sign, nothing else after a '%'.
#pragma once

#include <string>

#include "core/status.hpp"

namespace canopy::cli {

// Checks the pattern; the message quotes it.
Status check_frame_pattern(const std::string& pattern);

// The file of `frame` (the pattern already checked).
std::string frame_path(const std::string& pattern, int frame);

} // namespace canopy::cli
