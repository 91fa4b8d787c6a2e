// io/mesh_tree: a plant::TreeModel from a mesh made by any tool, so both
// painterly styles run on trees that were modelled, not grown.
//
// Exports rarely say what is leaf and what is bark, and never give the
// branch hierarchy, so both are inferred, deterministically (same mesh, same
// tree, bit for bit; no libm transcendentals, fixed orders):
// - Leaf or bark, per triangle, first rule that decides: the caller's
//   `leaf_materials` list (then every other material is bark); else the
//   words in the material, then group, then object name (leaf, leaves,
//   foliage, needle, green, ..., and fruit: berry, fruit, apple, ... / bark,
//   wood, trunk, branch, ...); else a
//   bound texture with alpha (cut-out cards are leaves); else geometry:
//   a connected part that is small and flat is a leaf.
// - Each leaf is one connected component of leaf triangles (triangles
//   sharing a vertex position); a closed component as big as half the
//   mesh is a crown modelled as one mass, cut into cells, each a leaf.
// - Branches: each connected bark part is cut into rings by geodesic
//   distance from its lowest point; each ring piece becomes a segment from
//   its parent piece's centre to its own, radius = mean distance of its
//   vertices from the centre. At a fork the child with the most bark after
//   it continues the generation, the others get +1. A part that touches no
//   earlier one hangs on the nearest earlier segment, one generation up
//   (parts are taken lowest first). Leaves hang on the nearest segment.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "io/obj.hpp"
#include "plant/tree_model.hpp"
#include "raster/mesh.hpp"

namespace canopy::io {

struct MeshTreeOptions {
    // Materials (exact names) that are leaves; when not empty, every other
    // material is bark and names, alpha and geometry are not consulted.
    std::vector<std::string> leaf_materials;
    // Geometry rule: a part is small when its box diagonal is below this
    // fraction of the whole mesh's, flat when its area-weighted normals
    // agree (|sum of area vectors| >= flat_agreement * total area).
    double small_fraction = 0.15;
    double flat_agreement = 0.6;
    // Rings per bark part along its geodesic length (more: finer segments).
    int rings = 16;
    // A closed connected leaf part (at most 1 % of its edges open) whose box
    // diagonal passes this fraction of the whole mesh's is a mass of foliage
    // (a crown modelled as one closed surface): it is cut into cells of
    // 1/mass_cells of the mesh's largest side, each a leaf (0 = never cut).
    double mass_fraction = 0.5;
    int mass_cells = 8;
};

// How a triangle's kind was decided.
enum class LeafRule : uint8_t { Override, Material, Group, Object, Alpha, Geometry };
const char* leaf_rule_name(LeafRule rule);

struct MeshTree {
    plant::TreeModel tree;
    // The scene's mesh with object_ids set: leaf i -> 1 + i, bark triangles
    // -> 1 + leaf count + their segment.
    raster::Mesh mesh;
    std::vector<uint8_t> triangle_is_leaf; // per triangle
    std::vector<LeafRule> triangle_rule;   // per triangle: what decided
    std::vector<int32_t> triangle_leaf;    // per triangle: leaf index, -1 for bark
    std::vector<int32_t> triangle_segment; // per triangle: segment index, -1 for leaves
    size_t bark_parts = 0;                 // connected bark components
    size_t leaf_triangles = 0;
    size_t bark_triangles = 0;
    std::vector<Error> warnings;
};

// Infers leaves and branches. Errors: a `leaf_materials` name the scene does
// not have; limits (mesh_tree.cpp kMax*) passed.
Result<MeshTree> mesh_to_tree(const ObjScene& scene, const MeshTreeOptions& options);

// The classification word rule alone: +1 leaf, -1 bark, 0 undecided.
int leaf_word_vote(const std::string& name);

} // namespace canopy::io
