// raster/camera: where the eye is and how the world lands on pixels.
//
// Matrices are GL-style (right-handed eye space looking down -z, clip z in
// [-w, w]); the image has y down with pixel centres at +0.5, as Direct3D.
// The matrices are built with Canopy's own trigonometry (dmath), never libm,
// so a camera is bit-identical on every machine.
#pragma once

#include "core/status.hpp"

#include <span>

#include <glm/glm.hpp>

namespace canopy::raster {

struct Camera {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    int width = 256; // the full frame in pixels
    int height = 256;
    glm::vec3 eye{0.0f, 0.0f, 1.0f}; // world position (for specular and view depth)
    bool orthographic = false;

    glm::mat4 view_proj() const { return proj * view; }
};

// A perspective camera at `eye` looking at `target`; fovy in degrees.
Camera look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float fovy_deg, int width, int height,
               float near_plane, float far_plane);

// An orthographic camera; `half_height` is half the visible height in world units.
Camera look_at_ortho(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float half_height, int width, int height,
                     float near_plane, float far_plane);

// Whether frame_points can frame `points` (padded by `pad`): every
// coordinate finite and within limits::kMaxFrameCoordinate, and an extent
// that float can resolve (limits::kMinFrameExtentRatio). ErrorKind::InvalidInput
// saying which, for the caller to prefix with the scene's name.
Status check_frameable(std::span<const glm::vec3> points, float pad);

// A perspective camera that looks along `dir` at the box [lo, hi] and fits
// its bounding sphere in the frame with a small margin; near and far hug the
// sphere so depth keeps its precision.
Camera frame_bounds(glm::vec3 lo, glm::vec3 hi, glm::vec3 dir, glm::vec3 up, float fovy_deg, int width,
                    int height, float margin = 1.05f);

// A perspective camera that looks along `dir` at the box [lo, hi] and moves
// as close as it can with all eight corners inside the frame (times
// `margin`): a tight framing for tall or wide subjects, where a bounding
// sphere leaves much of the frame empty.
Camera frame_box(glm::vec3 lo, glm::vec3 hi, glm::vec3 dir, glm::vec3 up, float fovy_deg, int width,
                 int height, float margin = 1.05f);

// The same for a cloud of points (a subject's silhouette points, each grown
// by `pad` world units): tighter still, since a box's corners stick out of a
// round crown. The camera looks at the centre of the points' box.
Camera frame_points(std::span<const glm::vec3> points, float pad, glm::vec3 dir, glm::vec3 up, float fovy_deg,
                    int width, int height, float margin = 1.05f);

} // namespace canopy::raster
