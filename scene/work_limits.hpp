// scene/work_limits: the work budget of a render (Scene::max_work, --max-work, scene key
// max_work), with its reason.
//
// Cost grows with triangles x covered pixels, not with the file's size: an
// 80 KB OBJ of one big triangle repeated ten thousand times asks the
// rasterizer for ten thousand frames' worth of pixel tests. Every draw of a
// render (raster/work_budget.hpp) and the styles' per-pixel passes over each
// leaf group or cluster charge one budget of kDefaultMaxWork x the image's
// pixels; passing it is ErrorKind::LimitExceeded (exit 4) before the pixels
// are touched, so a refused render costs O(triangles).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace canopy::scene {

// Pixel visits a render may make, as a multiple of its pixels. The largest a
// legitimate tree reaches (every mesh of ../shared/data, the presets, the
// ABOP grammars and the examples, in every style, at 1024^2 and 2048^2;
// docs/security.md) is 14.1, 18x below it; the 80 KB OBJ of one big
// triangle repeated 10 000 times needs 9084, 35x above it.
inline constexpr double kDefaultMaxWork = 256.0;

// Largest --max-work accepted (the budget is an unsigned 64-bit count).
inline constexpr double kMaxMaxWork = 1.0e9;

// What passing it says: "the drawing needs more than 256 times the image's
// 65536 pixels in pixel work (a mesh with many large overlapping triangles?);
// --max-work raises the budget".
inline std::string work_budget_message(double max_work, int width, int height) {
    char f[32];
    std::snprintf(f, sizeof f, "%g", max_work);
    return std::string("the drawing needs more than ") + f + " times the image's " +
           std::to_string(int64_t(width) * height) +
           " pixels in pixel work (a mesh of many large overlapping triangles?); --max-work raises the "
           "budget";
}

// The budget for a width x height image at `samples` per pixel; 0 (no
// bound) for max_work 0. The rasterizer charges each sample of a pixel, and
// the styles' per-pixel passes charge each pixel once per sample too, so the
// multiple means the same at any sample count.
inline uint64_t work_budget_pixels(double max_work, int width, int height, int samples = 1) {
    if (!(max_work > 0.0)) return 0;
    const double p = max_work * double(width) * double(height) * double(samples > 1 ? samples : 1);
    return p >= 1.8e19 ? UINT64_MAX : uint64_t(p) + 1;
}

} // namespace canopy::scene
