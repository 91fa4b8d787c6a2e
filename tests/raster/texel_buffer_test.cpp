// raster::TexelBuffer: copies of a texture share its bytes until one writes,
// so a mesh copied for a style's own ids keeps one set of texture pixels.
#include <catch2/catch.hpp>

#include <vector>

#include "raster/mesh.hpp"

using canopy::raster::Mesh;
using canopy::raster::TexelBuffer;
using canopy::raster::Texture;

TEST_CASE("texel buffer: copies share until written, reads never copy", "[raster][texture]") {
    Texture a;
    a.width = 2;
    a.height = 1;
    a.rgba = std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 7, 8};
    CHECK_FALSE(a.rgba.shared());
    Mesh m;
    m.textures.push_back(a);
    const Mesh copy = m; // as the blob style copies a mesh for its own ids
    CHECK(copy.textures[0].rgba.data() == m.textures[0].rgba.data());
    CHECK(copy.textures[0].rgba.shared());
    CHECK(copy.textures[0].rgba[5] == 6); // a const read: still shared
    CHECK(copy.textures[0].rgba.data() == m.textures[0].rgba.data());

    m.textures[0].rgba.mutable_data()[0] = 9; // a write makes m's bytes its own
    CHECK(m.textures[0].rgba.data() != copy.textures[0].rgba.data());
    CHECK(m.textures[0].rgba[0] == 9);
    CHECK(copy.textures[0].rgba[0] == 1);
    CHECK(copy.textures[0].rgba.data() == a.rgba.data()); // the copy still shares `a`'s bytes
    CHECK(m.textures[0].rgba.size() == 8);

    TexelBuffer b = copy.textures[0].rgba;
    const std::vector<uint8_t> taken = b.take(); // shared: copied out, the source untouched
    CHECK(taken == std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 7, 8});
    CHECK(b.empty());
    CHECK(copy.textures[0].rgba.size() == 8);
    TexelBuffer c{10, 20};
    const uint8_t* before = c.data();
    const std::vector<uint8_t> moved = c.take(); // sole owner: moved out
    CHECK(moved.data() == before);
    CHECK(c.empty());
    TexelBuffer d;
    d.resize(4);
    CHECK(d.size() == 4);
    CHECK(d == TexelBuffer{0, 0, 0, 0});
}
