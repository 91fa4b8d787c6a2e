// scene::render, the library's one call per frame: the very pixels of
// `canopy render` for the same settings in every style and tree source, a
// loaded scene drawn again gives the same bytes, and bad scenes are refused
// with messages that name the field.
#include <catch2/catch.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/image_io.hpp"
#include "npr/regions/palette.hpp"
#include "scene/render.hpp"
#include "support/cli_run.hpp"

using namespace canopy;
using canopy::test::run_canopy;
using canopy::test::TmpDir;

namespace {

// `canopy render ARGS` read back as pixels.
raster::ImageRGBA8 cli_pixels(const std::string& args, const TmpDir& dir) {
    const std::string out = dir.path + "/cli.png";
    std::string err;
    REQUIRE(run_canopy("render " + args + " -o " + out, &err) == 0);
    auto img = io::read_image(out);
    REQUIRE(img);
    return *img;
}

raster::ImageRGBA8 library_pixels(const scene::Scene& s) {
    scene::RenderOptions o;
    o.threads = 2;
    auto img = scene::render(s, o);
    INFO((img ? std::string() : img.error().to_string()));
    REQUIRE(img);
    return *img;
}

void require_same(const raster::ImageRGBA8& a, const raster::ImageRGBA8& b) {
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    CHECK(a.pixels == b.pixels);
}

} // namespace

TEST_CASE("scene::render gives canopy render's pixels in every style and source", "[scene]") {
    TmpDir dir("scene-render");
    const std::string mesh = std::string(CANOPY_TEST_DATA) + "/obj/meshes/quaternius-trees/OBJ/Birch_3.obj";
    const std::string textures = std::string(CANOPY_TEST_DATA) + "/meshes/quaternius-trees/Textures";
    scene::Scene s;
    s.width = 112;
    s.height = 96;
    SECTION("photo, the default tree, from the side") {
        s.camera.azimuth = 40.0;
        s.photo.leaf_thickness = 0.0;
        require_same(library_pixels(s), cli_pixels("--size 112x96 --azimuth 40 --leaf-thickness 0", dir));
    }
    SECTION("blobs, the bush, 12 control points on a dark page") {
        s.tree.preset = "bush";
        s.style = scene::Style::Blobs;
        s.blobs.options.control_points = 12;
        s.background = glm::vec4(0x20 / 255.0f, 0x30 / 255.0f, 0x40 / 255.0f, 1.0f);
        require_same(
            library_pixels(s),
            cli_pixels("--preset bush --style blobs --control-points 12 --background 203040 --size 112x96",
                       dir));
    }
    SECTION("regions, the paper's palette, an L-system file") {
        s.tree.file = std::string(CANOPY_TEST_DATA) + "/lsystems/abop/fig1.25-bush.l";
        s.style = scene::Style::Regions;
        s.regions.options = *npr::regions::region_preset("paper");
        s.camera.fov = 50.0;
        require_same(library_pixels(s),
                     cli_pixels("--lsystem " + s.tree.file +
                                    " --style regions --regions-preset paper --fov 50 --size 112x96",
                                dir));
    }
    SECTION("blobs and regions of a mesh with its textures") {
        s.mesh.file = mesh;
        s.mesh.texture_dirs = {textures};
        for (scene::Style style : {scene::Style::Blobs, scene::Style::Regions}) {
            s.style = style;
            require_same(library_pixels(s), cli_pixels(mesh + " --textures-dir " + textures + " --style " +
                                                           scene::style_name(style) + " --size 112x96",
                                                       dir));
        }
    }
}

TEST_CASE("a loaded scene draws the same bytes again, with any pool", "[scene]") {
    scene::Scene s;
    s.width = s.height = 80;
    s.style = scene::Style::Blobs;
    auto loaded = scene::load_scene(s);
    REQUIRE(loaded);
    raster::ThreadPool one(1), two(2);
    scene::RenderOptions a, b;
    a.pool = &one;
    b.pool = &two;
    auto first = scene::render(s, **loaded, a);
    auto second = scene::render(s, **loaded, b);
    REQUIRE(first);
    REQUIRE(second);
    CHECK(first->pixels == second->pixels);
    CHECK(first->pixels == library_pixels(s).pixels);
    // Another style from the same load.
    s.style = scene::Style::Regions;
    auto regions = scene::render(s, **loaded, a);
    REQUIRE(regions);
    CHECK(regions->pixels != first->pixels);
    // Framed for 80x80: another size is refused, not stretched.
    s.width = 81;
    auto wrong = scene::render(s, **loaded, a);
    REQUIRE_FALSE(wrong);
    CHECK(wrong.error().message == "scene: the loaded scene was framed for another size");
}

TEST_CASE("bad scenes are refused by field, before anything is read", "[scene]") {
    auto refused = [](const scene::Scene& s) {
        auto r = scene::render(s);
        REQUIRE_FALSE(r);
        CHECK(r.error().kind == ErrorKind::InvalidInput);
        return r.error().message;
    };
    scene::Scene s;
    s.width = 0;
    CHECK(refused(s) == "scene: size 0x1024: each side must be 1 to 16384");
    s = {};
    s.camera.fov = 200.0;
    CHECK(refused(s) == "scene: camera.fov 200 is outside 5..120");
    s = {};
    s.camera.elevation = 90.0;
    CHECK(refused(s) == "scene: camera.elevation 90 is outside -89..89");
    s = {};
    s.background.a = 2.0f;
    CHECK(refused(s) == "scene: background 2 is outside 0..1");
    s = {};
    s.tree.preset = "bush";
    s.mesh.file = "/nonexistent/tree.obj";
    CHECK(refused(s) == "give one tree: a preset, an L-system file or a mesh, not 2");
    s = {};
    s.tree.preset = "nope";
    CHECK(refused(s) == "unknown preset 'nope' (presets: broadleaf, honda, sympodial, ternary, bush)");
    s = {};
    s.style = scene::Style::Blobs;
    s.blobs.options.control_points = 2;
    CHECK(refused(s) == "control points: expected 3 to 512, got 2");
    s = {};
    s.style = scene::Style::Regions;
    auto broken = std::make_shared<raster::ImageRGBA8>(4, 4);
    broken->pixels.resize(10);
    s.regions.painting_image = broken;
    CHECK(refused(s) == "scene: regions.painting_image: 4x4 with 10 bytes is not an RGBA image");
}

