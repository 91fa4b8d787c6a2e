// Whole blob frames of the default tree: golden bytes, thread invariance.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include "blob_scene.hpp"
#include "io/image_io.hpp"
#include "npr/blobs/bspline.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/common/polygon.hpp"
#include "plant/grouping.hpp"
#include "support/golden.hpp"

using namespace canopy;
using namespace canopy::npr::blobs;

TEST_CASE("the relative division diameter gives the default tree about 20 leafy groups", "[blobs]") {
    const auto& t = test::grown("broadleaf");
    CHECK(BlobOptions{}.division_diameter == 0.0); // relative unless given
    const double d = plant::default_division_diameter(t.model);
    CHECK(d == plant::kDefaultDivisionFraction * 0.34); // its trunk is 0.34 thick
    const auto g = plant::group_leaves(t.model, d);
    const auto preset = plant::group_leaves(t.model, plant::find_preset("broadleaf")->division_diameter);
    INFO("leafy groups " << plant::leafy_group_count(g));
    CHECK(plant::leafy_group_count(g) == 21);
    CHECK(g.segment_id == preset.segment_id); // the preset's own grouping
    CHECK(g.leaf_group == preset.leaf_group);
}

TEST_CASE("default tree at 256x256: golden bytes, same at 1 and 2 threads", "[blobs][golden]") {
    const auto& t = test::grown("broadleaf");
    const raster::Camera cam = test::preset_camera("broadleaf", 256, 256);
    BlobOptions o;
    raster::ThreadPool p1(1), p2(2);
    BlobPasses passes;
    const char* dir = std::getenv("CANOPY_BLOB_PASSES");
    const char* size = std::getenv("CANOPY_BLOB_PREVIEW_SIZE");
    if (dir && size) { // a bigger look for eyes, not a check
        const raster::Camera big = test::preset_camera("broadleaf", std::atoi(size), std::atoi(size));
        auto r = render_blobs(t.model, o, big, p2, &passes);
        REQUIRE(r.ok());
        (void)io::write_png(std::string(dir) + "/frame.png", r->image);
    }
    auto a = render_blobs(t.model, o, cam, p1, dir && !size ? &passes : nullptr);
    REQUIRE(a.ok());
    auto b = render_blobs(t.model, o, cam, p2);
    REQUIRE(b.ok());
    CHECK(a->image.pixels == b->image.pixels);
    CHECK(test::check_golden("blobs_broadleaf_256", a->image) == "");
    if (dir) {
        for (const auto& g : passes.groups) {
            const std::string p = std::string(dir) + "/g" + std::to_string(g.id) + "_";
            (void)io::write_png(p + "a.png", g.group);
            (void)io::write_png(p + "b.png", g.shrink);
            (void)io::write_png(p + "c.png", g.peaks);
            (void)io::write_png(p + "d.png", g.side);
            (void)io::write_png(p + "e.png", g.abstract);
            (void)io::write_png(p + "f.png", g.mask);
            (void)io::write_png(p + "g.png", g.detail);
            (void)io::write_png(p + "h.png", g.billboard);
        }
        (void)io::write_png(std::string(dir) + "/structure.png", passes.structure);
    }
}

TEST_CASE("multisampled blob frames: golden, any thread count, the reference; interiors keep their bytes",
          "[blobs][golden][msaa]") {
    const auto& t = test::grown("broadleaf");
    const raster::Camera cam = test::preset_camera("broadleaf", 256, 256);
    BlobOptions o;
    auto scene = build_blob_scene(t.model, o);
    REQUIRE(scene.ok());
    const auto draw = [&](int samples, int threads, bool scalar) {
        BlobOptions so = o;
        so.scalar_reference = scalar;
        raster::ThreadPool pool(threads);
        BlobFrame f;
        BlobRenderOptions how;
        how.samples = samples;
        REQUIRE(render_blobs_into(*scene, so, cam, pool, f, how));
        return f;
    };
    const BlobFrame four = draw(4, 1, false), one = draw(1, 1, false);
    CHECK(test::check_golden("blobs_broadleaf_256_4x", four.image) == "");
    CHECK(draw(4, 2, false).image.pixels == four.image.pixels);
    CHECK(draw(4, 1, true).image.pixels == four.image.pixels);
    CHECK(draw(16, 2, false).image.pixels == draw(16, 1, true).image.pixels);
    // The same blobs (shapes are the one-sample coverage's), most pixels the
    // one-sample frame's, the edges of branches and leaves mixed.
    REQUIRE(four.blobs.size() == one.blobs.size());
    for (size_t k = 0; k < one.blobs.size(); ++k) {
        CHECK(four.blobs[k].id == one.blobs[k].id);
        CHECK(four.blobs[k].control_points == one.blobs[k].control_points);
    }
    size_t same = 0;
    for (size_t i = 0; i < one.image.pixels.size(); i += 4)
        same += std::memcmp(&one.image.pixels[i], &four.image.pixels[i], 4) == 0;
    const size_t n = one.image.pixels.size() / 4;
    INFO("same " << same << " of " << n);
    CHECK(same > n * 8 / 10);
    CHECK(same < n - 500);
    BlobFrame bad;
    BlobRenderOptions how;
    how.samples = 3;
    raster::ThreadPool pool(1);
    const Status s = render_blobs_into(*scene, o, cam, pool, bad, how);
    REQUIRE(!s);
    CHECK(s.error().message == "blobs: samples must be 1, 4, 8 or 16, not 3");
}

