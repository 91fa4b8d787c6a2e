// plant/mesher: a TreeModel as triangles the rasterizer draws.
//
// Both painterly styles need the tree as geometry with ids: the blob style
// draws each leaf group alone and the structure branches as solids, the
// colour-region style looks leaves up by id. So every triangle carries the
// object id the caller chose for its segment or leaf, and TreeMesh says which
// element each triangle came from.
//
// Branches: each axis (a segment and the segments that continue it with the
// same object id, see axis_continuations) is one generalized cylinder: a ring
// of `sides` vertices at each joint, in the plane halfway between the two
// segments' directions, the rings' orientation carried along by parallel
// transport, so joints have no cracks and no twist; flat caps close both ends.
// Per axis of k segments: (k+1)(sides+1) side vertices (the seam is doubled
// for the uvs) + 2(sides+1) cap vertices; 2*sides*k + 2*sides triangles.
// Bark uvs: u around (0..1), v = distance along the axis / circumference at
// its base, so the bark texture keeps its aspect.
// Leaves (blob paper §3.2): the outline is a fan from the base; the front
// (normal = leaf up) and the back (reversed) are offset by +-thickness/2 and
// joined by side walls, so each leaf is a closed, double-sided solid: an
// outline of m points gives 4m vertices (2m for the sheets, 2m for the rim,
// whose normals lean out of the blade so its edge shades round, not as a
// dotted dark line) and 4m - 4 triangles (thickness 0: one sheet, m
// vertices, m - 2 triangles, a two-sided material).
// Leaf uvs per leaf (the texture stretched over the blade: u across, v from
// base 0 to tip 1) or per face (each triangle gets the whole texture, and its
// own three vertices).
// Materials: 0 bark, 1 leaf; textures from bark_leaf_textures (0 bark, 1 leaf).
// Elements the float mesh cannot hold (coordinates, radii or sizes beyond
// limits::kMaxCoordinate, non-finite frames) are left out, never drawn as
// infinities. Deterministic: same model and options, same bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "core/status.hpp"
#include "plant/grouping.hpp"
#include "plant/tree_model.hpp"
#include "raster/mesh.hpp"

namespace canopy::plant {

enum class LeafUv : uint8_t { PerLeaf, PerFace };

struct MeshOptions {
    int sides = 0;                // sides of a branch's cylinder; 0 = the model's contour_sides (view file)
    bool caps = true;             // close branch ends
    double leaf_thickness = 0.02; // fraction of each leaf's size, 0..1; 0 = a single two-sided sheet
    LeafUv leaf_uv = LeafUv::PerLeaf;
    // Object id of each segment / leaf (size = the model's count), or empty:
    // every branch 1, every leaf 2. Id 0 leaves the element out of the mesh.
    std::vector<uint32_t> segment_object;
    std::vector<uint32_t> leaf_object;
    int texture_size = 128; // 0 = no textures (flat bark brown and leaf green materials)
    uint64_t texture_seed = 1;
};

// What each triangle was made from.
struct MeshElement {
    enum Kind : uint8_t { Branch, Leaf };
    Kind kind = Branch;
    uint32_t index = 0; // segment or leaf index in the model
};

struct TreeMesh {
    raster::Mesh mesh;
    std::vector<MeshElement> triangle_element; // per triangle
    size_t branch_triangles = 0;
    size_t leaf_triangles = 0;
    // Every leaf is a closed solid with its faces outward (solid leaves, each
    // blade's fan from its base turning the way its normal points). Then no
    // back face of a leaf is ever seen (from outside every leaf): a draw of
    // leaves may cull them and give the same pixels for half the triangles.
    bool closed_leaves = false;
};

inline constexpr uint16_t kBarkMaterial = 0;
inline constexpr uint16_t kLeafMaterial = 1;

Result<TreeMesh> mesh_tree(const TreeModel& model, const MeshOptions& options = {});

// What mesh_tree works in, kept by a caller meshing again and again (the
// blob style's attached branches, every frame).
struct MeshScratch {
    std::vector<uint32_t> chain_segments, chain_begin, leaves; // the plan
    std::vector<uint8_t> use, has_prev;
    std::vector<int32_t> cont;
    std::vector<double> cs, sn;
    std::vector<glm::dvec3> dirs, points, rim_out;
    std::vector<glm::dvec2> local;
    std::vector<uint32_t> tris;
};
// The same mesh into `out` (every array replaced, storage reused): with
// texture_size 0 it allocates nothing once `out` and `scratch` have grown.
[[nodiscard]] Status mesh_tree_into(const TreeModel& model, const MeshOptions& options, TreeMesh& out,
                                    MeshScratch& scratch);

// Object ids from a grouping: every leaf its group's id, every structure
// segment its own id, thin segments (inside groups) their group's id, or 0
// (left out, as the blob paper draws them) when omit_thin_branches.
void use_grouping(MeshOptions& options, const Grouping& grouping, bool omit_thin_branches);

// Triangles and vertices mesh_tree would make (no allocation of the mesh).
struct MeshSize {
    size_t vertices = 0;
    size_t triangles = 0;
};
Result<MeshSize> mesh_size(const TreeModel& model, const MeshOptions& options = {});

} // namespace canopy::plant
