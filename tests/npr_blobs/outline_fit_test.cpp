// BlobOptions::outline_fit (npr/blobs/outline_fit.hpp): where the paper's
// outline loses a group's leaves, and the fit that keeps every one inside.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <string>

#include "blob_scene.hpp"
#include "io/image_io.hpp"
#include "io/style_blobs_toml.hpp"
#include "npr/blobs/bspline.hpp"
#include "npr/blobs/outline_fit.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/blobs/shrink_wrap.hpp"
#include "npr/common/polygon.hpp"
#include "plant/presets.hpp"
#include "support/sha256.hpp"

using namespace canopy;
using namespace canopy::npr::blobs;

namespace {

// The options `canopy render --preset P` starts from: the preset's grouping.
BlobOptions preset_options(const char* preset) {
    BlobOptions o;
    o.division_diameter = plant::find_preset(preset)->division_diameter;
    return o;
}

// Each leafy group drawn alone over the whole frame: its coverage.
std::vector<CoverageMask> group_masks(const char* preset, int size) {
    const auto& t = test::grown(preset);
    const raster::Camera cam = test::preset_camera(preset, size, size);
    raster::ThreadPool pool(1);
    auto scene = build_blob_scene(t.model, preset_options(preset));
    REQUIRE(scene.ok());
    const raster::ClipMesh cm = raster::transform(scene->mesh.mesh, cam, pool);
    std::vector<CoverageMask> out;
    for (size_t k = 0; k < scene->leafy.size(); ++k) {
        raster::GBuffer g;
        REQUIRE(group_render(cm, scene->triangles[k], raster::Rect{0, 0, size, size}, g, pool).ok());
        CoverageMask m;
        m.width = m.height = size;
        m.covered.resize(g.id.size());
        for (size_t i = 0; i < g.id.size(); ++i) m.covered[i] = g.id[i] != 0;
        out.push_back(std::move(m));
    }
    return out;
}

size_t covered_count(const CoverageMask& m) {
    size_t n = 0;
    for (uint8_t c : m.covered) n += c != 0;
    return n;
}

// Covered pixels of `m` whose centre is inside the closed polygon.
size_t inside_count(const std::vector<glm::vec2>& poly, const CoverageMask& m) {
    std::vector<uint8_t> in;
    npr::fill_polygon(poly, m.width, m.height, in);
    size_t n = 0;
    for (size_t i = 0; i < in.size(); ++i) n += m.covered[i] && in[i];
    return n;
}

// Points on n rays stopped at the outermost covered sample (the shrink-wrap
// without the paper's 20 % jumps): 720 rays trace the group's star outline.
std::vector<glm::vec2> star_outline(const CoverageMask& m, glm::vec2 c, float r, int n) {
    ShrinkWrap sw;
    sw.centre = c;
    sw.radius = r;
    sw.points.assign(size_t(n), c);
    sw.landed.assign(size_t(n), 0);
    outermost_points(m, sw);
    return sw.points;
}

// Per leafy group of a frame (BlobInfo), its covered pixels and those inside
// the outline the frame drew for it.
struct Share {
    size_t covered = 0, inside = 0;
};
std::vector<Share> frame_shares(const char* preset, const BlobOptions& o) {
    const auto& t = test::grown(preset);
    const raster::Camera cam = test::preset_camera(preset, 256, 256);
    raster::ThreadPool pool(2);
    auto f = render_blobs(t.model, o, cam, pool);
    REQUIRE(f.ok());
    const auto masks = group_masks(preset, 256);
    REQUIRE(o.division_diameter == preset_options(preset).division_diameter);
    auto scene = build_blob_scene(t.model, o);
    REQUIRE(scene.ok());
    std::vector<Share> out;
    for (const BlobInfo& b : f->blobs) {
        CHECK(b.outside_pixels == 0); // the fit's own count, in the group's rectangle
        size_t k = 0;
        while (scene->grouping.groups[scene->leafy[k]].id != b.id) ++k;
        const auto poly = bspline_closed(b.control_points, o.spline_samples, false, o.outline_curve);
        out.push_back({covered_count(masks[k]), inside_count(poly, masks[k])});
    }
    return out;
}

// Background pixels (alpha 0) of a frame drawn without the structure that
// no 4-connected path of background joins to the frame's border (the holes
// inside the crown's blobs), and the leaf pixels (of any group, the photo's
// crown) left background.
struct Holes {
    size_t enclosed = 0, leaves = 0;
};
Holes crown_holes(const char* preset, BlobOptions o) {
    const auto& t = test::grown(preset);
    const raster::Camera cam = test::preset_camera(preset, 256, 256);
    raster::ThreadPool pool(2);
    o.background = glm::vec4(0.0f);
    o.structure_level = 0;
    o.attach_branches = false;
    auto f = render_blobs(t.model, o, cam, pool);
    REQUIRE(f.ok());
    const int W = 256, H = 256;
    std::vector<uint8_t> bg(size_t(W * H)), reach(size_t(W * H), 0);
    for (size_t i = 0; i < bg.size(); ++i) bg[i] = f->image.pixels[i * 4 + 3] == 0;
    std::vector<int> todo;
    for (int x = 0; x < W; ++x) todo.insert(todo.end(), {x, (H - 1) * W + x});
    for (int y = 0; y < H; ++y) todo.insert(todo.end(), {y * W, y * W + W - 1});
    while (!todo.empty()) {
        const int i = todo.back();
        todo.pop_back();
        if (!bg[size_t(i)] || reach[size_t(i)]) continue;
        reach[size_t(i)] = 1;
        const int x = i % W, y = i / W;
        if (x > 0) todo.push_back(i - 1);
        if (x < W - 1) todo.push_back(i + 1);
        if (y > 0) todo.push_back(i - W);
        if (y < H - 1) todo.push_back(i + W);
    }
    Holes h;
    for (size_t i = 0; i < bg.size(); ++i) h.enclosed += bg[i] && !reach[i];
    for (const CoverageMask& m : group_masks(preset, 256))
        for (size_t i = 0; i < bg.size(); ++i) h.leaves += bg[i] && m.covered[i];
    if (const char* dir = std::getenv("CANOPY_HOLES_DIR")) { // the holes in red, for eyes
        raster::ImageRGBA8 im = f->image;
        for (size_t i = 0; i < bg.size(); ++i)
            if (bg[i] && !reach[i]) {
                uint8_t* p = &im.pixels[i * 4];
                p[0] = 255, p[1] = 0, p[2] = 0, p[3] = 255;
            }
        (void)io::write_png(std::string(dir) + "/holes_" + preset + "_" +
                                (o.outline_fit == OutlineFit::Paper ? "paper" : "leaves") + ".png",
                            im);
    }
    return h;
}

} // namespace