TEST_CASE("silhouettes and a white outline: golden bytes", "[blobs][golden]") {
    const auto& t = test::grown("broadleaf");
    const raster::Camera cam = test::preset_camera("broadleaf", 256, 256);
    BlobOptions o;
    o.silhouettes = true;
    o.silhouette_tone = 1.0f;
    o.outline_color = glm::vec3(1.0f);
    o.control_points = 10;
    raster::ThreadPool pool(2);
    auto a = render_blobs(t.model, o, cam, pool);
    REQUIRE(a.ok());
    CHECK(a->blobs.size() == 21);
    CHECK(test::check_golden("blobs_broadleaf_256_edges", a->image) == "");
    // Painter's order: every blob is drawn after the ones behind it.
    for (size_t i = 1; i < a->blobs.size(); ++i) CHECK(a->blobs[i - 1].depth >= a->blobs[i].depth);
}

TEST_CASE("canopy render --style blobs: a bad flag value is a usage error naming the flag", "[blobs][cli]") {
    const std::string err = "/tmp/canopy-blobs-cli-err.txt";
    const std::string cmd =
        std::string(CANOPY_BINARY) +
        " render --style blobs --size 64x64 --blend-light 1,2 -o /tmp/canopy-blobs-cli.png 2> " + err;
    const int rc = std::system(cmd.c_str());
    CHECK(WEXITSTATUS(rc) == 2);
    std::ifstream in(err);
    std::string line;
    std::getline(in, line);
    CHECK(line == "canopy: --blobs-blend-light: expected 3 comma-separated numbers, got '1,2' (see --help)");
}

TEST_CASE("outline widths scale with the frame: a 384-pixel frame draws them 1.5 times as wide", "[blobs]") {
    const auto& t = test::grown("broadleaf");
    const raster::Camera cam = test::preset_camera("broadleaf", 384, 384);
    raster::ThreadPool pool(2);
    BlobOptions scaled; // 1 and 3.5 pixels at 256: 1.5 and 5.25 here
    BlobOptions fixed;
    fixed.outline_reference = 0.0f;
    fixed.outline_width = 1.5f;
    fixed.outline_wide_width = 5.25f;
    auto a = render_blobs(t.model, scaled, cam, pool);
    auto b = render_blobs(t.model, fixed, cam, pool);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(a->image.pixels == b->image.pixels);
    fixed.outline_width = 1.0f; // the same pixels as at 256: thinner here
    fixed.outline_wide_width = 3.5f;
    auto c = render_blobs(t.model, fixed, cam, pool);
    REQUIRE(c.ok());
    CHECK(a->image.pixels != c->image.pixels);
    BlobOptions bad;
    bad.outline_reference = -1.0f;
    CHECK(validate_blob_options(bad).error().message ==
          "outline reference: expected 0 to 16384 pixels, got -1.000000");
}

TEST_CASE("outline curves: through the paper's points keeps more of each group's leaves inside", "[blobs]") {
    // Each group's covered pixels inside its own outline (the group drawn
    // alone, the outline filled), over the default tree at 256x256.
    const auto& t = test::grown("broadleaf");
    const raster::Camera cam = test::preset_camera("broadleaf", 256, 256);
    raster::ThreadPool pool(1);
    BlobOptions o;
    o.outline_fit = OutlineFit::Paper; // the shrink-wrapped points as the paper finds them
    auto scene = build_blob_scene(t.model, o);
    REQUIRE(scene.ok());
    auto shapes = blob_shapes(*scene, o, cam, pool);
    REQUIRE(shapes.ok());
    const raster::ClipMesh cm = raster::transform(scene->mesh.mesh, cam, pool);
    size_t covered = 0, inside_bspline = 0, inside_through = 0;
    for (size_t k = 0; k < scene->leafy.size(); ++k) {
        const BlobShape& b = (*shapes)[k];
        if (!b.visible) continue;
        raster::GBuffer g;
        REQUIRE(group_render(cm, scene->triangles[k], raster::Rect{0, 0, 256, 256}, g, pool).ok());
        for (OutlineCurve curve : {OutlineCurve::BSpline, OutlineCurve::ThroughPoints}) {
            const auto poly = bspline_closed(b.points, o.spline_samples, false, curve);
            std::vector<uint8_t> in;
            npr::fill_polygon(poly, 256, 256, in);
            size_t n = 0;
            for (size_t i = 0; i < in.size(); ++i) n += g.id[i] != 0 && in[i];
            (curve == OutlineCurve::BSpline ? inside_bspline : inside_through) += n;
        }
        for (uint32_t id : g.id) covered += id != 0;
    }
    INFO("covered " << covered << ", inside the B-spline " << inside_bspline << ", through the points "
                    << inside_through);
    CHECK(covered > 5000);
    CHECK(inside_through > inside_bspline);
    // The paper's curve loses a real share of the leaves; through the points, less.
    CHECK(double(inside_bspline) < 0.9 * double(covered));
    CHECK(double(covered - inside_through) < 0.9 * double(covered - inside_bspline)); // 29 % lost, not 35 %
    // Through the points: at each span's start the curve is the control point.
    const BlobShape& any = (*shapes)[0];
    const auto poly = bspline_closed(any.points, 4, true, OutlineCurve::ThroughPoints);
    for (size_t i = 0; i < any.points.size(); ++i) CHECK(poly[i * 4] == any.points[i]);
}
