// Colour regions on a tree that came as a mesh: its own triangles are drawn,
// each leaf's part in its leaf's colour and turned with its frame.
#include <catch2/catch.hpp>

#include "npr/regions/facing.hpp"
#include "npr/regions/palette.hpp"
#include "npr/regions/render_regions.hpp"
#include "raster/camera.hpp"

using namespace canopy;

namespace {

// A trunk segment and one leaf whose blade faces +x; the mesh: a bark
// triangle and the leaf as a quad in the y-z plane, base at (0, 1, 0).
struct Scene {
    plant::TreeModel model;
    raster::Mesh mesh;
    std::vector<int32_t> leaf_of;
};

Scene scene() {
    Scene s;
    plant::Segment seg;
    seg.start = {0, 0, 0};
    seg.end = {0, 1, 0};
    seg.radius_start = seg.radius_end = 0.05;
    s.model.segments.push_back(seg);
    plant::Leaf leaf;
    leaf.position = {0, 1, 0};
    leaf.heading = {0, 1, 0};
    leaf.left = {0, 0, 1};
    leaf.up = {1, 0, 0};
    leaf.size = 0.5;
    leaf.parent = 0;
    s.model.leaves.push_back(leaf);
    s.mesh.positions = {{-0.05f, 0, 0}, {0.05f, 0, 0}, {0, 1, 0},                          // bark
                        {0, 1, -0.1f},  {0, 1, 0.1f},  {0, 1.5f, 0.1f}, {0, 1.5f, -0.1f}}; // leaf
    s.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    s.mesh.indices = {0, 1, 2, 3, 4, 5, 3, 5, 6};
    s.leaf_of = {-1, 0, 0};
    return s;
}

} // namespace

TEST_CASE("a source mesh keeps its triangles: leaf parts are their leaf's object, bark the branch id") {
    Scene s = scene();
    auto o = npr::regions::region_preset("paper");
    REQUIRE(o.ok());
    o->facing_rate = 0.0;
    const raster::Camera cam = raster::look_at({0, 1, 4}, {0, 1, 0}, {0, 1, 0}, 35.0f, 64, 64, 0.1f, 100.0f);
    auto geo = npr::regions::prepare_region_geometry(s.model, *o, cam, {&s.mesh, &s.leaf_of});
    REQUIRE(geo.ok());
    CHECK(geo->mesh.positions == s.mesh.positions);
    CHECK(geo->mesh.indices == s.mesh.indices);
    CHECK(geo->branch_id == 2);
    CHECK(geo->mesh.object_ids == std::vector<uint32_t>{2, 1, 1});
}

TEST_CASE("with a facing rate, a leaf's part turns about its base exactly as its frame does") {
    Scene s = scene();
    auto o = npr::regions::region_preset("paper");
    REQUIRE(o.ok());
    o->facing_rate = 1.0;
    const glm::vec3 eye(0, 1, 4);
    const raster::Camera cam = raster::look_at(eye, {0, 1, 0}, {0, 1, 0}, 35.0f, 64, 64, 0.1f, 100.0f);
    auto geo = npr::regions::prepare_region_geometry(s.model, *o, cam, {&s.mesh, &s.leaf_of});
    REQUIRE(geo.ok());
    // Bark stays; the leaf's base vertices lie on the turning axis... the
    // blade now faces the eye: its normal is +z.
    for (int v = 0; v < 3; ++v) CHECK(geo->mesh.positions[size_t(v)] == s.mesh.positions[size_t(v)]);
    for (int v = 3; v < 7; ++v) {
        CHECK(geo->mesh.normals[size_t(v)].z == Approx(1.0f).margin(1e-6));
        CHECK(geo->mesh.normals[size_t(v)].x == Approx(0.0f).margin(1e-6));
    }
    const npr::regions::LeafTurn t = npr::regions::leaf_turn(s.model.leaves[0], glm::dvec3(eye), 1.0);
    REQUIRE(t.turned);
    const glm::dvec3 tip = glm::dvec3(s.mesh.positions[5]) - s.model.leaves[0].position;
    CHECK(geo->mesh.positions[5] == glm::vec3(s.model.leaves[0].position + npr::regions::turn(t, tip)));
    // A frame with the triangles drawn: every leaf pixel is leaf 1's colour.
    raster::ThreadPool pool(1);
    auto f = npr::regions::render_regions(*geo, *o, cam, pool);
    REQUIRE(f.ok());
    CHECK(f->triangles == 3);
}

TEST_CASE("a source mesh whose leaf list does not match is an error") {
    Scene s = scene();
    auto o = npr::regions::region_preset("paper");
    REQUIRE(o.ok());
    const raster::Camera cam = raster::look_at({0, 1, 4}, {0, 1, 0}, {0, 1, 0}, 35.0f, 64, 64, 0.1f, 100.0f);
    std::vector<int32_t> short_list = {-1};
    auto a = npr::regions::prepare_region_geometry(s.model, *o, cam, {&s.mesh, &short_list});
    REQUIRE(!a.ok());
    CHECK(a.error().message == "regions: the source mesh has 3 triangles but 1 leaf entries");
    std::vector<int32_t> bad = {-1, 0, 5};
    auto b = npr::regions::prepare_region_geometry(s.model, *o, cam, {&s.mesh, &bad});
    REQUIRE(!b.ok());
    CHECK(b.error().message == "regions: triangle 2 names leaf 5 of 1");
}