TEST_CASE("outline fit: where the paper's outline loses the leaves", "[blobs][fit]") {
    // The default tree at 256x256, its 21 groups: of 10 872 leaf pixels the
    // paper's B-spline holds 7 107 (65 %). Its control polygon holds 7 442:
    // the spline inside its points costs 3 %. Points on the same 20 rays
    // stopped at the outermost leaf instead of where a 20 % jump first lands
    // on one: 9 525 (88 %), so the stopping rule costs 19 %. 720 rays stopped
    // there: all of them, so the last 12 % are in the gaps between the 20
    // rays, not in concavities no ray from the centre sees.
    const auto masks = group_masks("broadleaf", 256);
    size_t covered = 0, paper = 0, paper_polygon = 0, outermost_polygon = 0, star = 0;
    for (const CoverageMask& m : masks) {
        const glm::vec2 c = coverage_centroid(m);
        const float r = enclosing_radius(m, c);
        ShrinkWrap sw = shrink_wrap(m, c, r, 20, 0.2f);
        covered += covered_count(m);
        paper += inside_count(bspline_closed(sw.points, 8), m);
        paper_polygon += inside_count(sw.points, m);
        outermost_points(m, sw);
        outermost_polygon += inside_count(sw.points, m);
        star += inside_count(star_outline(m, c, r, 720), m);
    }
    CHECK(masks.size() == 21);
    CHECK(covered == 10872);
    CHECK(paper == 7107);
    CHECK(paper_polygon == 7442);
    CHECK(outermost_polygon == 9525);
    CHECK(star == covered);
}

