// npr/regions/render_regions: one frame of the colour-region style
// (Akagi et al., "Controlling Color Regions of Leaves with Painting
// Techniques for Landscape Arts").
//
// Per frame: leaves turn toward the eye (facing.hpp); clusters per
// generation (clusters.hpp); the five SLFs per leaf (slf.hpp); each layer's
// mask and the composite per leaf (synthesis.hpp); the tree meshed with one
// object id per leaf and rasterized once; the per-leaf colour table resolved
// through the id buffer (lookup.hpp); branches painted flat or photoreal;
// then, optionally, laid over a background painting. Deterministic: the
// bytes do not depend on the thread count or the SIMD target.
#pragma once

#include <string>
#include <vector>

#include "core/status.hpp"
#include "npr/common/source_mesh.hpp"
#include "npr/regions/region_options.hpp"
#include "npr/regions/slf.hpp"
#include "npr/regions/synthesis.hpp"
#include "plant/clusters.hpp"
#include "plant/tree_model.hpp"
#include "raster/camera.hpp"
#include "raster/gbuffer.hpp"
#include "raster/image.hpp"
#include "raster/mesh.hpp"
#include "raster/rasterizer.hpp"
#include "raster/thread_pool.hpp"
#include "raster/work_budget.hpp"

namespace canopy::npr::regions {

// Intermediate images, in the tree frame's size: "slf_diffuse",
// "slf_<name>_g<1..4>" for the other four SLFs (grey, light = 1),
// "mask_<k>_<layer name>" (grey alpha of layer k, 1-based), "composite".
// Empty pixels of grey passes are opaque dark blue (0.16, 0.18, 0.32).
struct RegionPasses {
    struct Named {
        std::string name;
        raster::ImageRGBA8 image;
    };
    std::vector<Named> images;
    // Each paint's share of the frame's foliage (synthesis.hpp; index 0 =
    // the base colour, k = layer k).
    PaintShares shares;
};

struct RegionFrame {
    raster::ImageRGBA8 image; // RGBA; transparent where no tree (and no background)
    size_t leaves = 0;
    size_t triangles = 0;
    glm::dvec3 light{0.0}; // the light direction used (world)
    size_t cut_pixels = 0; // over a background: tree pixels outside it, cut off
    // With RegionRenderOptions::trace_leaves, per leaf: its dominant paint
    // (synthesis.hpp dominant_layers), its packed colour and its pixels.
    std::vector<uint8_t> leaf_layer;
    std::vector<uint32_t> leaf_colour;
    std::vector<uint32_t> leaf_pixels;
};

// What a tree's SLFs need that no camera changes (slf.hpp SlfFixed): its
// clusters and the fixed part of the basis, most of a frame's preparation.
// Made once by prepare_region_shading for a shot whose shading tree stays
// the same (a still tree, or wind with the SLFs on the rest pose).
struct RegionShading {
    size_t leaves = 0;
    plant::Clusters clusters;
    SlfFixed fixed;
};

// The shading of `shading_tree` (the drawn tree, or RegionRenderOptions::
// shading_tree); refuses a tree whose leaf-cluster pairs pass the limit.
Result<RegionShading> prepare_region_shading(const plant::TreeModel& shading_tree);

// The memory a frame works in, for a caller that draws the same geometry
// frame after frame (scene::Renderer): once it has grown to the frame, the
// frame allocates nothing. Thread safety: one frame at a time.
struct RegionScratch {
    SlfTable slfs;
    std::vector<uint32_t> colours, table;            // per leaf; the id lookup
    std::vector<uint32_t> branch_front, branch_back; // per triangle: the branches' paint
    raster::ClipMesh clip;
    raster::DrawScratch draw;
    raster::ImageRGBA8 tree; // the tree alone, before it goes over a painting
};

struct RegionRenderOptions {
    bool scalar_reference = false; // scalar kernels instead of SIMD (tests)
    // When a frame needs a G-buffer (passes, photoreal branches; a plain
    // frame is resolved tile by tile without one), it is drawn into this one
    // when given, so a caller rendering frame after frame keeps its memory
    // mapped instead of faulting in a fresh one each time (several ms a
    // frame). The bytes do not depend on it.
    raster::GBuffer* gbuffer = nullptr;
    // Charged by the frame's draws (raster/work_budget.hpp); nullptr = unbounded.
    raster::WorkBudget* budget = nullptr;
    // Samples per pixel of the frame (raster/samples.hpp): each sample's
    // leaf colour looked up and the pixel's samples averaged, so the
    // regions' edges and thin twigs are antialiased. With passes, the grey
    // passes and shares come from a one-sample G-buffer drawn beside it and
    // the composite is the multisampled frame. Photoreal bark is lit once per
    // pixel and triangle by a multisampled Phong draw in which the leaves are
    // unlit flat colours. More than one batch of triangles needs a G-buffer:
    // one sample, more refused.
    int samples = 1;
    // Fill RegionFrame's per-leaf trace (the wind's stability figures).
    bool trace_leaves = false;
    // Wind (plant/wind.hpp): the tree whose leaves the SLFs are evaluated
    // on, the same leaves in the same order as the drawn (posed) tree; its
    // rest pose keeps every leaf's colour region still while it sways.
    // nullptr = the drawn tree (the frame's own pose).
    const plant::TreeModel* shading_tree = nullptr;
    // prepare_region_shading of that tree (shading_tree, else the drawn
    // one), made once for the shot; nullptr = made for this frame. The bytes
    // are the same; a shading of another leaf count is refused, of another
    // tree with as many leaves is the caller's mistake.
    const RegionShading* shading = nullptr;
    // Kept from frame to frame; nullptr = the frame's own.
    RegionScratch* scratch = nullptr;
    // The frame is drawn here (its storage reused when it has the frame's
    // size) and RegionFrame::image is left empty; nullptr = into RegionFrame::image.
    raster::ImageRGBA8* image = nullptr;
};

// What a frame needs that depends only on the eye, the facing rate and the
// branch style: the leaves turned toward the eye, their clusters and the
// mesh (leaf i = object i + 1, every branch = object leaves + 1). Frames that
// change only the light, the layers, colours or the painting reuse it (a
// palette animation, several looks of one still, the benchmark), so they
// skip facing, clustering and meshing, most of a frame's work.
struct RegionGeometry {
    glm::dvec3 eye{0.0};
    glm::mat4 view{1.0f}; // the camera's (the view SLF and a camera-relative light use it)
    double facing_rate = 0.0;
    BranchStyle branches = BranchStyle::Palette;
    plant::TreeModel faced;
    plant::Clusters clusters;
    SlfBasis slf_basis; // the light-independent part of the SLFs
    raster::Mesh mesh;
    uint32_t branch_id = 0;
};

// A tree that came as a mesh (npr/common/source_mesh.hpp): its own triangles
// are drawn, each leaf's part in its leaf's colour and turned with its frame
// (facing); bark is one object as usual.
using SourceMesh = npr::SourceMesh;

// With `shading_tree` (RegionRenderOptions), clusters and SLFs come from
// it; with `shading`, from that (prepare_region_shading of the shading tree).
// With a `pool` of two or more workers, the meshing and the SLF basis are
// made side by side; the geometry is the same either way.
Result<RegionGeometry> prepare_region_geometry(const plant::TreeModel& model, const RegionOptions& options,
                                               const raster::Camera& camera, SourceMesh source = {},
                                               const plant::TreeModel* shading_tree = nullptr,
                                               const RegionShading* shading = nullptr,
                                               raster::ThreadPool* pool = nullptr);

// A frame from prepared geometry: the same bytes as render_regions(model,
// ...) for the same options and camera. The camera's eye, the facing rate
// and the branch style must be those the geometry was prepared for (else an
// error naming the one that differs).
Result<RegionFrame> render_regions(const RegionGeometry& geometry, const RegionOptions& options,
                                   const raster::Camera& camera, raster::ThreadPool& pool,
                                   RegionPasses* passes = nullptr, const RegionRenderOptions& render = {});

// prepare_region_geometry then the frame.
Result<RegionFrame> render_regions(const plant::TreeModel& model, const RegionOptions& options,
                                   const raster::Camera& camera, raster::ThreadPool& pool, SourceMesh source,
                                   RegionPasses* passes = nullptr, const RegionRenderOptions& render = {});
Result<RegionFrame> render_regions(const plant::TreeModel& model, const RegionOptions& options,
                                   const raster::Camera& camera, raster::ThreadPool& pool,
                                   RegionPasses* passes = nullptr, const RegionRenderOptions& render = {});

// Checks every option (facing rate in [0, 1], finite light, layers,
// background placement); messages name the field.
Status validate_region_options(const RegionOptions& options);

} // namespace canopy::npr::regions
