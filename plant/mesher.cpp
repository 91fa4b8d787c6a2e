#include "plant/mesher.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "plant/bark_leaf_textures.hpp"
#include "plant/leaf_shapes.hpp"
#include "plant/limits.hpp"
#include "raster/dmath.hpp"

namespace canopy::plant {

namespace {

// Elements beyond the turtle's bounds (huge widths, sizes or imported
// coordinates) are left out: in float they would become infinities.
bool within(const glm::dvec3& v) {
    return std::abs(v.x) <= limits::kMaxCoordinate && std::abs(v.y) <= limits::kMaxCoordinate &&
           std::abs(v.z) <= limits::kMaxCoordinate;
}

// A frame vector that is finite and not far from unit length.
bool unit_ish(const glm::dvec3& v) {
    double l = glm::length(v);
    return l > 0.5 && l < 2.0;
}

// The lists live in a MeshScratch (cleared here), so a kept scratch keeps them.
struct Plan {
    int sides = 8;
    std::vector<uint32_t>& chain_segments; // all chains, concatenated
    std::vector<uint32_t>& chain_begin;    // chain c = chain_segments[chain_begin[c] .. chain_begin[c+1])
    std::vector<uint32_t>& leaves;         // leaves to mesh
    size_t vertices = 0, triangles = 0;
    explicit Plan(MeshScratch& s)
        : chain_segments(s.chain_segments), chain_begin(s.chain_begin), leaves(s.leaves) {
        chain_segments.clear();
        chain_begin.clear();
        leaves.clear();
    }
};

uint32_t segment_object(const MeshOptions& o, size_t i) {
    return o.segment_object.empty() ? 1u : o.segment_object[i];
}
uint32_t leaf_object(const MeshOptions& o, size_t i) {
    return o.leaf_object.empty() ? 2u : o.leaf_object[i];
}

size_t outline_size(const Leaf& l) {
    if (l.shape == LeafShape::Polygon) return l.point_count;
    return leaf_outline(l.shape).size();
}

Status plan(const TreeModel& m, const MeshOptions& o, Plan& p, MeshScratch& sc) {
    p.sides = o.sides > 0 ? o.sides : m.contour_sides;
    if (p.sides < limits::kMinContourSides || p.sides > limits::kMaxContourSides)
        return make_error(ErrorKind::InvalidInput, "mesher: " + std::to_string(p.sides) +
                                                       " branch sides; expected " +
                                                       std::to_string(limits::kMinContourSides) + ".." +
                                                       std::to_string(limits::kMaxContourSides));
    if (!o.segment_object.empty() && o.segment_object.size() != m.segments.size())
        return make_error(ErrorKind::InvalidInput, "mesher: " + std::to_string(o.segment_object.size()) +
                                                       " segment object ids for " +
                                                       std::to_string(m.segments.size()) + " segments");
    if (!o.leaf_object.empty() && o.leaf_object.size() != m.leaves.size())
        return make_error(ErrorKind::InvalidInput, "mesher: " + std::to_string(o.leaf_object.size()) +
                                                       " leaf object ids for " +
                                                       std::to_string(m.leaves.size()) + " leaves");
    if (!(o.leaf_thickness >= 0.0 && o.leaf_thickness <= 1.0))
        return make_error(ErrorKind::InvalidInput,
                          "mesher: leaf thickness must be in 0..1 (a fraction of each leaf's size)");
    const auto& segs = m.segments;
    std::vector<uint8_t>& use = sc.use;
    use.assign(segs.size(), 0);
    for (size_t i = 0; i < segs.size(); ++i) {
        const Segment& s = segs[i];
        use[i] = segment_object(o, i) != 0 && within(s.start) && within(s.end) &&
                 (s.radius_start > 0.0 || s.radius_end > 0.0) && s.radius_start >= 0.0 &&
                 s.radius_end >= 0.0 && s.radius_start <= limits::kMaxCoordinate &&
                 s.radius_end <= limits::kMaxCoordinate && s.length() > 0.0;
    }
    std::vector<int32_t>& cont = sc.cont;
    axis_continuations(m, cont);
    std::vector<uint8_t>& has_prev = sc.has_prev;
    has_prev.assign(segs.size(), 0);
    for (size_t i = 0; i < segs.size(); ++i) {
        int32_t c = cont[i];
        if (c < 0 || !use[i] || !use[c] || segment_object(o, i) != segment_object(o, c))
            cont[i] = -1;
        else
            has_prev[c] = 1;
    }
    const size_t n = static_cast<size_t>(p.sides);
    for (size_t i = 0; i < segs.size(); ++i) {
        if (!use[i] || has_prev[i]) continue;
        p.chain_begin.push_back(static_cast<uint32_t>(p.chain_segments.size()));
        size_t k = 0;
        for (int32_t s = static_cast<int32_t>(i); s >= 0; s = cont[s], ++k)
            p.chain_segments.push_back(static_cast<uint32_t>(s));
        p.vertices += (k + 1) * (n + 1) + (o.caps ? 2 * (n + 1) : 0);
        p.triangles += 2 * n * k + (o.caps ? 2 * n : 0);
    }
    p.chain_begin.push_back(static_cast<uint32_t>(p.chain_segments.size()));
    for (size_t i = 0; i < m.leaves.size(); ++i) {
        const Leaf& l = m.leaves[i];
        if (leaf_object(o, i) == 0 || !within(l.position) || !(l.size > 0.0) ||
            !(l.size <= limits::kMaxCoordinate) || !unit_ish(l.heading) || !unit_ish(l.left) ||
            !unit_ish(l.up))
            continue;
        if (l.shape == LeafShape::Polygon) {
            if (static_cast<size_t>(l.first_point) + l.point_count > m.polygon_points.size())
                return make_error(ErrorKind::InvalidInput, "mesher: leaf " + std::to_string(i) +
                                                               " outline lies outside the polygon points");
            bool inside = true;
            for (uint32_t k = 0; k < l.point_count && inside; ++k)
                inside = within(m.polygon_points[l.first_point + k]);
            if (!inside) continue;
        }
        size_t pts = outline_size(l);
        if (pts < 3) continue;
        p.leaves.push_back(static_cast<uint32_t>(i));
        size_t tris = o.leaf_thickness > 0.0 ? 4 * pts - 4 : pts - 2;
        p.triangles += tris;
        p.vertices += o.leaf_uv == LeafUv::PerFace ? 3 * tris : (o.leaf_thickness > 0.0 ? 4 * pts : pts);
    }
    if (p.triangles > limits::kMaxMeshTriangles)
        return make_error(ErrorKind::LimitExceeded,
                          "mesher: the tree would need " + std::to_string(p.triangles) +
                              " triangles; the limit is " + std::to_string(limits::kMaxMeshTriangles));
    return {};
}

glm::dvec3 perpendicular(const glm::dvec3& t, const glm::dvec3& hint) {
    glm::dvec3 r = hint - t * glm::dot(hint, t);
    double l = glm::length(r);
    if (l > 1e-6 && std::isfinite(l)) return r / l;
    glm::dvec3 a = std::abs(t.x) < 0.6 ? glm::dvec3(1, 0, 0)
                                       : (std::abs(t.y) < 0.6 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
    r = a - t * glm::dot(a, t);
    return r / glm::length(r);
}

struct Emitter {
    raster::Mesh& mesh;
    std::vector<MeshElement>& elements;
    uint32_t vertex(const glm::dvec3& p, const glm::dvec3& nrm, double u, double v) {
        mesh.positions.emplace_back(glm::vec3(p));
        mesh.normals.emplace_back(glm::vec3(nrm));
        mesh.uvs.emplace_back(static_cast<float>(u), static_cast<float>(v));
        return static_cast<uint32_t>(mesh.positions.size() - 1);
    }
    void tri(uint32_t a, uint32_t b, uint32_t c, uint32_t object, uint16_t material, MeshElement e) {
        mesh.indices.push_back(a);
        mesh.indices.push_back(b);
        mesh.indices.push_back(c);
        mesh.object_ids.push_back(object);
        mesh.material_ids.push_back(material);
        elements.push_back(e);
    }
};

void mesh_chain(const TreeModel& m, const MeshOptions& o, const uint32_t* chain, size_t k, int sides,
                const std::vector<double>& cs, const std::vector<double>& sn, Emitter& em,
                std::vector<glm::dvec3>& dirs) {
    const auto& segs = m.segments;
    const size_t n = static_cast<size_t>(sides);
    const uint32_t object = segment_object(o, chain[0]);
    dirs.resize(k);
    for (size_t i = 0; i < k; ++i) dirs[i] = glm::normalize(segs[chain[i]].end - segs[chain[i]].start);
    glm::dvec3 ref = perpendicular(dirs[0], segs[chain[0]].left);
    const double r0 = segs[chain[0]].radius_start;
    const double circumference = 2.0 * dmath::kPi * std::max(r0, 1e-12);
    uint32_t ring = 0;
    glm::dvec3 t_first{}, t_last{}, ref_first{}, ref_last{};
    double along = 0.0;
    for (size_t i = 0; i <= k; ++i) {
        glm::dvec3 t;
        glm::dvec3 pos;
        double r;
        if (i == 0) {
            t = dirs[0];
            pos = segs[chain[0]].start;
            r = r0;
        } else {
            const Segment& s = segs[chain[i - 1]];
            pos = s.end;
            r = s.radius_end;
            along += s.length();
            glm::dvec3 sum = i < k ? dirs[i - 1] + dirs[i] : dirs[i - 1];
            double l = glm::length(sum);
            t = l > 1e-9 ? sum / l : dirs[i - 1];
            ref = perpendicular(t, ref);
        }
        glm::dvec3 b = glm::cross(t, ref);
        uint32_t first = 0;
        for (size_t j = 0; j <= n; ++j) {
            size_t jj = j % n;
            glm::dvec3 radial = ref * cs[jj] + b * sn[jj];
            uint32_t v = em.vertex(pos + radial * r, radial, static_cast<double>(j) / static_cast<double>(n),
                                   along / circumference);
            if (j == 0) first = v;
        }
        if (i == 0) {
            t_first = t;
            ref_first = ref;
        } else {
            MeshElement e{MeshElement::Branch, chain[i - 1]};
            for (size_t j = 0; j < n; ++j) {
                uint32_t a = ring + static_cast<uint32_t>(j), bb = a + 1;
                uint32_t c = first + static_cast<uint32_t>(j) + 1, d = first + static_cast<uint32_t>(j);
                em.tri(a, bb, c, object, kBarkMaterial, e);
                em.tri(a, c, d, object, kBarkMaterial, e);
            }
        }
        ring = first;
        t_last = t;
        ref_last = ref;
    }
    if (!o.caps) return;
    // Start cap (normal -t) then end cap (+t), each n ring points and a centre.
    for (int end = 0; end < 2; ++end) {
        const Segment& s = segs[chain[end ? k - 1 : 0]];
        glm::dvec3 t = end ? t_last : t_first;
        glm::dvec3 rf = end ? ref_last : ref_first;
        glm::dvec3 b = glm::cross(t, rf);
        glm::dvec3 pos = end ? s.end : s.start;
        double r = end ? s.radius_end : s.radius_start;
        glm::dvec3 nrm = end ? t : -t;
        uint32_t centre = em.vertex(pos, nrm, 0.5, 0.5);
        for (size_t j = 0; j < n; ++j) {
            glm::dvec3 radial = rf * cs[j] + b * sn[j];
            em.vertex(pos + radial * r, nrm, 0.5 + 0.5 * cs[j], 0.5 + 0.5 * sn[j]);
        }
        MeshElement e{MeshElement::Branch, chain[end ? k - 1 : 0]};
        for (size_t j = 0; j < n; ++j) {
            uint32_t a = centre + 1 + static_cast<uint32_t>(j);
            uint32_t bb = centre + 1 + static_cast<uint32_t>((j + 1) % n);
            if (end)
                em.tri(centre, a, bb, object, kBarkMaterial, e);
            else
                em.tri(centre, bb, a, object, kBarkMaterial, e);
        }
    }
}

// Returns whether the blade's fan turns the way its normal points (every
// triangle from the base has a non-negative area seen from the front): then
// a solid leaf is closed with its faces outward (TreeMesh::closed_leaves).
bool mesh_leaf(const TreeModel& m, const MeshOptions& o, uint32_t li, Emitter& em, MeshScratch& sc) {
    std::vector<glm::dvec3>& pts = sc.points;
    const Leaf& l = m.leaves[li];
    pts.clear();
    if (l.shape == LeafShape::Polygon) {
        pts.assign(m.polygon_points.begin() + l.first_point,
                   m.polygon_points.begin() + l.first_point + l.point_count);
    } else {
        for (const glm::dvec2& q : leaf_outline(l.shape))
            pts.push_back(l.position + (l.heading * q.x + l.left * q.y) * l.size);
    }
    const size_t mcount = pts.size();
    glm::dvec3 nrm = l.up;
    double nl = glm::length(nrm);
    nrm = nl > 0.0 && std::isfinite(nl) ? nrm / nl : glm::dvec3(0, 0, 1);
    // Per-leaf uvs from the leaf frame: u across (left to right seen from the front), v base to tip.
    double xmin = 0, xmax = 0, ymax = 0;
    std::vector<glm::dvec2>& local = sc.local;
    local.resize(mcount);
    for (size_t i = 0; i < mcount; ++i) {
        glm::dvec3 d = pts[i] - l.position;
        local[i] = {glm::dot(d, l.heading), glm::dot(d, l.left)};
        xmin = i ? std::min(xmin, local[i].x) : local[i].x;
        xmax = i ? std::max(xmax, local[i].x) : local[i].x;
        ymax = std::max(ymax, std::abs(local[i].y));
    }
    auto uv = [&](size_t i) {
        double u = ymax > 0 ? 0.5 - local[i].y / (2.0 * ymax) : 0.5;
        double v = xmax > xmin ? (local[i].x - xmin) / (xmax - xmin) : 0.5;
        return glm::dvec2(u, v);
    };
    const uint32_t object = leaf_object(o, li);
    const MeshElement e{MeshElement::Leaf, li};
    const double half = 0.5 * o.leaf_thickness * l.size;
    const bool solid = o.leaf_thickness > 0.0;
    // Triangles over a virtual vertex list: 0..m-1 front, m..2m-1 back, then
    // the rim (side walls) apart: 2m..3m-1 front edge, 3m..4m-1 back edge.
    // The rim's normals lean out of the blade (the sheet's normal plus the
    // outline's outward direction), so the narrow wall shades as a rounded
    // edge; sharing the sheets' vertices, its normals would run from +n to
    // -n across it, through zero: a dotted dark line round every leaf.
    std::vector<glm::dvec3>& rim_out = sc.rim_out;
    rim_out.assign(mcount, glm::dvec3(0.0));
    for (size_t i = 0; i < mcount; ++i) {
        const glm::dvec3 e1 = pts[i] - pts[(i + mcount - 1) % mcount], e2 = pts[(i + 1) % mcount] - pts[i];
        const glm::dvec3 out = glm::cross(e1, nrm) + glm::cross(e2, nrm);
        const double ol = glm::length(out);
        rim_out[i] = ol > 0.0 && std::isfinite(ol) ? out / ol : glm::dvec3(0.0);
    }
    auto position = [&](size_t v) {
        const size_t i = v % mcount;
        const bool front = (v / mcount) % 2 == 0;
        return front ? pts[i] + nrm * half : pts[i] - nrm * half;
    };
    auto normal = [&](size_t v) {
        const size_t i = v % mcount;
        const glm::dvec3 sheet = (v / mcount) % 2 == 0 ? nrm : -nrm;
        if (v < 2 * mcount) return sheet;
        const glm::dvec3 r = sheet + rim_out[i];
        const double rl = glm::length(r);
        return rl > 0.0 ? r / rl : sheet;
    };
    std::vector<uint32_t>& tris = sc.tris;
    tris.clear();
    bool outward = true;
    for (size_t i = 1; i + 1 < mcount; ++i) {
        tris.insert(tris.end(), {0u, static_cast<uint32_t>(i), static_cast<uint32_t>(i + 1)});
        outward = outward && glm::dot(glm::cross(pts[i] - pts[0], pts[i + 1] - pts[0]), nrm) >= 0.0;
    }
    if (solid) {
        const uint32_t mm = static_cast<uint32_t>(mcount);
        for (size_t i = 1; i + 1 < mcount; ++i)
            tris.insert(tris.end(), {mm, mm + static_cast<uint32_t>(i + 1), mm + static_cast<uint32_t>(i)});
        for (uint32_t i = 0; i < mm; ++i) {
            uint32_t j = (i + 1) % mm;
            tris.insert(tris.end(), {2 * mm + i, 3 * mm + i, 3 * mm + j});
            tris.insert(tris.end(), {2 * mm + i, 3 * mm + j, 2 * mm + j});
        }
    }
    if (o.leaf_uv == LeafUv::PerLeaf) {
        uint32_t base = 0;
        size_t vcount = solid ? 4 * mcount : mcount;
        for (size_t v = 0; v < vcount; ++v) {
            glm::dvec2 t = uv(v % mcount);
            uint32_t id = em.vertex(position(v), normal(v), t.x, t.y);
            if (v == 0) base = id;
        }
        for (size_t i = 0; i < tris.size(); i += 3)
            em.tri(base + tris[i], base + tris[i + 1], base + tris[i + 2], object, kLeafMaterial, e);
    } else {
        static const double kUv[3][2] = {{0.0, 0.0}, {1.0, 0.0}, {0.5, 1.0}};
        for (size_t i = 0; i < tris.size(); i += 3) {
            glm::dvec3 a = position(tris[i]), b = position(tris[i + 1]), c = position(tris[i + 2]);
            glm::dvec3 fn = glm::cross(b - a, c - a);
            double fl = glm::length(fn);
            fn = fl > 0.0 ? fn / fl : normal(tris[i]);
            uint32_t v0 = em.vertex(a, fn, kUv[0][0], kUv[0][1]);
            uint32_t v1 = em.vertex(b, fn, kUv[1][0], kUv[1][1]);
            uint32_t v2 = em.vertex(c, fn, kUv[2][0], kUv[2][1]);
            em.tri(v0, v1, v2, object, kLeafMaterial, e);
        }
    }
    return outward;
}

} // namespace

Result<MeshSize> mesh_size(const TreeModel& model, const MeshOptions& options) {
    MeshScratch scratch;
    Plan p(scratch);
    if (Status s = plan(model, options, p, scratch); !s) return s.error();
    return MeshSize{p.vertices, p.triangles};
}

Result<TreeMesh> mesh_tree(const TreeModel& model, const MeshOptions& options) {
    TreeMesh out;
    MeshScratch scratch;
    if (Status s = mesh_tree_into(model, options, out, scratch); !s) return s.error();
    return out;
}

Status mesh_tree_into(const TreeModel& model, const MeshOptions& options, TreeMesh& out,
                      MeshScratch& scratch) {
    Plan p(scratch);
    if (Status s = plan(model, options, p, scratch); !s) return s;
    raster::Mesh& mesh = out.mesh;
    mesh.positions.clear();
    mesh.normals.clear();
    mesh.uvs.clear();
    mesh.indices.clear();
    mesh.object_ids.clear();
    mesh.material_ids.clear();
    mesh.materials.clear();
    mesh.textures.clear();
    out.triangle_element.clear();
    mesh.positions.reserve(p.vertices);
    mesh.normals.reserve(p.vertices);
    mesh.uvs.reserve(p.vertices);
    mesh.indices.reserve(p.triangles * 3);
    mesh.object_ids.reserve(p.triangles);
    mesh.material_ids.reserve(p.triangles);
    out.triangle_element.reserve(p.triangles);

    std::vector<double>&cs = scratch.cs, &sn = scratch.sn;
    cs.resize(size_t(p.sides));
    sn.resize(size_t(p.sides));
    for (int j = 0; j < p.sides; ++j) dmath::sincos(2.0 * dmath::kPi * j / p.sides, &sn[j], &cs[j]);
    Emitter em{mesh, out.triangle_element};
    for (size_t c = 0; c + 1 < p.chain_begin.size(); ++c)
        mesh_chain(model, options, p.chain_segments.data() + p.chain_begin[c],
                   p.chain_begin[c + 1] - p.chain_begin[c], p.sides, cs, sn, em, scratch.dirs);
    out.branch_triangles = mesh.triangle_count();
    bool outward = true;
    for (uint32_t li : p.leaves) outward = mesh_leaf(model, options, li, em, scratch) && outward;
    out.closed_leaves = options.leaf_thickness > 0.0 && outward;
    out.leaf_triangles = mesh.triangle_count() - out.branch_triangles;

    raster::Material bark, leaf;
    bark.diffuse = {0.45f, 0.34f, 0.25f};
    bark.shininess = 8.0f;
    leaf.diffuse = {0.30f, 0.55f, 0.22f};
    leaf.specular = {0.08f, 0.08f, 0.08f};
    leaf.shininess = 24.0f;
    leaf.two_sided = !(options.leaf_thickness > 0.0);
    if (options.texture_size > 0) {
        auto bt = make_bark_texture(options.texture_size, options.texture_seed);
        if (!bt) return bt.error();
        auto lt = make_leaf_texture(options.texture_size, options.texture_seed);
        if (!lt) return lt.error();
        mesh.textures.push_back(std::move(bt.value()));
        mesh.textures.push_back(std::move(lt.value()));
        bark.diffuse = leaf.diffuse = {1.0f, 1.0f, 1.0f};
        bark.texture = 0;
        leaf.texture = 1;
    }
    mesh.materials.push_back(bark);
    mesh.materials.push_back(leaf);
    return {};
}

void use_grouping(MeshOptions& options, const Grouping& grouping, bool omit_thin_branches) {
    options.segment_object = grouping.segment_id;
    if (omit_thin_branches)
        for (size_t i = 0; i < grouping.segment_group.size(); ++i)
            if (grouping.segment_group[i] >= 0) options.segment_object[i] = 0;
    options.leaf_object = grouping.leaf_id();
}

} // namespace canopy::plant