TEST_CASE("outline fit: every group's leaf pixels inside its own blob", "[blobs][fit]") {
    for (const char* preset : {"broadleaf", "bush"}) {
        for (OutlineCurve curve : {OutlineCurve::BSpline, OutlineCurve::ThroughPoints}) {
            INFO(preset << ", curve " << int(curve));
            BlobOptions o = preset_options(preset);
            o.outline_curve = curve;
            CHECK(o.outline_fit == OutlineFit::Paper); // the default: the paper's look
            o.outline_fit = OutlineFit::Leaves;
            size_t covered = 0, inside = 0;
            const auto shares = frame_shares(preset, o);
            CHECK(shares.size() >= 21);
            for (const Share& s : shares) {
                CHECK(s.inside == s.covered); // every pixel: above the 95 % asked for, per group
                covered += s.covered;
                inside += s.inside;
            }
            CHECK(inside == covered);
            // The paper's fit, for the record: a third of the tree's outside, more of the bush's.
            o.outline_fit = OutlineFit::Paper;
            size_t paper_covered = 0, paper_inside = 0;
            for (const Share& s : frame_shares(preset, o)) {
                paper_covered += s.covered;
                paper_inside += s.inside;
            }
            CHECK(paper_covered == covered);
            const bool tree = std::string(preset) == "broadleaf", bspline = curve == OutlineCurve::BSpline;
            CHECK(covered == (tree ? 10872u : 8013u));
            // 65 % and 71 % of the tree's, 61 % and 63 % of the bush's.
            CHECK(paper_inside == (tree ? (bspline ? 7107u : 7701u) : (bspline ? 4855u : 5078u)));
        }
    }
}

TEST_CASE("outline fit: the holes inside the crown mostly close", "[blobs][fit]") {
    // 256x256, the structure not drawn: background enclosed by the blobs,
    // and leaf pixels of the tree left background (a leaf in two groups'
    // masks counts twice).
    BlobOptions paper = preset_options("broadleaf"), leaves = paper;
    paper.outline_fit = OutlineFit::Paper;
    leaves.outline_fit = OutlineFit::Leaves;
    const Holes tree_paper = crown_holes("broadleaf", paper), tree_leaves = crown_holes("broadleaf", leaves);
    paper = leaves = preset_options("bush");
    paper.outline_fit = OutlineFit::Paper;
    leaves.outline_fit = OutlineFit::Leaves;
    const Holes bush_paper = crown_holes("bush", paper), bush_leaves = crown_holes("bush", leaves);
    CHECK(tree_paper.enclosed == 98);
    CHECK(tree_leaves.enclosed == 37);
    CHECK(bush_paper.enclosed == 1);
    CHECK(bush_leaves.enclosed == 0);
    CHECK(tree_paper.leaves == 1448);
    CHECK(tree_leaves.leaves == 0);
    CHECK(bush_paper.leaves == 1207);
    CHECK(bush_leaves.leaves == 0);
}

