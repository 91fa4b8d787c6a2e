// [blobs] scene-file keys into BlobOptions; unknown keys and wrong types.
#include <catch2/catch.hpp>

#include "io/style_blobs_toml.hpp"
#include "npr/blobs/render_blobs.hpp"

using namespace canopy;

namespace {
Status read(const char* text, npr::blobs::BlobOptions& o) {
    toml::table root = toml::parse(std::string_view(text), std::string_view("scene.toml"));
    return io::read_blob_options(*root["blobs"].as_table(), o);
}
} // namespace

TEST_CASE("[blobs] keys set every option", "[blobs][toml]") {
    npr::blobs::BlobOptions o;
    Status s = read(R"([blobs]
control_points = 30
shrink_step = 0.25
blend_light = [-1, -1, 0.5]
blend_diffuse = 0.6
outline_color = "#ff8000"
outline_direction = [1, 0]
outline_wide_width = 5
silhouettes = true
silhouette_tone = 0.5
texture = "leaves"
texture_mapping = "face"
structure_level = 2
attach_branches = false
division_diameter = 0.2
scene_ambient = 0.4
)",
                    o);
    REQUIRE(s.ok());
    CHECK(o.control_points == 30);
    CHECK(o.shrink_step == 0.25f);
    CHECK(o.blend_light.direction == glm::vec3(-1, -1, 0.5f));
    CHECK(o.blend_light.diffuse == 0.6f);
    CHECK(o.outline_color == glm::vec3(1.0f, 128.0f / 255.0f, 0.0f));
    CHECK(o.outline_direction == glm::vec2(1, 0));
    CHECK(o.outline_wide_width == 5.0f);
    CHECK(o.silhouettes);
    CHECK(o.silhouette_tone == 0.5f);
    CHECK(o.texture_target == npr::blobs::TextureTarget::LeavesOnly);
    CHECK(o.texture_mapping == npr::blobs::TextureMapping::PerFace);
    CHECK(o.structure_level == 2);
    CHECK(!o.attach_branches);
    CHECK(o.division_diameter == 0.2);
    CHECK(o.scene_lights.ambient == glm::vec3(0.4f));
}

TEST_CASE("[blobs] errors name the key and its line", "[blobs][toml]") {
    npr::blobs::BlobOptions o;
    Status s = read("[blobs]\ncontrol_points = 20\ncontrol_pionts = 3\n", o);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().to_string() == "scene.toml:3:1: blobs: unknown key 'control_pionts'");
    s = read("[blobs]\n\nshrink_step = \"fast\"\n", o);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().to_string() == "scene.toml:3:15: blobs.shrink_step: expected a number");
    s = read("[blobs]\nblend_light = [1, 2]\n", o);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().to_string() == "scene.toml:2:15: blobs.blend_light: expected an array of 3 numbers");
    s = read("[blobs]\ncontrol_points = 2.5\n", o);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().to_string() == "scene.toml:2:18: blobs.control_points: expected an integer");
    s = read("[blobs]\nattach_branches = 1\n", o);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().message == "blobs.attach_branches: expected true or false");
    s = read("[blobs]\ntexture = \"bark\"\n", o);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().message ==
          "blobs.texture: expected \"both\", \"leaves\", \"branches\" or \"none\", got \"bark\"");
}

TEST_CASE("blob options out of range are refused by name", "[blobs][options]") {
    npr::blobs::BlobOptions o;
    o.control_points = 2;
    Status s = npr::blobs::validate_blob_options(o);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().message == "control points: expected 3 to 512, got 2");
    o = {};
    o.shrink_step = 1.0f;
    CHECK(npr::blobs::validate_blob_options(o).error().message ==
          "shrink step: expected a number in (0, 1), got 1.000000");
    o = {};
    o.division_diameter = -0.5;
    raster::ThreadPool pool(1);
    auto f = npr::blobs::render_blobs(plant::TreeModel{}, o, raster::Camera{}, pool);
    REQUIRE_FALSE(f.ok());
    CHECK(f.error().message ==
          "division diameter: expected a positive number (or 0: relative to the tree), got -0.500000");
}

TEST_CASE("a tree with no leaves renders its structure alone", "[blobs][options]") {
    plant::TreeModel m;
    plant::Segment s;
    s.end = {0, 1, 0};
    s.radius_start = s.radius_end = 0.1;
    m.segments.push_back(s);
    const raster::Camera cam =
        raster::frame_bounds({-0.5f, 0, -0.5f}, {0.5f, 1, 0.5f}, {0, 0, -1}, {0, 1, 0}, 35.0f, 64, 64);
    raster::ThreadPool pool(1);
    auto f = npr::blobs::render_blobs(m, {}, cam, pool);
    REQUIRE(f.ok());
    CHECK(f->blobs.empty());
    CHECK(f->image.at(32, 32)[0] != 255); // the trunk is drawn in the middle
    CHECK(f->image.at(2, 2)[0] == 255);   // white background
}
