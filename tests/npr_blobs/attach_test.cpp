// Each group's own branches, from the structure up to its blob's outline
// (BlobOptions::attach_branches, npr/blobs/attach.hpp): no blob floats, no
// branch runs through a blob and out of its far side.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "blob_scene.hpp"
#include "npr/animate/blob_animation.hpp"
#include "npr/blobs/attach.hpp"
#include "npr/blobs/bspline.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/common/polygon.hpp"
#include "plant/skin.hpp"
#include "plant/wind.hpp"

using namespace canopy;
using namespace canopy::npr::blobs;

namespace {

glm::vec2 project(const raster::Camera& cam, glm::dvec3 p) {
    const glm::vec4 c = cam.view_proj() * glm::vec4(glm::vec3(p), 1.0f);
    return {(c.x / c.w * 0.5f + 0.5f) * float(cam.width), (0.5f - c.y / c.w * 0.5f) * float(cam.height)};
}

// The frame mask of a blob's outline, as the renderer fills it.
std::vector<uint8_t> outline_mask(const BlobInfo& b, const BlobOptions& o, int w, int h) {
    const auto poly = bspline_closed(b.control_points, o.spline_samples, false, o.outline_curve);
    std::vector<uint8_t> m;
    npr::fill_polygon(poly, w, h, m);
    return m;
}

bool background(const raster::ImageRGBA8& im, int x, int y) {
    const uint8_t* p = im.at(x, y);
    return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

// A trunk (structure) and one thin branch straight out to +x at height 1,
// its leaves clustered at x 1.4..2.2; the branch runs on to x 3 with no
// leaves (what must not show as a thorn out of the blob's far side).
plant::TreeModel one_branch_tree() {
    plant::TreeModel m;
    for (int i = 0; i < 2; ++i) {
        plant::Segment s;
        s.start = {0, double(i), 0};
        s.end = {0, double(i + 1), 0};
        s.radius_start = s.radius_end = 0.1;
        s.generation = 1;
        s.parent = i - 1;
        s.heading = {0, 1, 0};
        m.segments.push_back(s);
    }
    const int n = 12;
    for (int i = 0; i < n; ++i) {
        plant::Segment s;
        s.start = {0.25 * i, 1, 0};
        s.end = {0.25 * (i + 1), 1, 0};
        s.radius_start = s.radius_end = 0.02;
        s.generation = 2;
        s.parent = i == 0 ? 0 : int32_t(m.segments.size()) - 1;
        s.heading = {1, 0, 0};
        s.left = {0, 1, 0};
        s.up = {0, 0, 1};
        m.segments.push_back(s);
    }
    for (int j = 0; j <= 16; ++j) {
        const double x = 1.4 + 0.05 * j;
        plant::Leaf l;
        l.position = {x, 1, 0};
        const double sgn = j % 2 ? 1.0 : -1.0;
        l.heading = glm::normalize(glm::dvec3(0.3 * (j % 3 - 1), sgn, 0));
        l.up = {0, 0, 1};
        l.left = glm::cross(l.up, l.heading);
        l.size = 0.35;
        l.parent = 2 + int32_t(x / 0.25);
        l.generation = 2;
        m.leaves.push_back(l);
    }
    return m;
}

raster::Camera one_branch_camera(int size) {
    return raster::frame_bounds({-0.3f, 0.0f, -0.5f}, {3.2f, 2.0f, 0.5f}, {0, 0, -1}, {0, 1, 0}, 35.0f, size,
                                size);
}

// The longest run of background pixels on one of group `g`'s chains from
// the structure to the blob's outline (the path from its root to the first
// segment, in model order, that starts outside the outline and ends inside),
// sampled every half pixel; -1 when no chain enters the outline.
int longest_gap(const plant::TreeModel& model, const raster::Camera& cam, const raster::ImageRGBA8& im,
                const std::vector<uint8_t>& mask, const plant::LeafGroup& g) {
    auto inside = [&](glm::dvec3 p) {
        const glm::vec2 q = project(cam, p);
        const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
        return x >= 0 && y >= 0 && x < im.width && y < im.height &&
               mask[size_t(y) * size_t(im.width) + size_t(x)] != 0;
    };
    std::vector<int32_t> path;
    for (uint32_t s : g.segments) {
        const plant::Segment& seg = model.segments[s];
        if (inside(seg.start) || !inside(seg.end)) continue;
        for (int32_t k = int32_t(s); k >= 0; k = model.segments[size_t(k)].parent) {
            path.push_back(k);
            if (k == g.root_segment) break;
        }
        if (path.back() != g.root_segment) {
            path.clear();
            continue;
        }
        std::reverse(path.begin(), path.end());
        break;
    }
    if (path.empty()) return -1;
    int run = 0, longest = 0, last_x = -1, last_y = -1;
    for (int32_t s : path) {
        const plant::Segment& seg = model.segments[size_t(s)];
        const glm::vec2 a = project(cam, seg.start), b = project(cam, seg.end);
        const int steps = std::max(1, int(std::ceil(glm::length(b - a) * 2.0f)));
        for (int i = 0; i <= steps; ++i) {
            const glm::vec2 q = a + (b - a) * (float(i) / float(steps));
            const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
            if (x < 0 || y < 0 || x >= im.width || y >= im.height) continue;
            if (x == last_x && y == last_y) continue;
            last_x = x;
            last_y = y;
            if (mask[size_t(y) * size_t(im.width) + size_t(x)]) return longest;
            run = background(im, x, y) ? run + 1 : 0;
            longest = std::max(longest, run);
        }
    }
    return longest;
}

struct GapCheck {
    int checked = 0, worst = 0;
};

// Every visible blob of a group rooted on the structure: its main axis's
// longest background run before its outline.
GapCheck gaps(const BlobScene& scene, const plant::TreeModel& model, const BlobOptions& o,
              const raster::Camera& cam, const BlobFrame& f) {
    GapCheck c;
    for (const BlobInfo& b : f.blobs) {
        const plant::LeafGroup& g = scene.grouping.groups[b.id - 1];
        if (g.root_on_structure || g.root_segment < 0) continue;
        const auto mask = outline_mask(b, o, cam.width, cam.height);
        const int gap = longest_gap(model, cam, f.image, mask, g);
        if (gap < 0) continue; // the main axis never enters this outline
        ++c.checked;
        c.worst = std::max(c.worst, gap);
    }
    return c;
}

} // namespace

TEST_CASE("attach: a branch is drawn from the trunk up to its blob's outline and not past it",
          "[blobs][attach]") {
    const plant::TreeModel m = one_branch_tree();
    const raster::Camera cam = one_branch_camera(256);
    BlobOptions o;
    o.division_diameter = 0.1; // the trunk (0.2) is structure, the branch (0.04) a group
    raster::ThreadPool pool(2);
    auto on = render_blobs(m, o, cam, pool);
    REQUIRE(on.ok());
    REQUIRE(on->blobs.size() == 1);
    BlobOptions off_o = o;
    off_o.attach_branches = false;
    auto off = render_blobs(m, off_o, cam, pool);
    REQUIRE(off.ok());
    const auto mask = outline_mask(on->blobs[0], o, cam.width, cam.height);

    // Walk the branch's centre line from the trunk's side outward.
    const glm::vec2 a = project(cam, {0.15, 1, 0}), b = project(cam, {3.0, 1, 0});
    const int y = int(std::floor(a.y));
    REQUIRE(int(std::floor(b.y)) == y);
    int before = 0, drawn_on = 0, drawn_off = 0, after = 0, after_drawn = 0, entered_at = -1, left_at = -1,
        last_drawn_off = -1;
    for (int x = int(std::ceil(a.x)); x <= int(std::floor(b.x)); ++x) {
        const bool in = mask[size_t(y) * size_t(cam.width) + size_t(x)] != 0;
        if (in && entered_at < 0) entered_at = x;
        if (!in && entered_at >= 0 && left_at < 0) left_at = x;
        if (entered_at < 0) {
            ++before;
            drawn_on += !background(on->image, x, y);
            if (!background(off->image, x, y)) last_drawn_off = x;
            drawn_off += !background(off->image, x, y);
        } else if (left_at >= 0 && x > left_at + 4) { // past the outline's fringe on the far side
            ++after;
            after_drawn += !background(on->image, x, y);
        }
    }
    INFO("entered at x " << entered_at << ", left at " << left_at);
    REQUIRE(entered_at > 0);
    REQUIRE(left_at > entered_at);
    REQUIRE(before > 20);
    REQUIRE(after > 20);
    CHECK(drawn_on == before); // no pixel of the way to the blob is missing
    // The paper's look: the blob floats beside the trunk (but for the
    // outline's soft outer fringe, the one pixel before the outline).
    CHECK(drawn_off <= 1);
    CHECK((drawn_off == 0 || last_drawn_off == entered_at - 1));
    CHECK(after_drawn == 0); // nothing of the branch past the blob
    // The pieces themselves: one chain, the last piece cut a few pixels inside.
    auto scene = build_blob_scene(m, o);
    REQUIRE(scene.ok());
    const raster::Rect whole{0, 0, cam.width, cam.height};
    std::vector<plant::Segment> pieces;
    std::vector<uint32_t> source;
    attached_pieces(*scene, 0, o.structure_level, cam, whole, mask, pieces, source);
    REQUIRE(!pieces.empty());
    for (size_t i = 0; i < source.size(); ++i) CHECK(source[i] == 2 + i); // in chain order from the trunk
    const glm::vec2 tip = project(cam, pieces.back().end);
    CHECK(tip.x >= float(entered_at));
    CHECK(tip.x <= float(entered_at) + 2.0f + 2.0f * 0.02f * (b.x - a.x) / 2.85f + 1.0f);
    // Off: no pieces at all (the scene keeps no segments).
    auto bare = build_blob_scene(m, off_o);
    REQUIRE(bare.ok());
    CHECK(bare->segments.empty());
}

TEST_CASE("attach: the bush's blobs hang on their branches, seen from four sides", "[blobs][attach]") {
    const plant::GrownTree& t = test::grown("bush");
    const plant::Preset* p = plant::find_preset("bush");
    // The paper's outlines float highest above the V, so they are what the
    // branches must reach (the fitted ones reach down to more of the bush's
    // branch forks, and a blob whose chain starts inside its outline has no
    // gap to check: fewer blobs checked).
    const OutlineFit fit = GENERATE(OutlineFit::Paper, OutlineFit::Leaves);
    BlobOptions o;
    o.outline_fit = fit;
    o.division_diameter = p->division_diameter;
    auto scene = build_blob_scene(t.model, o);
    REQUIRE(scene.ok());
    BlobOptions off_o = o;
    off_o.attach_branches = false;
    auto bare = build_blob_scene(t.model, off_o);
    REQUIRE(bare.ok());
    raster::ThreadPool pool(2);
    const plant::Bounds bb = plant::bounds_of(t.model);
    const glm::vec3 d = -glm::vec3(p->camera_direction);
    int worst_off = 0;
    for (int side = 0; side < 4; ++side) {
        // The preset's view turned by 90 degrees about the vertical each time.
        glm::vec3 dir = d;
        for (int k = 0; k < side; ++k) dir = glm::vec3(-dir.z, dir.y, dir.x);
        const raster::Camera cam = raster::frame_bounds(glm::vec3(bb.min), glm::vec3(bb.max), dir,
                                                        glm::vec3(0, 1, 0), 35.0f, 256, 256, 1.05f);
        auto on = render_blobs(*scene, o, cam, pool);
        REQUIRE(on.ok());
        const GapCheck c = gaps(*scene, t.model, o, cam, *on);
        INFO("fit " << int(fit) << ", side " << side << ": " << c.checked << " blobs checked");
        CHECK(c.checked >=
              (fit == OutlineFit::Paper ? 8 : 6)); // of the bush's 9 blobs on second-level branches
        CHECK(c.worst <= 2);                       // thin branches may miss a pixel, never more
        auto off = render_blobs(*bare, off_o, cam, pool);
        REQUIRE(off.ok());
        worst_off = std::max(worst_off, gaps(*bare, t.model, off_o, cam, *off).worst);
    }
    INFO("fit " << int(fit));
    if (fit == OutlineFit::Paper)
        CHECK(worst_off > 20); // without them the paper's cap floats
    else
        CHECK(worst_off <= 2); // the fitted outlines hold the leaves down to where they leave the structure
}

TEST_CASE("attach: in the wind the branches follow the posed tree", "[blobs][attach]") {
    const plant::GrownTree& t = test::grown("bush");
    const plant::Preset* p = plant::find_preset("bush");
    BlobOptions o;
    o.division_diameter = p->division_diameter;
    auto rest = build_blob_scene(t.model, o);
    REQUIRE(rest.ok());
    plant::WindParams wind;
    wind.strength = 3.0;
    auto rig = plant::rig_tree(t.model, wind);
    REQUIRE(rig.ok());
    auto skin = plant::skin_of(rest->mesh.mesh, rest->mesh.triangle_element, t.model);
    REQUIRE(skin.ok());
    const plant::TreePose pose = plant::pose_at(*rig, 1.3);
    const plant::TreeModel posed = plant::posed_tree(t.model, pose);
    const BlobScene scene = npr::animate::posed_blob_scene(*rest, *skin, pose, posed);
    REQUIRE(scene.segments.size() == posed.segments.size());
    CHECK(scene.segments[scene.segments.size() - 1].end == posed.segments.back().end);
    const raster::Camera cam = test::preset_camera("bush", 256, 256);
    raster::ThreadPool pool(2);
    auto f = render_blobs(scene, o, cam, pool);
    REQUIRE(f.ok());
    const GapCheck c = gaps(scene, posed, o, cam, *f);
    CHECK(c.checked >=
          6); // of the bush's 9 blobs on second-level branches (the rest start inside their outline)
    CHECK(c.worst <= 2);
}