TEST_CASE("outline fit: paper gives the paper's bytes", "[blobs][fit]") {
    // The blob goldens as they were before the fit (tests/golden/HASHES at
    // 7a157f3): the paper's shrink-wrap is still there, bit for bit. Moved
    // once since, with the goldens, when small blobs' outlines were capped
    // at a quarter of their radius (limits::kOutlineShareOfRadius).
    const auto& t = test::grown("broadleaf");
    const raster::Camera cam = test::preset_camera("broadleaf", 256, 256);
    raster::ThreadPool p1(1), p2(2);
    BlobOptions o;
    o.outline_fit = OutlineFit::Paper;
    auto a = render_blobs(t.model, o, cam, p1);
    REQUIRE(a.ok());
    CHECK(test::sha256(a->image.pixels) ==
          "7f430b971e45fd6940acda944059bb240def4a43238e36552c109b0ec3a9ebfc");
    o.silhouettes = true;
    o.silhouette_tone = 1.0f;
    o.outline_color = glm::vec3(1.0f);
    o.control_points = 10;
    auto b = render_blobs(t.model, o, cam, p2);
    REQUIRE(b.ok());
    CHECK(test::sha256(b->image.pixels) ==
          "c5f47e0290f54674070ce676a29e30a4ea51024de729972caba33f0f330ee584");
}

TEST_CASE("outline fit: binned crossings find what every segment finds", "[blobs][fit]") {
    // And the points keep their rays and their count (an animation
    // interpolates point k with point k).
    for (const char* preset : {"broadleaf", "bush"})
        for (int size : {256, 97})
            for (OutlineCurve curve : {OutlineCurve::BSpline, OutlineCurve::ThroughPoints})
                for (const CoverageMask& m : group_masks(preset, size)) {
                    if (covered_count(m) == 0) continue;
                    const glm::vec2 c = coverage_centroid(m);
                    const float r = enclosing_radius(m, c);
                    ShrinkWrap a = shrink_wrap(m, c, r, 20, 0.2f);
                    outermost_points(m, a);
                    ShrinkWrap b = a;
                    std::vector<uint8_t> in;
                    const size_t left_a = fit_to_leaves(m, a, 8, curve, false, in);
                    const size_t left_b = detail::fit_to_leaves_every_segment(m, b, 8, curve, in);
                    CHECK(left_a == 0);
                    CHECK(left_b == 0);
                    REQUIRE(a.points.size() == 20);
                    CHECK(a.points == b.points);
                    for (int k = 0; k < 20; ++k) {
                        const glm::vec2 s = start_point(c, r, k, 20) - c, p = a.points[size_t(k)] - c;
                        CHECK(std::abs(s.x * p.y - s.y * p.x) <= 1e-3f * r * (glm::length(p) + 1.0f));
                        CHECK(s.x * p.x + s.y * p.y >= 0.0f);
                    }
                }
}

TEST_CASE("outline fit: the option, its key and its flag", "[blobs][fit][cli]") {
    BlobOptions o;
    o.outline_fit = OutlineFit(7);
    CHECK(validate_blob_options(o).error().message == "outline fit: expected paper or leaves, got 7");
    o = {};
    toml::table root =
        toml::parse(std::string_view("[blobs]\noutline_fit = \"paper\"\n"), std::string_view("scene.toml"));
    REQUIRE(io::read_blob_options(*root["blobs"].as_table(), o).ok());
    CHECK(o.outline_fit == OutlineFit::Paper);
    root =
        toml::parse(std::string_view("[blobs]\noutline_fit = \"tight\"\n"), std::string_view("scene.toml"));
    const Status bad = io::read_blob_options(*root["blobs"].as_table(), o);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().to_string() ==
          "scene.toml:2:15: blobs.outline_fit: expected \"leaves\" or \"paper\", got \"tight\"");

    const std::string bin = CANOPY_BINARY, dir = "/tmp/canopy-outline-fit-test";
    REQUIRE(std::system(("mkdir -p " + dir).c_str()) == 0);
    const std::string base = bin + " render --style blobs --size 96x96 -q -o " + dir;
    REQUIRE(std::system((base + "/leaves.png --outline-fit leaves").c_str()) == 0);
    REQUIRE(std::system((base + "/paper.png").c_str()) == 0); // the default
    {
        std::ofstream f(dir + "/leaves.toml");
        f << "[blobs]\noutline_fit = \"leaves\"\n";
    }
    REQUIRE(std::system((bin + " render " + dir + "/leaves.toml --style blobs --size 96x96 -q -o " + dir +
                         "/leaves_file.png")
                            .c_str()) == 0);
    CHECK(std::system((bin + " render --style blobs --outline-fit tight -q -o " + dir + "/x.png 2>/dev/null")
                          .c_str()) != 0);
    auto leaves = io::read_image(dir + "/leaves.png");
    auto paper_png = io::read_image(dir + "/paper.png");
    auto leaves_file = io::read_image(dir + "/leaves_file.png");
    REQUIRE(leaves.ok());
    REQUIRE(paper_png.ok());
    REQUIRE(leaves_file.ok());
    CHECK(leaves->pixels != paper_png->pixels);
    CHECK(leaves->pixels == leaves_file->pixels);
    // --print-scene names the default.
    REQUIRE(std::system((bin + " render --style blobs --print-scene > " + dir + "/scene.txt").c_str()) == 0);
    std::ifstream in(dir + "/scene.txt");
    std::string line;
    bool found = false;
    while (std::getline(in, line)) found = found || line == "outline_fit = \"paper\"";
    CHECK(found);
}

