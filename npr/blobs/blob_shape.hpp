// npr/blobs/blob_shape: a blob's abstract shape in one frame, apart from its
// pixels: the shrink-wrapped control points, the centre, the three regional
// centres (peaks) and the depth it is sorted by. Dudley & Grimm §5 keeps
// these "abstract data" at keyframes and interpolates them in between; an
// animation hands render_blobs a FramePlan of interpolated shapes instead of
// letting it shrink-wrap (the detail is still rendered fresh every frame).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.hpp"
#include "npr/blobs/blob_options.hpp"
#include "npr/blobs/group_render.hpp"
#include "raster/camera.hpp"
#include "raster/thread_pool.hpp"
#include "raster/work_budget.hpp"

namespace canopy::npr::blobs {

struct BlobShape {
    uint32_t id = 0;                  // the group's id (stable across frames)
    bool visible = false;             // false: nothing of the group on screen (the rest is unset)
    std::vector<glm::vec2> points;    // control points, frame pixels; point k starts at angle 2 pi k / N
    glm::vec2 centre{0.0f};           // frame pixels
    std::array<glm::vec2, 3> peaks{}; // regional centres, frame pixels
    float depth = 1.0f;               // window depth the blob is sorted and depth-tested by
    float alpha = 1.0f;               // the billboard's opacity (fading in or out), (0, 1]
};

// Between two keyframes whose depth order of a pair differs, the pair is
// drawn in the new order with the front blob's opacity, where the other
// covers it, scaled by 1 - alpha_under * (1 - s): s = 0 shows the old order,
// s = 1 the new (paper Fig. 6).
struct BlobFade {
    uint32_t front = 0, under = 0; // indices into BlobScene::leafy
    float s = 0.0f;                // 0..1 through the cross-fade
};

struct FramePlan {
    std::vector<BlobShape> shapes; // parallel to BlobScene::leafy
    std::vector<uint32_t> order;   // painter's order (back to front), indices into leafy
    std::vector<BlobFade> fades;
};

// Every leafy group's shape through `camera` (group render, shrink-wrap,
// peaks, minimum depth: the non-pixel part of render_blobs, the same values
// it finds), groups in parallel; parallel to scene.leafy.
// With a `budget`, every group's draw charges it (as render_blobs does).
// With a `workspace` (render_blobs.hpp), its transformed mesh and worker
// buffers are reused, so an animation's keyframe does not allocate and
// first-touch them again; the shapes do not depend on it.
struct BlobWorkspace;
Result<std::vector<BlobShape>> blob_shapes(const BlobScene& scene, const BlobOptions& options,
                                           const raster::Camera& camera, raster::ThreadPool& pool,
                                           raster::WorkBudget* budget = nullptr,
                                           BlobWorkspace* workspace = nullptr);

} // namespace canopy::npr::blobs
