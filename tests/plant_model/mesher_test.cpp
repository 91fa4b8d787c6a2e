#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <tuple>

#include "helpers.hpp"
#include "plant/bark_leaf_textures.hpp"
#include "plant/grouping.hpp"
#include "plant/mesher.hpp"
#include "plant/turtle.hpp"

using namespace canopy;
using namespace canopy::plant;
using canopy::plant::test::modules;

namespace {

TreeModel grow(const std::string& text) {
    auto b = modules(text);
    auto r = interpret(b.string, b.symbols, {});
    REQUIRE(r.ok());
    return std::move(r.value());
}

TreeMesh mesh(const TreeModel& m, const MeshOptions& o) {
    auto r = mesh_tree(m, o);
    REQUIRE(r.ok());
    return std::move(r.value());
}

void check_sane(const raster::Mesh& m) {
    REQUIRE(m.indices.size() % 3 == 0);
    REQUIRE(m.normals.size() == m.positions.size());
    REQUIRE(m.uvs.size() == m.positions.size());
    REQUIRE(m.object_ids.size() == m.triangle_count());
    REQUIRE(m.material_ids.size() == m.triangle_count());
    size_t bad_index = 0, nan = 0;
    for (uint32_t i : m.indices) bad_index += i >= m.positions.size();
    for (size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3& p = m.positions[i];
        const glm::vec3& n = m.normals[i];
        nan += !(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        nan += !(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
        nan += !(std::isfinite(m.uvs[i].x) && std::isfinite(m.uvs[i].y));
    }
    CHECK(bad_index == 0);
    CHECK(nan == 0);
    for (uint16_t mat : m.material_ids) REQUIRE(mat < m.materials.size());
}

uint64_t fnv(const void* data, size_t n, uint64_t h = 1469598103934665603ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

uint64_t mesh_hash(const raster::Mesh& m) {
    uint64_t h = fnv(m.positions.data(), m.positions.size() * sizeof(glm::vec3));
    h = fnv(m.normals.data(), m.normals.size() * sizeof(glm::vec3), h);
    h = fnv(m.uvs.data(), m.uvs.size() * sizeof(glm::vec2), h);
    h = fnv(m.indices.data(), m.indices.size() * 4, h);
    h = fnv(m.object_ids.data(), m.object_ids.size() * 4, h);
    for (const auto& t : m.textures) h = fnv(t.rgba.data(), t.rgba.size(), h);
    return h;
}

} // namespace

TEST_CASE("mesher: exact counts for branches (generalized cylinders with caps)", "[mesher]") {
    MeshOptions o;
    o.sides = 4;
    o.texture_size = 0;
    TreeMesh one = mesh(grow("FF"), o);
    // One axis of 2 segments: 3 rings of 5 + 2 caps of 5 vertices; 2*4*2 + 2*4 triangles.
    CHECK(one.mesh.positions.size() == 25);
    CHECK(one.mesh.triangle_count() == 24);
    CHECK(one.branch_triangles == 24);
    check_sane(one.mesh);
    // A lateral is its own axis: chains [0,2] and [1].
    TreeMesh two = mesh(grow("F[+F]F"), o);
    CHECK(two.mesh.positions.size() == 45);
    CHECK(two.mesh.triangle_count() == 40);
    check_sane(two.mesh);
    o.caps = false;
    TreeMesh open = mesh(grow("F[+F]F"), o);
    CHECK(open.mesh.positions.size() == 25);
    CHECK(open.mesh.triangle_count() == 24);
    auto size = mesh_size(grow("F[+F]F"), o);
    REQUIRE(size.ok());
    CHECK(size->vertices == 25);
    CHECK(size->triangles == 24);
    // The view file's contour sides by default.
    MeshOptions d;
    d.texture_size = 0;
    CHECK(mesh(grow("F"), d).mesh.triangle_count() == 2 * 8 + 2 * 8);
}

TEST_CASE("mesher: joints share one ring, so no cracks", "[mesher]") {
    MeshOptions o;
    o.sides = 6;
    o.caps = false;
    o.texture_size = 0;
    TreeMesh t = mesh(grow("!(0.5)F+(40)F"), o);
    REQUIRE(t.mesh.positions.size() == 3 * 7);
    // Ring 1 is at the joint (0,1,0), radius 0.25, in the bisector plane.
    const glm::dvec3 joint(0, 1, 0);
    const double c = std::cos(20.0 * M_PI / 180.0), s = std::sin(20.0 * M_PI / 180.0);
    const glm::dvec3 bis(-s, c, 0); // halfway between +y and the yawed heading
    for (int j = 0; j < 7; ++j) {
        glm::dvec3 p(t.mesh.positions[7 + j]);
        CHECK(glm::length(p - joint) == Approx(0.25).margin(1e-6));
        CHECK(glm::dot(p - joint, bis) == Approx(0.0).margin(1e-6));
    }
    // Every side triangle faces outward.
    for (size_t tri = 0; tri < t.mesh.triangle_count(); ++tri) {
        glm::vec3 a = t.mesh.positions[t.mesh.indices[tri * 3]],
                  b = t.mesh.positions[t.mesh.indices[tri * 3 + 1]],
                  cc = t.mesh.positions[t.mesh.indices[tri * 3 + 2]];
        glm::vec3 n = glm::cross(b - a, cc - a);
        CHECK(glm::dot(n, glm::vec3(t.mesh.normals[t.mesh.indices[tri * 3]])) > 0.0f);
    }
}

TEST_CASE("mesher: leaves are closed double-sided solids", "[mesher]") {
    MeshOptions o;
    o.texture_size = 0;
    TreeModel m = grow("F~l");
    m.segments.clear(); // leaves only
    m.leaves[0].parent = -1;
    TreeMesh t = mesh(m, o);
    const size_t pts = leaf_outline(LeafShape::Ovate).size();
    REQUIRE(pts == 14);
    CHECK(t.mesh.positions.size() == 4 * pts); // the sheets, then the rim's own vertices
    CHECK(t.mesh.triangle_count() == 4 * pts - 4);
    CHECK(t.leaf_triangles == 4 * pts - 4);
    check_sane(t.mesh);
    // Watertight: every undirected edge (vertices welded by position: the
    // rim has its own) is used by exactly two triangles, once each way.
    std::map<std::tuple<float, float, float>, uint32_t> weld;
    auto at = [&](uint32_t v) {
        const glm::vec3 p = t.mesh.positions[v];
        return weld.emplace(std::make_tuple(p.x, p.y, p.z), uint32_t(weld.size())).first->second;
    };
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t i = 0; i < t.mesh.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k)
            edges[{at(t.mesh.indices[i + k]), at(t.mesh.indices[i + (k + 1) % 3])}] += 1;
    CHECK(weld.size() == 2 * pts);
    for (const auto& [e, count] : edges) {
        CHECK(count == 1);
        CHECK(edges.count({e.second, e.first}) == 1);
    }
    // The rim's normals lean out of the blade: up (front edge) or down (back
    // edge), and away from the blade's middle, never through zero.
    glm::vec3 mid(0.0f);
    for (size_t v = 0; v < pts; ++v) mid += t.mesh.positions[v] / float(pts);
    for (size_t v = 2 * pts; v < 4 * pts; ++v) {
        const glm::vec3 n = t.mesh.normals[v];
        CHECK(glm::length(n) == Approx(1.0f));
        CHECK((v < 3 * pts ? n.z > 0.3f : n.z < -0.3f));
        const glm::vec3 off = t.mesh.positions[v] - mid;
        CHECK(n.x * off.x + n.y * off.y > 0.0f);
    }
    // Front at +thickness/2 along the leaf normal (+z), back at -thickness/2.
    CHECK(t.mesh.positions[0].z == Approx(0.01f));
    CHECK(t.mesh.positions[pts].z == Approx(-0.01f));
    CHECK(t.mesh.normals[0].z == 1.0f);
    CHECK(t.mesh.normals[pts].z == -1.0f);
    // Per-leaf uvs: the base at v = 0, the tip at v = 1, the midrib at u = 0.5.
    CHECK(t.mesh.uvs[0].x == 0.5f);
    CHECK(t.mesh.uvs[0].y == 0.0f);
    CHECK(t.mesh.uvs[7].y == 1.0f);
    // A polygon leaf of 4 points; thickness 0 gives one two-sided sheet.
    TreeModel q = grow("{f+(90)f+(90)f}");
    REQUIRE(q.leaves.size() == 1);
    CHECK(mesh(q, o).mesh.triangle_count() == 12);
    o.leaf_thickness = 0.0;
    TreeMesh sheet = mesh(q, o);
    CHECK(sheet.mesh.positions.size() == 4);
    CHECK(sheet.mesh.triangle_count() == 2);
    CHECK(sheet.mesh.materials[kLeafMaterial].two_sided);
    // Per-face uvs: three own vertices a triangle.
    o.leaf_thickness = 0.02;
    o.leaf_uv = LeafUv::PerFace;
    TreeMesh pf = mesh(q, o);
    CHECK(pf.mesh.positions.size() == 36);
    CHECK(pf.mesh.uvs[2] == glm::vec2(0.5f, 1.0f));
}

TEST_CASE("mesher: closed_leaves only when every leaf is a solid facing outward", "[mesher]") {
    MeshOptions o;
    o.texture_size = 0;
    CHECK(mesh(grow("F~lF~l"), o).closed_leaves);
    // The turtle takes a polygon's normal from its winding (Newell), so a
    // square drawn either way round faces the way its fan turns.
    CHECK(mesh(grow("{f+(90)f+(90)f}"), o).closed_leaves);
    CHECK(mesh(grow("F~l{f-(90)f-(90)f}"), o).closed_leaves);
    // A concave blade whose fan from the base folds back: (0,0) (2,0) (2,2)
    // (1,0.5) (0,2) seen from its normal, the triangle (0,0) (2,2) (1,0.5)
    // turns the other way, so part of the back sheet faces the front.
    TreeModel c = grow("F~l");
    Leaf leaf;
    leaf.shape = LeafShape::Polygon;
    leaf.first_point = 0;
    leaf.point_count = 5;
    leaf.size = 2.0;
    c.polygon_points = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 0.5, 0}, {0, 2, 0}};
    leaf.position = c.polygon_points[0];
    c.leaves.push_back(leaf);
    CHECK_FALSE(mesh(c, o).closed_leaves);
    c.polygon_points[3] = {1, 1.5, 0}; // now a star from the base
    CHECK(mesh(c, o).closed_leaves);
    o.leaf_thickness = 0.0; // one two-sided sheet: both faces are seen
    CHECK_FALSE(mesh(grow("F~lF~l"), o).closed_leaves);
}