TEST_CASE("outline fit: a leaf sticking out between two rays becomes a local, smooth lobe", "[blobs][fit]") {
    // A disc of radius 30 and, between rays 0 and 1 (at 9 degrees), a thin
    // stalk out to radius 52 that neither ray meets.
    CoverageMask m;
    m.width = m.height = 160;
    m.covered.assign(160 * 160, 0);
    const glm::vec2 c(80.5f, 80.5f);
    const glm::vec2 dir(0.98769f, -0.15643f); // 9 degrees, counter-clockwise on screen
    for (int y = 0; y < 160; ++y)
        for (int x = 0; x < 160; ++x) {
            const glm::vec2 p = glm::vec2(float(x) + 0.5f, float(y) + 0.5f) - c;
            const float along = glm::dot(p, dir), across = std::abs(p.x * dir.y - p.y * dir.x);
            m.covered[size_t(y) * 160 + size_t(x)] =
                glm::length(p) <= 30.0f || (along > 0.0f && along <= 52.0f && across <= 1.5f);
        }
    const glm::vec2 centre = coverage_centroid(m);
    const float r = enclosing_radius(m, centre);
    ShrinkWrap sw = shrink_wrap(m, centre, r, 20, 0.2f);
    outermost_points(m, sw);
    const ShrinkWrap before = sw;
    std::vector<uint8_t> in;
    CHECK(fit_to_leaves(m, sw, 8, OutlineCurve::BSpline, false, in) == 0);
    CHECK(inside_count(bspline_closed(sw.points, 8), m) == covered_count(m));
    // The points around the stalk move far out; the others only the pixel
    // or two that take the disc's rim inside the spline (kFitMargin past
    // the rim's pixel centres), and none inward.
    for (int k = 0; k < 20; ++k) {
        INFO("point " << k);
        const float r0 = glm::length(before.points[size_t(k)] - centre);
        const float r1 = glm::length(sw.points[size_t(k)] - centre);
        CHECK(r1 >= r0);
        if (k == 0 || k == 1) CHECK(r1 - r0 > 10.0f);
        if (k >= 3 && k <= 18) CHECK(r1 - r0 < 3.5f);
    }
    // No spike: the polygon turns by less than 30 degrees from edge to edge.
    const auto poly = bspline_closed(sw.points, 8);
    for (size_t i = 0; i < poly.size(); ++i) {
        const glm::vec2 a = poly[(i + 1) % poly.size()] - poly[i];
        const glm::vec2 b = poly[(i + 2) % poly.size()] - poly[(i + 1) % poly.size()];
        const float cosine = glm::dot(a, b) / (glm::length(a) * glm::length(b));
        CHECK(cosine > 0.866f);
    }
}
