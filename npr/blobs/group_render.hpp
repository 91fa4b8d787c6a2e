// npr/blobs/group_render: the tree split into the blob paper's groups and
// meshed once, and each leaf group drawn alone into its own screen rectangle
// (Dudley & Grimm §3.1, §4.2.1a, Fig. 4a).
//
// Every later pass of a blob works inside that rectangle, so a frame costs
// the pixels the blobs cover, not groups x frame size. The rectangle is the
// screen box of the group's triangles plus `pad` pixels (room for the outline
// fringe), clamped to the frame; a group with a vertex behind the eye takes
// the whole frame. Drawing a sub-rectangle gives the same pixels as a
// whole-frame draw (raster promise), so blobs do not depend on their boxes.
#pragma once

#include <cstdint>
#include <vector>

#include "core/status.hpp"
#include "npr/blobs/blob_options.hpp"
#include "npr/common/source_mesh.hpp"
#include "plant/grouping.hpp"
#include "plant/mesher.hpp"
#include "raster/rasterizer.hpp"

namespace canopy::npr::blobs {

struct BlobScene {
    plant::Grouping grouping;
    plant::TreeMesh mesh;
    glm::vec3 leaf_colour{0.0f}; // average leaf colour (texture mean x material), the colour wash
    glm::vec3 bark_colour{0.0f};
    // Per leafy group (index into grouping.groups), its triangles in mesh order.
    std::vector<uint32_t> leafy;                  // group indices with at least one leaf and a triangle
    std::vector<std::vector<uint32_t>> triangles; // parallel to leafy
    // Each group's vertices, sorted, once: its screen box is theirs, and a
    // leaf's vertices serve about three triangles each. Empty: from the
    // triangles (the same box).
    std::vector<std::vector<uint32_t>> vertices; // parallel to leafy, or empty
    std::vector<uint32_t> structure_triangles;   // structure branches up to options.structure_level
    // For the groups' own branches (BlobOptions::attach_branches, attach.hpp):
    // the tree's segments as this scene poses them (empty when the option was
    // off), the mesher's sides and the structure's bark material.
    std::vector<plant::Segment> segments;
    int contour_sides = 8;
    uint16_t bark_material = plant::kBarkMaterial;
};

// Groups the leaves, meshes the tree with group / structure ids (thin
// branches inside groups omitted, as in the paper) and applies the texture
// options. With a source mesh, its own triangles are used (source_scene.hpp).
Result<BlobScene> build_blob_scene(const plant::TreeModel& model, const BlobOptions& options,
                                   SourceMesh source = {});

// Screen rectangle of the given triangles plus `pad`, clamped to the frame
// (width 0 when nothing is on screen).
raster::Rect screen_rect(const raster::ClipMesh& cm, const std::vector<uint32_t>& triangles, int pad);
// The same from the triangles' vertices (BlobScene::vertices).
raster::Rect screen_rect_of_vertices(const raster::ClipMesh& cm, const std::vector<uint32_t>& vertices,
                                     int pad);
// Leafy group k's screen rectangle: from its listed vertices when the scene
// has them, else from its triangles (the same box).
raster::Rect group_screen_rect(const raster::ClipMesh& cm, const BlobScene& scene, size_t k, int pad);

// Draws `triangles` alone into `region`: ids and depth of that group only
// (charging `budget`, raster/work_budget.hpp). With `closed` (the group's
// triangles are leaves of a mesh with TreeMesh::closed_leaves) back faces
// are culled: the same pixels, half the triangles. Without `barycentrics`
// (a render only shrink-wrapped, never shaded) b1 and b2 are not written.
// With a `scratch`, the rasterizer works in it (raster::DrawScratch). With
// `scalar_reference` it draws with the rasterizer's scalar reference
// (BlobOptions::scalar_reference: the same bytes, the other code).
Status group_render(const raster::ClipMesh& cm, const std::vector<uint32_t>& triangles, raster::Rect region,
                    raster::GBuffer& out, raster::ThreadPool& pool, raster::WorkBudget* budget = nullptr,
                    bool closed = false, bool barycentrics = true, raster::DrawScratch* scratch = nullptr,
                    bool scalar_reference = false);

} // namespace canopy::npr::blobs