TEST_CASE("mesher: object ids from a grouping; thin branches can be left out", "[mesher]") {
    TreeModel m = grow("!(4)F~l[!(1)F[~l]F~l]!(3)F[!(0.5)F~l~l]!(1)F~l");
    Grouping g = group_leaves(m, 2.0);
    MeshOptions o;
    o.sides = 3;
    o.texture_size = 0;
    use_grouping(o, g, true);
    CHECK(o.segment_object == std::vector<uint32_t>{5, 0, 0, 6, 0, 0});
    TreeMesh t = mesh(m, o);
    check_sane(t.mesh);
    std::map<uint32_t, size_t> per_object;
    for (size_t i = 0; i < t.mesh.triangle_count(); ++i) per_object[t.mesh.object_of(i)] += 1;
    // Structure 0 and 3 are one axis each? 3 continues 0 but has another id: two axes of one segment.
    CHECK(per_object[5] == 2 * 3 + 2 * 3);
    CHECK(per_object[6] == 2 * 3 + 2 * 3);
    CHECK(per_object[1] == 52);
    CHECK(per_object[2] == 2 * 52);
    CHECK(per_object[3] == 2 * 52);
    CHECK(per_object[4] == 52);
    CHECK(per_object.size() == 6);
    for (size_t i = 0; i < t.mesh.triangle_count(); ++i) {
        const MeshElement& e = t.triangle_element[i];
        if (e.kind == MeshElement::Leaf)
            CHECK(t.mesh.object_of(i) == g.leaf_id()[e.index]);
        else
            CHECK(t.mesh.object_of(i) == g.segment_id[e.index]);
    }
    // Wrong sizes are errors, not crashes.
    o.leaf_object.pop_back();
    auto bad = mesh_tree(m, o);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().message == "mesher: 5 leaf object ids for 6 leaves");
    MeshOptions s;
    s.sides = 2;
    auto bad2 = mesh_tree(m, s);
    REQUIRE_FALSE(bad2.ok());
    CHECK(bad2.error().message == "mesher: 2 branch sides; expected 3..64");
}

