// npr/animate/camera_path: the shot's timeline and where the camera is at
// each frame: a turntable (azimuth from/to), a zoom (distance from/to), an
// elevation (from/to), or keyed cameras interpolated smoothly.
//
// A frame is a pure function of (shot, frame index): camera_at reads only
// the shot and its framing, never a previous frame, so any frame rendered
// alone is the same frame of a whole run. The framing (the target, the unit
// distance, near and far) is chosen once for the whole shot by frame_shot,
// from the union of the path: every sampled camera direction must see the
// subject whole at distance 1, so nothing zooms by itself.
//
// Turntable: at frame f of a shot of N frames, t = f / N, and azimuth,
// elevation and distance are from + (to - from) * t; so a 0..360 turntable
// loops without a repeated frame (the `to` values are reached at frame N).
// Past the last frame (keyframes of the blob coherence may lie there) the
// azimuth goes on turning and the elevation and distance stay at `to`.
// Keyed: a Hermite spline through the keys in frame order with
// Catmull-Rom tangents (one-sided at the ends), holding the first and last
// key before and after them. Angles in degrees (azimuth about +y, 0 = the
// camera on +z; elevation above the horizon, within +-89), distance as a
// multiple of the framing distance. All trigonometry is dmath's.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.hpp"
#include "raster/camera.hpp"

namespace canopy::npr::animate {

struct View {
    double azimuth = 0.0, elevation = 0.0, distance = 1.0;
};

struct CameraKey {
    double frame = 0.0;
    View view;
};

struct CameraPath {
    View from, to;               // the turntable / zoom
    std::vector<CameraKey> keys; // when not empty: the keyed path (frames ascending, distinct)
};

struct Shot {
    int frame_count = 240;
    double fps = 24.0;
    CameraPath path;
    int width = 512, height = 512;
    float fov = 35.0f;    // vertical, degrees
    float margin = 1.05f; // framing margin (1 = touching the frame)
};

// Chosen once per shot (frame_shot).
struct Framing {
    glm::vec3 target{0.0f};
    double distance = 1.0; // world units at path distance 1
    float near_plane = 0.01f, far_plane = 100.0f;
};

// Checks ranges (frame count, fps, elevations, distances, keys); the message names the field.
Status validate_shot(const Shot& shot);

// The view at (fractional) frame f.
View view_at(const Shot& shot, double frame);

// The framing of the subject given as points grown by `pad`, over the path
// sampled at up to 720 frames and every key.
Framing frame_shot(const Shot& shot, std::span<const glm::vec3> points, float pad);

raster::Camera camera_at(const Shot& shot, const Framing& framing, double frame);

// A key as text, "FRAME:azimuth=A,elevation=E,distance=D" (each field
// optional; missing ones take `defaults`).
Result<CameraKey> parse_camera_key(std::string_view text, const View& defaults);

// Sorts keys by frame; two keys on one frame are an error naming it.
Status sort_keys(std::vector<CameraKey>& keys);

} // namespace canopy::npr::animate
