// scene/draw: one style's picture of a loaded tree from one camera, the
// step scene/render.hpp takes for a still and scene/animate.hpp for every
// frame of a shot (with the frame's camera and, under wind, the posed tree).
//
// A DrawContext points at what was loaded (scene/load_scene.hpp) and says
// where to draw; the style's own options come from the Scene. Warnings (a
// white outline on white, a tree cut off by its painting) go to `warn`, so
// the library prints nothing itself.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.hpp"
#include "npr/blobs/group_render.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/regions/render_regions.hpp"
#include "plant/mesher.hpp"
#include "plant/presets.hpp"
#include "plant/tree_model.hpp"
#include "raster/camera.hpp"
#include "raster/gbuffer.hpp"
#include "raster/image.hpp"
#include "raster/mesh.hpp"
#include "raster/rasterizer.hpp"
#include "raster/thread_pool.hpp"
#include "raster/work_budget.hpp"
#include "scene/scene.hpp"

namespace canopy::scene {

// Receives a warning's text (one line, no "warning:" prefix).
using WarnFn = std::function<void(std::string_view)>;

// What a draw keeps from one frame to the next, so that drawing the same
// scene again allocates nothing (scene::Renderer holds one; docs/embedding.md).
// A cache serves one scene: one tree, one style's options, one size.
// Thread safety: one draw at a time.
struct DrawCache {
    std::optional<plant::TreeMesh> photo_mesh; // the photo style's mesh of a grown tree
    raster::ClipMesh clip;                     // the frame's mesh through the camera
    raster::DrawScratch draw;                  // the rasterizer's bins and tile buffers
    // The region style: its geometry for the scene's camera, the frame's
    // memory, and the painting as read (and scaled).
    // The blob style: its options as drawn, its groups and mesh, the frame's
    // memory and its blobs (the frame's image is the caller's).
    std::optional<npr::blobs::BlobOptions> blob_options;
    std::optional<npr::blobs::BlobScene> blob_scene;
    npr::blobs::BlobWorkspace blobs;
    npr::blobs::BlobFrame blob_frame;
    std::optional<npr::regions::RegionOptions> region_options;
    std::optional<npr::regions::RegionGeometry> region_geometry;
    npr::regions::RegionScratch regions;
    std::optional<raster::ImageRGBA8> painting;
};

struct DrawContext {
    const plant::TreeModel* tree = nullptr; // the tree to draw
    const plant::Preset* preset = nullptr;  // when it came from a preset (else nullptr)
    const raster::Mesh* mesh = nullptr;     // when it came from a mesh file: that mesh, textures bound
                                            // (the photo style draws it as it is; `tree` is inferred from it)
    const std::vector<int32_t>* mesh_triangle_leaf = nullptr; // with `mesh`: leaf of each triangle, -1 bark
    const std::vector<int32_t>* mesh_triangle_segment = nullptr; // with `mesh`: segment of each, -1 leaf
    double division_diameter = 0.0; // the blob grouping the source suggests (0 = the style decides)
    raster::Camera camera;          // width/height are the output size
    raster::ThreadPool* pool = nullptr;
    glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f}; // RGBA in [0, 1]; alpha 0 = transparent
    int samples = 1;                              // per pixel of the final image (Scene::samples)
    raster::WorkBudget* budget = nullptr;         // every draw and per-pixel pass charges it
    WarnFn warn;                                  // empty = warnings dropped
    DrawCache* cache = nullptr;                   // kept across frames of one scene; nullptr = none
};

// The photo style's mesh of a grown tree.
Result<plant::TreeMesh> photo_mesh(const PhotoOptions& options, const plant::TreeModel& tree);

// The photo style: a mesh from a file drawn as it is, with its textures; a
// grown tree meshed here (or given meshed, `premeshed`).
Result<raster::ImageRGBA8> draw_photo(const PhotoOptions& options, const DrawContext& ctx,
                                      const plant::TreeMesh* premeshed = nullptr);
// The same into `out`, whose storage is reused when it has the frame's size.
[[nodiscard]] Status draw_photo_into(const PhotoOptions& options, const DrawContext& ctx,
                                     raster::ImageRGBA8& out, const plant::TreeMesh* premeshed = nullptr);

// The blob options a draw uses: the spec's, with the tree's own division
// diameter unless the spec sets one and the context's background; validated.
Result<npr::blobs::BlobOptions> blob_options(const BlobsSpec& spec, const DrawContext& ctx);

// The blob style; with `passes`, every stage too (Fig. 4).
Result<npr::blobs::BlobFrame> draw_blobs(const BlobsSpec& spec, const DrawContext& ctx,
                                         npr::blobs::BlobPasses* passes = nullptr);
// The same with the frame drawn into `out` (its storage reused when it has
// the frame's size) and its blobs into `frame` (its image left empty); with
// ctx.cache, in the cache's kept workspace, so that a frame drawn again
// allocates nothing.
[[nodiscard]] Status draw_blobs_into(const BlobsSpec& spec, const DrawContext& ctx,
                                     npr::blobs::BlobFrame& frame, raster::ImageRGBA8& out,
                                     npr::blobs::BlobPasses* passes = nullptr);

// What an animation adds to a region frame.
struct RegionExtras {
    const plant::TreeModel* shading_tree = nullptr;       // SLFs on this tree's leaves (wind: the rest pose)
    std::atomic<bool>* warned = nullptr;                  // the painting's cut-off said once per shot
    raster::GBuffer* gbuffer = nullptr;                   // kept from frame to frame
    const npr::regions::RegionShading* shading = nullptr; // the shot's, when its shading tree stays
    bool trace_leaves = false;                            // fill the frame's per-leaf trace
    raster::ImageRGBA8* image = nullptr; // draw the frame here (RegionFrame::image left empty)
};

// The region style; with `passes`, its passes and the paints' shares. The
// frame's image is on the context's background (or the painting).
Result<npr::regions::RegionFrame> draw_regions(const RegionsSpec& spec, const DrawContext& ctx,
                                               npr::regions::RegionPasses* passes = nullptr,
                                               const RegionExtras& extras = {});

} // namespace canopy::scene