TEST_CASE("mesher and textures are deterministic", "[mesher]") {
    TreeModel m = grow("!(0.3)F[&(30)F~l[+(20)F~n]]/(137)F[&(40)F{f+f+f}]F~r");
    MeshOptions o;
    o.texture_size = 32;
    TreeMesh a = mesh(m, o), b = mesh(m, o);
    check_sane(a.mesh);
    CHECK(mesh_hash(a.mesh) == mesh_hash(b.mesh));
    REQUIRE(a.mesh.textures.size() == 2);
    CHECK(a.mesh.materials[kBarkMaterial].texture == 0);
    CHECK(a.mesh.materials[kLeafMaterial].texture == 1);
    o.texture_seed = 2;
    CHECK(mesh_hash(mesh(m, o).mesh) != mesh_hash(a.mesh));
    auto bark = make_bark_texture(16, 7);
    REQUIRE(bark.ok());
    CHECK(bark->rgba.size() == 16 * 16 * 4);
    glm::vec3 leaf_avg = average_colour(*make_leaf_texture(64, 1));
    CHECK(leaf_avg.g > leaf_avg.r);
    CHECK(leaf_avg.g > leaf_avg.b);
    glm::vec3 bark_avg = average_colour(bark.value());
    CHECK(bark_avg.r > bark_avg.b);
    auto too_big = make_bark_texture(100000, 1);
    REQUIRE_FALSE(too_big.ok());
    CHECK(too_big.error().message == "texture size 100000 is outside 4..4096");
}
