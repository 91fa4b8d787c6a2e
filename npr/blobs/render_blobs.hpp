// npr/blobs/render_blobs: one blob-style frame of a tree (Dudley & Grimm
// §4, Fig. 4), every pass in order, optionally kept for looking at.
//
// Per leafy group, in its own screen rectangle: group render -> shrink-wrap
// -> B-spline outline -> peaks and height field -> colour wash (scene
// lights) and alpha mask (blend light) -> detail (Phong, textures, optional
// silhouettes) -> wash*a + detail*(1-a) -> clipped to the outline, outline
// drawn -> billboard. Then the structure branches are z-buffered into the
// frame and the billboards composited back to front. Groups run in parallel
// (each on one thread, with its own buffers), so the bytes are the same for
// any thread count; memory is the frame's G-buffer plus one group's buffers
// per thread plus the billboards.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/status.hpp"
#include "npr/blobs/billboard.hpp"
#include "npr/blobs/blob_options.hpp"
#include "npr/blobs/blob_shape.hpp"
#include "npr/blobs/composite.hpp"
#include "npr/blobs/group_render.hpp"
#include "plant/tree_model.hpp"
#include "raster/camera.hpp"
#include "raster/image.hpp"
#include "raster/thread_pool.hpp"
#include "raster/work_budget.hpp"

namespace canopy::npr::blobs {

// The paper's Fig. 4 stages of one group, each the size of its region.
struct BlobGroupPasses {
    uint32_t id = 0;
    raster::Rect region;
    raster::ImageRGBA8 group;     // a: the group alone, Phong-shaded in its materials' mean colours
    raster::ImageRGBA8 shrink;    // b: start circle, control points, spline
    raster::ImageRGBA8 peaks;     // c: outline, peak centres, height field grid
    raster::ImageRGBA8 side;      // d: the blob mesh seen from the side
    raster::ImageRGBA8 abstract;  // e: the colour wash
    raster::ImageRGBA8 mask;      // f: the alpha mask
    raster::ImageRGBA8 detail;    // g: the leaves, photoreal
    raster::ImageRGBA8 billboard; // h: clipped, outlined
};

struct BlobPasses {
    std::vector<BlobGroupPasses> groups; // in group order
    raster::ImageRGBA8 structure;        // the structure branches over the background
};

struct BlobInfo {
    uint32_t id = 0;
    raster::Rect region;
    float depth = 1.0f;
    std::vector<glm::vec2> control_points; // frame pixels
    int missed_points = 0;                 // control points that met no leaf
    // Covered pixels of the group left outside its outline by the fit
    // (BlobOptions::outline_fit = Leaves; 0 unless its passes ran out). 0
    // with the paper's fit, which does not count them, and in an animation's
    // in-betweens, whose outlines come from the keyframes.
    size_t outside_pixels = 0;
};

// Seconds per stage, summed over groups (thread time), and the wall time.
struct BlobStageTimes {
    double structure = 0, group_render = 0, shrink_wrap = 0, spline = 0, geometry = 0, shading = 0,
           combine = 0, outline = 0, composite = 0, total = 0;
    double attach = 0; // the groups' own branches: picked per blob (thread time), then drawn (wall)
};

struct BlobFrame {
    raster::ImageRGBA8 image;
    std::vector<BlobInfo> blobs; // in painter's order (drawn first = first)
    BlobStageTimes times;
};

// What a blob frame keeps for the next, so that drawing the same scene again
// (scene::Renderer) allocates nothing on the heap from the second frame on:
// the frame's lists, each group's billboard, outline and branches, and each
// worker's buffers (the G-buffers of a group, its wash, mask and detail, the
// rasterizer's bins), grown to the largest group any worker met, so that
// which worker takes which group (it varies from frame to frame) does not
// matter. Its memory is what the frame's needed, kept. One frame at a time
// (a workspace serves one render_blobs_into call at a time); it may be moved
// but not copied. The bytes of a frame do not depend on it.
struct BlobWorkspace {
    BlobWorkspace();
    ~BlobWorkspace();
    BlobWorkspace(BlobWorkspace&&) noexcept;
    BlobWorkspace& operator=(BlobWorkspace&&) noexcept;
    struct Kept; // render_blobs.cpp
    std::unique_ptr<Kept> kept;
};

// How render_blobs_into draws one frame (all optional).
struct BlobRenderOptions {
    BlobPasses* passes = nullptr;         // every stage too (Fig. 4); allocates
    raster::WorkBudget* budget = nullptr; // charged by every draw (see render_blobs)
    const FramePlan* plan = nullptr;      // an animation's in-between (see render_blobs)
    CompositeTrace* trace = nullptr;      // who owns each pixel (see render_blobs); allocates
    BlobWorkspace* workspace = nullptr;   // kept from frame to frame; nullptr = a temporary one
    // The frame is drawn here (its storage reused when it has the frame's
    // size) and BlobFrame::image is left empty; nullptr = into BlobFrame::image.
    raster::ImageRGBA8* image = nullptr;
    // Samples per pixel (raster/samples.hpp) of the structure, the attached
    // branches and each group's detail: the structure and branches become a
    // layer laid in its place in the painter's order (composite.hpp), the
    // detail is laid over the wash by its coverage. The blobs' shapes (the
    // group coverage the outline wraps) stay the one-sample draw's, as
    // blob_shapes and the keyframes see them. A group of more than one
    // batch of triangles keeps one-sample detail.
    int samples = 1;
};

// Checks every option against its range; the message names the option.
Status validate_blob_options(const BlobOptions& options);

Result<BlobFrame> render_blobs(const plant::TreeModel& model, const BlobOptions& options,
                               const raster::Camera& camera, raster::ThreadPool& pool,
                               BlobPasses* passes = nullptr);

// The same from a scene built once (build_blob_scene), e.g. for many frames.
// With a `budget` (raster/work_budget.hpp), every draw charges it and the
// per-pixel passes of each group charge its rectangle's pixels, all before
// that work is done: a tree of many groups each spanning the frame is
// refused (LimitExceeded) in O(groups + triangles).
// With a plan (an animation's in-between, npr/animate), the blobs take the
// plan's shapes, opacity, order and cross-fades instead of shrink-wrapping
// and sorting; the pixels (group render, detail, wash, mask) are this
// frame's. With a trace, who owns each pixel is recorded (flicker metrics).
Result<BlobFrame> render_blobs(const BlobScene& scene, const BlobOptions& options,
                               const raster::Camera& camera, raster::ThreadPool& pool,
                               BlobPasses* passes = nullptr, raster::WorkBudget* budget = nullptr,
                               const FramePlan* plan = nullptr, CompositeTrace* trace = nullptr);

// The same into `frame` (its blobs' storage reused). With a kept workspace,
// the frame's image drawn into a kept image and no passes or trace, a frame
// of the same scene, options and camera drawn again allocates nothing.
[[nodiscard]] Status render_blobs_into(const BlobScene& scene, const BlobOptions& options,
                                       const raster::Camera& camera, raster::ThreadPool& pool,
                                       BlobFrame& frame, const BlobRenderOptions& how = {});

} // namespace canopy::npr::blobs
