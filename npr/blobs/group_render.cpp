#include "npr/blobs/group_render.hpp"

#include <algorithm>
#include <cmath>

#include "npr/blobs/source_scene.hpp"
#include "plant/bark_leaf_textures.hpp"

namespace canopy::npr::blobs {

BlobScene group_triangles(BlobScene s);

Result<BlobScene> build_blob_scene(const plant::TreeModel& model, const BlobOptions& options,
                                   SourceMesh source) {
    if (!(options.division_diameter >= 0.0) || !std::isfinite(options.division_diameter))
        return make_error(ErrorKind::InvalidInput,
                          "division diameter: expected a positive number (or 0: relative to the tree), got " +
                              std::to_string(options.division_diameter));
    double division = options.division_diameter;
    if (division == 0.0) division = plant::default_division_diameter(model);
    if (!(division > 0.0)) division = 1.0; // no segments: every leaf is in the one group anyway
    BlobScene s;
    s.grouping = plant::group_leaves(model, division);
    if (options.attach_branches) s.segments = model.segments;
    s.contour_sides = model.contour_sides;
    plant::MeshOptions mo;
    plant::use_grouping(mo, s.grouping, true);
    for (uint32_t seg : s.grouping.structure)
        if (model.segments[seg].generation > options.structure_level) mo.segment_object[seg] = 0;
    mo.leaf_uv =
        options.texture_mapping == TextureMapping::PerFace ? plant::LeafUv::PerFace : plant::LeafUv::PerLeaf;
    mo.texture_size = options.texture_size;
    mo.texture_seed = options.texture_seed;
    if (source.given()) {
        auto mesh = source_tree_mesh(model, source, mo);
        if (!mesh) return mesh.error();
        s.mesh = std::move(*mesh);
        s.leaf_colour = mean_colour(s.mesh, plant::MeshElement::Leaf);
        s.bark_colour = mean_colour(s.mesh, plant::MeshElement::Branch);
        apply_texture_target(s.mesh, s.leaf_colour, s.bark_colour, options.texture_target);
        s = group_triangles(std::move(s));
        // The source's bark: the material of its first structure triangle
        // (of any bark triangle when no structure is drawn).
        const auto& el = s.mesh.triangle_element;
        size_t bark = el.size();
        if (!s.structure_triangles.empty()) bark = s.structure_triangles.front();
        for (size_t t = 0; t < el.size() && bark == el.size(); ++t)
            if (el[t].kind == plant::MeshElement::Branch) bark = t;
        if (bark < el.size()) s.bark_material = s.mesh.mesh.material_of(bark);
        return s;
    }
    auto mesh = plant::mesh_tree(model, mo);
    if (!mesh) return mesh.error();
    s.mesh = std::move(mesh.value());
    auto& mats = s.mesh.mesh.materials;
    auto colour_of = [&](uint16_t m) {
        if (m >= mats.size()) return glm::vec3(0.8f);
        glm::vec3 c = mats[m].diffuse;
        if (mats[m].texture >= 0 && size_t(mats[m].texture) < s.mesh.mesh.textures.size())
            c *= plant::average_colour(s.mesh.mesh.textures[size_t(mats[m].texture)]);
        return c;
    };
    s.leaf_colour = colour_of(plant::kLeafMaterial);
    s.bark_colour = colour_of(plant::kBarkMaterial);
    const bool tex_leaves =
        options.texture_target == TextureTarget::Both || options.texture_target == TextureTarget::LeavesOnly;
    const bool tex_bark = options.texture_target == TextureTarget::Both ||
                          options.texture_target == TextureTarget::BranchesOnly;
    if (!tex_leaves && plant::kLeafMaterial < mats.size()) {
        mats[plant::kLeafMaterial].diffuse = s.leaf_colour;
        mats[plant::kLeafMaterial].texture = -1;
    }
    if (!tex_bark && plant::kBarkMaterial < mats.size()) {
        mats[plant::kBarkMaterial].diffuse = s.bark_colour;
        mats[plant::kBarkMaterial].texture = -1;
    }
    return group_triangles(std::move(s));
}

// Triangles per group, in mesh order, and the structure triangles.
BlobScene group_triangles(BlobScene s) {
    std::vector<std::vector<uint32_t>> per_group(s.grouping.groups.size());
    const auto& el = s.mesh.triangle_element;
    for (size_t t = 0; t < el.size(); ++t) {
        if (el[t].kind == plant::MeshElement::Leaf) {
            const int32_t g = s.grouping.leaf_group[el[t].index];
            if (g >= 0) per_group[size_t(g)].push_back(uint32_t(t));
        } else if (s.grouping.segment_group[el[t].index] < 0 && s.mesh.mesh.object_of(t) != 0) {
            s.structure_triangles.push_back(uint32_t(t));
        }
    }
    for (size_t g = 0; g < per_group.size(); ++g) {
        if (s.grouping.groups[g].leaves.empty() || per_group[g].empty()) continue;
        s.leafy.push_back(uint32_t(g));
        std::vector<uint32_t> v;
        v.reserve(per_group[g].size() * 3);
        for (uint32_t t : per_group[g])
            for (int k = 0; k < 3; ++k) v.push_back(s.mesh.mesh.indices[size_t(t) * 3 + size_t(k)]);
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
        s.vertices.push_back(std::move(v));
        s.triangles.push_back(std::move(per_group[g]));
    }
    return s;
}

namespace {

// One vertex's frame position; false when it is at or behind the eye.
bool project(const glm::vec4& c, int W, int H, double& sx, double& sy) {
    if (!(c.w > 0.0f)) return false;
    sx = (double(c.x) / double(c.w) * 0.5 + 0.5) * double(W);
    sy = (0.5 - double(c.y) / double(c.w) * 0.5) * double(H);
    return true;
}

struct Box {
    double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
    void add(double sx, double sy) {
        x0 = std::min(x0, sx);
        x1 = std::max(x1, sx);
        y0 = std::min(y0, sy);
        y1 = std::max(y1, sy);
    }
};

raster::Rect clamp_box(const Box& b, int pad, int W, int H) {
    if (b.x0 > b.x1) return {0, 0, 0, 0};
    const int ix0 = int(std::clamp(std::floor(b.x0) - pad, 0.0, double(W)));
    const int iy0 = int(std::clamp(std::floor(b.y0) - pad, 0.0, double(H)));
    const int ix1 = int(std::clamp(std::ceil(b.x1) + pad, 0.0, double(W)));
    const int iy1 = int(std::clamp(std::ceil(b.y1) + pad, 0.0, double(H)));
    if (ix1 <= ix0 || iy1 <= iy0) return {0, 0, 0, 0};
    return {ix0, iy0, ix1 - ix0, iy1 - iy0};
}

} // namespace

raster::Rect screen_rect(const raster::ClipMesh& cm, const std::vector<uint32_t>& triangles, int pad) {
    const int W = cm.camera.width, H = cm.camera.height;
    Box b;
    const auto& idx = cm.mesh->indices;
    for (uint32_t t : triangles)
        for (int k = 0; k < 3; ++k) {
            double sx, sy;
            if (!project(cm.clip[idx[size_t(t) * 3 + size_t(k)]], W, H, sx, sy)) return {0, 0, W, H};
            b.add(sx, sy);
        }
    return clamp_box(b, pad, W, H);
}

raster::Rect screen_rect_of_vertices(const raster::ClipMesh& cm, const std::vector<uint32_t>& vertices,
                                     int pad) {
    const int W = cm.camera.width, H = cm.camera.height;
    Box b;
    for (uint32_t v : vertices) {
        double sx, sy;
        if (!project(cm.clip[v], W, H, sx, sy)) return {0, 0, W, H};
        b.add(sx, sy);
    }
    return clamp_box(b, pad, W, H);
}

raster::Rect group_screen_rect(const raster::ClipMesh& cm, const BlobScene& scene, size_t k, int pad) {
    return scene.vertices.size() == scene.triangles.size()
               ? screen_rect_of_vertices(cm, scene.vertices[k], pad)
               : screen_rect(cm, scene.triangles[k], pad);
}

Status group_render(const raster::ClipMesh& cm, const std::vector<uint32_t>& triangles, raster::Rect region,
                    raster::GBuffer& out, raster::ThreadPool& pool, raster::WorkBudget* budget, bool closed,
                    bool barycentrics, raster::DrawScratch* scratch, bool scalar_reference) {
    raster::DrawOptions d;
    d.scratch = scratch;
    d.scalar_reference = scalar_reference;
    d.barycentrics = barycentrics;
    d.cull = closed ? raster::Cull::Back : raster::Cull::None;
    d.budget = budget;
    d.region = region;
    d.triangles = triangles;
    return raster::rasterize(cm, d, out, pool);
}

} // namespace canopy::npr::blobs
