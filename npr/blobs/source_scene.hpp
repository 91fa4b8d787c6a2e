// npr/blobs/source_scene: the blob scene of a tree that came as a mesh
// (npr/common/source_mesh.hpp): the modeller's own triangles, with the group
// and structure ids the grouping gives their leaves and segments, so each
// blob's detail shows the real leaf cards and the trunk is the real trunk.
#pragma once

#include "core/status.hpp"
#include "npr/blobs/blob_options.hpp"
#include "npr/common/source_mesh.hpp"
#include "plant/mesher.hpp"

namespace canopy::npr::blobs {

// The source mesh as a TreeMesh: object ids from `ids` (leaf_object per
// leaf, segment_object per segment, as plant::use_grouping filled them),
// triangle_element from the source's leaf/segment per triangle.
Result<plant::TreeMesh> source_tree_mesh(const plant::TreeModel& model, SourceMesh source,
                                         const plant::MeshOptions& ids);

// Mean colour (material diffuse x texture mean, weighted by each triangle's
// area, summed in triangle order) of the leaf or the bark triangles; 0.8 grey
// when there are none.
glm::vec3 mean_colour(const plant::TreeMesh& mesh, plant::MeshElement::Kind kind);

// The texture options on a source mesh: parts not textured get their mean
// colour. Materials with an alpha cut-out keep their texture, since it gives
// the leaf cards their shape.
void apply_texture_target(plant::TreeMesh& mesh, glm::vec3 leaf_colour, glm::vec3 bark_colour,
                          TextureTarget target);

} // namespace canopy::npr::blobs
