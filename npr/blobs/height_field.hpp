// npr/blobs/height_field: the blob's approximate 3D shape (Dudley & Grimm
// §4.2.1c-d, Fig. 4c-d).
//
// A screen-aligned (limits::kHeightFieldCells)^2-cell grid, placed at the
// group's depth facing the viewer and scaled to cover the blob's screen box;
// each vertex rises toward the viewer by blob_height grid units times
// h = (sum of three Gaussian peaks) / (its largest value on the grid), so the
// top is exactly blob_height. Peak centres: the control points split into
// thirds (point k in third floor(3k/N)), each third's mean averaged with the
// blob centre. Gaussians are exp(-d^2 / (2 sigma^2)) with dmath::expf.
// The mesh is ordinary raster geometry, so the colour wash and the alpha mask
// are plain Phong passes of the same rasterized G-buffer.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "raster/camera.hpp"
#include "raster/mesh.hpp"

namespace canopy::npr::blobs {

std::array<glm::vec2, 3> peak_centres(std::span<const glm::vec2> control, glm::vec2 centre);

struct HeightField {
    int cells = 0;                    // per side; (cells+1)^2 vertices
    glm::vec2 lo{0.0f}, hi{0.0f};     // screen box (frame pixels) the grid covers
    std::vector<float> h;             // per vertex, row-major from lo, in [0, 1]
    std::array<glm::vec2, 3> peaks{}; // frame pixels
    float sigma = 0.0f;               // pixels
};

HeightField height_field(glm::vec2 lo, glm::vec2 hi, const std::array<glm::vec2, 3>& peaks, float sigma,
                         int cells);
// The same into `out`, its heights' storage reused.
void height_field(glm::vec2 lo, glm::vec2 hi, const std::array<glm::vec2, 3>& peaks, float sigma, int cells,
                  HeightField& out);

// The grid as a mesh in world space: at view-space depth `view_z` (negative,
// in front of the eye), height blob_height grid units toward the eye, smooth
// vertex normals. One material (diffuse `colour`, no specular).
raster::Mesh blob_mesh(const HeightField& hf, const raster::Camera& camera, float view_z, float blob_height,
                       glm::vec3 colour);
// The same into `out` (every array replaced, storage reused), with the
// view-space vertices in `scratch`: no allocation once both have grown.
void blob_mesh(const HeightField& hf, const raster::Camera& camera, float view_z, float blob_height,
               glm::vec3 colour, raster::Mesh& out, std::vector<glm::dvec3>& scratch);

// View-space depth of a world point (negative in front of the eye).
float view_depth(const raster::Camera& camera, glm::vec3 world);

} // namespace canopy::npr::blobs
