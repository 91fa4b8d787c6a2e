// The blob wash's "average leaf colour" from a mesh: by area, and by alpha
// inside a texture (docs/colour.md).
#include <catch2/catch.hpp>

#include "npr/blobs/source_scene.hpp"
#include "plant/bark_leaf_textures.hpp"

using namespace canopy;

TEST_CASE("the wash colour is the leaves' mean by area; a texture's by alpha", "[blobs][colour]") {
    plant::TreeMesh tm;
    raster::Mesh& m = tm.mesh;
    raster::Material green, red;
    green.diffuse = {0.2f, 0.6f, 0.2f};
    red.diffuse = {0.8f, 0.1f, 0.1f};
    m.materials = {green, red};
    // One green triangle of area 8, then ten red ones of area 0.08 in all
    // (berries: many small faces).
    m.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
    m.indices = {0, 1, 2};
    m.material_ids = {0};
    for (int k = 0; k < 10; ++k) {
        const uint32_t b = uint32_t(m.positions.size());
        m.positions.insert(m.positions.end(), {{5, 0, float(k)}, {5.4f, 0, float(k)}, {5, 0.04f, float(k)}});
        m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
        m.material_ids.push_back(1);
    }
    m.object_ids.assign(11, 1);
    tm.triangle_element.assign(11, plant::MeshElement{plant::MeshElement::Leaf, 0});
    const glm::vec3 c = npr::blobs::mean_colour(tm, plant::MeshElement::Leaf);
    // (0.2 * 8 + 0.8 * 0.08) / 8.08 = 0.20594..., not the count's 0.745.
    CHECK(c.r == Approx((0.2 * 8.0 + 0.8 * 0.08) / 8.08).epsilon(1e-5));
    CHECK(c.g == Approx((0.6 * 8.0 + 0.1 * 0.08) / 8.08).epsilon(1e-5));
    // No bark triangles: grey.
    CHECK(npr::blobs::mean_colour(tm, plant::MeshElement::Branch) == glm::vec3(0.8f));

    // A leaf card: half its texels transparent black. The mean is the leaf's.
    raster::Texture t;
    t.width = 2;
    t.height = 1;
    t.rgba = {40, 200, 60, 255, 0, 0, 0, 0};
    const glm::vec3 a = plant::average_colour(t);
    CHECK(a == glm::vec3(float(40.0 / 255.0), float(200.0 / 255.0), float(60.0 / 255.0)));
    // Opaque: exactly the plain mean.
    t.rgba = {40, 200, 60, 255, 0, 100, 0, 255};
    CHECK(plant::average_colour(t).g == float(300.0 / 510.0));
}
