// npr/blobs/attach: each group's own branches, drawn from where they leave
// the structure up to where they enter the group's blob (Fig. 7, the bush:
// without them its blobs float as a cap above a bare V of first-level
// branches, and limbs end in cut stumps).
//
// The paper omits a group's thin branches ("we render only the larger
// branches, omitting smaller ones in the leaf groups"): the blob stands for
// them. But the blob is the leaves' outline, and the part of a group's
// branches between the structure and that outline is then missing. The rule
// (BlobOptions::attach_branches), per group, on the tree as drawn this frame
// (posed by the wind in an animation):
//   - start at the group's root segment, when its parent is a structure
//     segment that is drawn (generation <= structure_level);
//   - walk each chain outward, segment by segment; sample each segment's
//     projected centre line at most a pixel apart and test the samples
//     against the blob's outline mask (the filled outline polygon);
//   - where a chain first enters the outline, cut it: the last segment ends
//     a few pixels past the crossing (2 + twice its projected radius, never
//     past where the line leaves the outline again), so the billboard covers
//     its end and no stump shows, and nothing after the crossing is drawn, so
//     no limb runs through the blob and out of its far side;
//   - a chain that never enters the outline (a twig to leaves the outline
//     leaves out) is not drawn at all: it would end in the air.
// The pieces are meshed like the structure (plant::mesh_tree, its bark
// material) and z-buffered against it; each takes its own blob's depth when
// it is nearer than that, so its own billboard is always drawn over it and
// other blobs order with it as with the group.
#pragma once

#include <cstdint>
#include <vector>

#include "core/status.hpp"
#include "npr/blobs/blob_options.hpp"
#include "npr/blobs/composite.hpp"
#include "npr/blobs/group_render.hpp"
#include "plant/mesher.hpp"
#include "plant/tree_model.hpp"
#include "raster/camera.hpp"
#include "raster/gbuffer.hpp"
#include "raster/image.hpp"
#include "raster/rasterizer.hpp"
#include "raster/thread_pool.hpp"
#include "raster/work_budget.hpp"

namespace canopy::npr::blobs {

// Appends to `out` the pieces of leafy group k's branches (above) for a blob
// whose outline mask is `inside` (1 = inside the outline polygon), the size
// of `region`, in frame pixels. Each piece is a copy of the scene's segment,
// the last of a chain cut short; `source` gets each piece's segment index.
// `scratch`, when given, holds what the walk works in (kept from blob to blob).
struct PieceScratch {
    std::vector<float> cut;
    std::vector<int32_t> up;
    std::vector<uint8_t> reach, full;
};
void attached_pieces(const BlobScene& scene, size_t k, int structure_level, const raster::Camera& camera,
                     raster::Rect region, const std::vector<uint8_t>& inside,
                     std::vector<plant::Segment>& out, std::vector<uint32_t>& source,
                     PieceScratch* scratch = nullptr);

// Draws the pieces (their parents as scene segment indices, `source` their
// own, `object` their group's id) under `lights` into `frame` (the structure
// over the background) and into `structure` (the structure's G-buffer, which
// becomes one holding only depth, over the structure and the pieces).
// `push_depth[id]` is the depth of group id's billboard: a piece nearer than
// it takes a depth just behind it.
// With samples > 1 the pieces go into `layer` (draw_structure's) instead of
// the frame: multisampled over nothing, laid over the layer where the
// nearest of a pixel's covered samples is in front of the structure there,
// under it elsewhere; their depth is the nearest covered sample's.
// `scratch`, when given, holds what the draw works in, kept from frame to
// frame so that a frame's pieces are drawn without allocating.
struct AttachScratch {
    plant::TreeModel model; // the pieces as a tree
    plant::MeshOptions mesh_options;
    plant::TreeMesh mesh;
    plant::MeshScratch meshing;
    raster::Texture bark; // the structure's bark texture, while the mesh does not hold it
    std::vector<int32_t> at;
    std::vector<uint32_t> triangles;
    raster::ClipMesh clip;
    raster::GBuffer g;
    raster::ImageRGBA8 part;
    raster::DrawScratch draw;
    std::vector<uint8_t> front; // multisampled: the pieces' pixels in front of the structure
};
Status draw_attached(const BlobScene& scene, const std::vector<plant::Segment>& pieces,
                     const std::vector<uint32_t>& source, const std::vector<uint32_t>& object,
                     const std::vector<float>& push_depth, const raster::Camera& camera,
                     const BlobOptions& options, raster::GBuffer& structure, raster::ImageRGBA8& frame,
                     raster::ThreadPool& pool, raster::WorkBudget* budget = nullptr,
                     AttachScratch* scratch = nullptr, int samples = 1, StructureLayer* layer = nullptr);

} // namespace canopy::npr::blobs
