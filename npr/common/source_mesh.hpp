// npr/common/source_mesh: a tree that came as a mesh (io::mesh_to_tree), for
// the painterly styles.
//
// The styles group, light and colour the tree model; when the model was
// inferred from a mesh, drawing the modeller's own triangles instead of
// leaves and branches meshed again from the model keeps the shapes the
// artist made (a spray of leaf cards stays a spray, not one big ovate leaf).
// The mesh and its per-triangle leaf and segment must come from the same
// inference as the model.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/mesh.hpp"

namespace canopy::npr {

struct SourceMesh {
    const raster::Mesh* mesh = nullptr;                     // nullptr: mesh the model as usual
    const std::vector<int32_t>* triangle_leaf = nullptr;    // per triangle: model leaf, -1 = bark
    const std::vector<int32_t>* triangle_segment = nullptr; // per triangle: model segment, -1 = leaf
    bool given() const { return mesh && triangle_leaf; }
};

} // namespace canopy::npr