TEST_CASE("a painting in memory gives the pixels of the same painting read from its file", "[scene]") {
    raster::ImageRGBA8 p(120, 90);
    for (size_t i = 0; i < p.pixels.size(); ++i) p.pixels[i] = uint8_t(i % 4 == 3 ? 255 : (i * 7) % 251);
    const std::string file = test::tmp("painting_in_memory.png");
    REQUIRE(io::write_png(file, p));
    scene::Scene s;
    s.style = scene::Style::Regions;
    s.width = s.height = 80;
    s.regions.painting = file;
    auto from_file = scene::render(s);
    REQUIRE(from_file);
    s.regions.painting.clear();
    s.regions.painting_image = std::make_shared<const raster::ImageRGBA8>(p);
    auto in_memory = scene::render(s);
    REQUIRE(in_memory);
    CHECK(in_memory->width == 120);
    CHECK(in_memory->pixels == from_file->pixels);
}

TEST_CASE("warnings go to the caller's sink, not to a stream", "[scene]") {
    scene::Scene s;
    s.width = s.height = 64;
    s.style = scene::Style::Blobs;
    s.blobs.options.outline_color = glm::vec3(1.0f); // white ink on the white page
    std::vector<std::string> said;
    scene::RenderOptions o;
    o.warn = [&](std::string_view w) { said.emplace_back(w); };
    REQUIRE(scene::render(s, o));
    REQUIRE(said.size() == 1);
    CHECK(said[0].find("--outline-color is the background's colour") == 0);
    s.blobs.options.outline_color = glm::vec3(0.0f);
    said.clear();
    REQUIRE(scene::render(s, o));
    CHECK(said.empty());
}

namespace {

// A host's job system, as a program would bring it: three "workers" run
// one after another on the calling thread, items in reverse order.
struct ReverseExecutor : raster::Executor {
    int runs = 0;
    int workers() const override { return 3; }
    void run(uint32_t count, raster::TaskRef fn) override {
        ++runs;
        for (uint32_t i = count; i-- > 0;) fn(i, int(i % 3));
    }
};

} // namespace

TEST_CASE("a host's executor runs the work and gives the same bytes", "[scene]") {
    scene::Scene s;
    s.width = 96;
    s.height = 80;
    for (scene::Style style : {scene::Style::Photo, scene::Style::Blobs, scene::Style::Regions}) {
        s.style = style;
        ReverseExecutor host;
        raster::ThreadPool pool(host);
        CHECK(pool.size() == 3);
        scene::RenderOptions o;
        o.pool = &pool;
        auto img = scene::render(s, o);
        REQUIRE(img);
        CHECK(host.runs > 0);
        CHECK(img->pixels == library_pixels(s).pixels);
    }
}

TEST_CASE("progress is told each stage; a false return or the cancel flag stops the render", "[scene]") {
    scene::Scene s;
    s.width = s.height = 64;
    s.style = scene::Style::Blobs;
    std::vector<scene::Stage> seen;
    scene::RenderOptions o;
    o.progress = [&](scene::Stage st) {
        seen.push_back(st);
        return true;
    };
    REQUIRE(scene::render(s, o));
    CHECK(seen == std::vector<scene::Stage>{scene::Stage::Load, scene::Stage::Draw});
    // Stopped at the draw: an error, no image.
    o.progress = [](scene::Stage st) { return st != scene::Stage::Draw; };
    auto stopped = scene::render(s, o);
    REQUIRE_FALSE(stopped);
    CHECK(stopped.error().kind == ErrorKind::Cancelled);
    CHECK(stopped.error().message == "the render was cancelled");
    // The flag, set from another thread while drawing, is seen by the next
    // draw; set before, nothing is loaded.
    std::atomic<bool> cancel{true};
    scene::RenderOptions c;
    c.cancel = &cancel;
    auto r = scene::render(s, c);
    REQUIRE_FALSE(r);
    CHECK(r.error().kind == ErrorKind::Cancelled);
    // Set once drawing has begun: the draws themselves see it (raster::charge).
    std::atomic<bool> late{false};
    scene::RenderOptions m;
    m.cancel = &late;
    m.progress = [&](scene::Stage st) {
        if (st == scene::Stage::Draw) late = true;
        return true;
    };
    auto mid = scene::render(s, m);
    REQUIRE_FALSE(mid);
    CHECK(mid.error().kind == ErrorKind::Cancelled);
    // The draws themselves check it (raster::charge), not only the stages.
    raster::WorkBudget budget(0, "");
    budget.cancel = &cancel;
    CHECK(raster::charge(&budget, 1).error().kind == ErrorKind::Cancelled);
    cancel = false;
    CHECK(raster::charge(&budget, 1).ok());
}
