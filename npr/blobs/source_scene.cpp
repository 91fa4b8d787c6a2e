#include "npr/blobs/source_scene.hpp"

#include <cmath>

#include <string>

#include "plant/bark_leaf_textures.hpp"

namespace canopy::npr::blobs {

Result<plant::TreeMesh> source_tree_mesh(const plant::TreeModel& model, SourceMesh source,
                                         const plant::MeshOptions& ids) {
    const raster::Mesh& in = *source.mesh;
    const size_t nt = in.triangle_count();
    const std::vector<int32_t>& tl = *source.triangle_leaf;
    if (tl.size() != nt || (source.triangle_segment && source.triangle_segment->size() != nt))
        return make_error(ErrorKind::InvalidInput, "blobs: the source mesh has " + std::to_string(nt) +
                                                       " triangles but its leaf or segment list does not");
    plant::TreeMesh out;
    out.mesh = in;
    out.mesh.object_ids.assign(nt, 0);
    out.triangle_element.resize(nt);
    for (size_t t = 0; t < nt; ++t) {
        const int32_t leaf = tl[t];
        const int32_t seg = source.triangle_segment ? (*source.triangle_segment)[t] : -1;
        if (leaf >= 0) {
            if (size_t(leaf) >= model.leaves.size() || size_t(leaf) >= ids.leaf_object.size())
                return make_error(ErrorKind::InvalidInput, "blobs: triangle " + std::to_string(t) +
                                                               " names leaf " + std::to_string(leaf) +
                                                               " of " + std::to_string(model.leaves.size()));
            out.triangle_element[t] = {plant::MeshElement::Leaf, uint32_t(leaf)};
            out.mesh.object_ids[t] = ids.leaf_object[size_t(leaf)];
            ++out.leaf_triangles;
        } else if (seg >= 0) {
            if (size_t(seg) >= model.segments.size() || size_t(seg) >= ids.segment_object.size())
                return make_error(ErrorKind::InvalidInput,
                                  "blobs: triangle " + std::to_string(t) + " names segment " +
                                      std::to_string(seg) + " of " + std::to_string(model.segments.size()));
            out.triangle_element[t] = {plant::MeshElement::Branch, uint32_t(seg)};
            out.mesh.object_ids[t] = ids.segment_object[size_t(seg)];
            ++out.branch_triangles;
        } else {
            return make_error(ErrorKind::InvalidInput,
                              "blobs: triangle " + std::to_string(t) + " is neither leaf nor bark");
        }
    }
    return out;
}

glm::vec3 mean_colour(const plant::TreeMesh& tm, plant::MeshElement::Kind kind) {
    const raster::Mesh& m = tm.mesh;
    // Weighted by area: the colour a viewer sees most of (a bush's many-sided
    // berries must not outweigh its leaves).
    glm::dvec3 sum(0.0), plain(0.0);
    double n = 0.0;
    size_t count = 0;
    std::vector<glm::vec3> per_material(m.materials.size());
    std::vector<uint8_t> known(m.materials.size(), 0);
    for (size_t t = 0; t < tm.triangle_element.size(); ++t) {
        if (tm.triangle_element[t].kind != kind) continue;
        const uint16_t id = m.material_of(t);
        glm::vec3 c(0.8f);
        if (id < m.materials.size()) {
            if (!known[id]) {
                const raster::Material& mat = m.materials[id];
                per_material[id] = mat.diffuse;
                if (mat.texture >= 0 && size_t(mat.texture) < m.textures.size())
                    per_material[id] *= plant::average_colour(m.textures[size_t(mat.texture)]);
                known[id] = 1;
            }
            c = per_material[id];
        }
        const uint32_t* ix = &m.indices[t * 3];
        const glm::dvec3 a(m.positions[ix[0]]), b(m.positions[ix[1]]), d(m.positions[ix[2]]);
        const double area = 0.5 * glm::length(glm::cross(b - a, d - a));
        sum += glm::dvec3(c) * area;
        plain += glm::dvec3(c);
        n += area;
        ++count;
    }
    if (count == 0) return glm::vec3(0.8f);
    if (!(n > 0.0) || !std::isfinite(n)) return glm::vec3(plain / double(count)); // no area at all
    return glm::vec3(sum / n);
}

void apply_texture_target(plant::TreeMesh& tm, glm::vec3 leaf_colour, glm::vec3 bark_colour,
                          TextureTarget target) {
    const bool tex_leaves = target == TextureTarget::Both || target == TextureTarget::LeavesOnly;
    const bool tex_bark = target == TextureTarget::Both || target == TextureTarget::BranchesOnly;
    raster::Mesh& m = tm.mesh;
    std::vector<uint8_t> done(m.materials.size(), 0);
    for (size_t t = 0; t < tm.triangle_element.size(); ++t) {
        const uint16_t id = m.material_of(t);
        if (id >= m.materials.size() || done[id]) continue;
        done[id] = 1;
        const bool leaf = tm.triangle_element[t].kind == plant::MeshElement::Leaf;
        raster::Material& mat = m.materials[id];
        if ((leaf ? tex_leaves : tex_bark) || mat.alpha_cutoff > 0.0f) continue;
        mat.diffuse = leaf ? leaf_colour : bark_colour;
        mat.texture = -1;
    }
}

} // namespace canopy::npr::blobs
