// bench/ours: Canopy's side of the comparison, timed call by call.
//
// A frame is what a user of the library pays for one picture of a mesh:
// transform + render_phong (rasterize and shade_phong fused per tile), or
// transform + rasterize for the fill-rate test, on a ThreadPool of the given
// size, buffers kept between frames as an application would keep them. Each
// call is timed on its own, so the table can show where a frame goes.
#pragma once

#include <cstdint>
#include <vector>

#include "core/status.hpp"
#include "raster/camera.hpp"
#include "raster/mesh.hpp"

namespace canopy::bench {

struct OursRun {
    std::vector<double> total_ms, transform_ms, draw_ms; // per timed frame
    std::vector<double> cpu_ms;                          // process CPU time of each timed frame (all threads)
    uint64_t covered = 0;                                // pixels with a triangle, last frame
};

// One untimed warm-up frame, then `frames` timed ones. With `shade` false a
// frame rasterizes only (the fill-rate test). If `rgba` is given it
// receives the last shaded frame, top row first. `samples` per pixel
// (raster/samples.hpp; shaded frames only): the resolve is in the frame.
Result<OursRun> ours_draw(const raster::Mesh& mesh, const raster::Camera& camera, bool shade, int threads,
                          int frames, std::vector<uint8_t>* rgba = nullptr, int samples = 1);

} // namespace canopy::bench
