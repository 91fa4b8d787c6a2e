#include "npr/blobs/render_blobs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "npr/blobs/attach.hpp"
#include "npr/blobs/blend_mask.hpp"
#include "npr/blobs/blob_shape.hpp"
#include "npr/blobs/bspline.hpp"
#include "npr/blobs/composite.hpp"
#include "npr/blobs/detail.hpp"
#include "npr/blobs/height_field.hpp"
#include "npr/blobs/limits.hpp"
#include "npr/blobs/outline.hpp"
#include "npr/blobs/outline_fit.hpp"
#include "npr/blobs/shrink_wrap.hpp"
#include "npr/common/draw.hpp"
#include "npr/common/polygon.hpp"
#include "raster/limits.hpp"
#include "raster/shade.hpp"

namespace canopy::npr::blobs {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point& t) {
    const auto now = Clock::now();
    const double s = std::chrono::duration<double>(now - t).count();
    t = now;
    return s;
}

Error bad(const std::string& what) {
    return make_error(ErrorKind::InvalidInput, what);
}

bool finite3(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Everything one blob needs besides its own buffers.
struct Shared {
    const BlobScene& scene;
    const BlobOptions& opt;
    const raster::Camera& camera;
    const raster::ClipMesh& tree;
    const raster::LightSet& blend;
    OutlineStyle outline;
    glm::vec3 ink_colour;
    raster::WorkBudget* budget = nullptr;
    int pad = 0; // room around a group's box for its outline (the regions' pad)
};

// The smallest of n depths, as a one-by-one std::min fold gives it. The
// rasterizer never stores a NaN depth (empty pixels hold +inf), so the fold
// is a minimum in float order, found here on integer keys (which order like
// the floats and vectorise); only -0 and +0, equal as floats, tell the fold's
// order apart: it keeps the first zero, so a zero result is looked up.
float min_depth(const float* d, size_t n) {
    int32_t m = std::numeric_limits<int32_t>::max();
    for (size_t i = 0; i < n; ++i) {
        int32_t b;
        std::memcpy(&b, d + i, 4);
        const int32_t key = b ^ ((b >> 31) & 0x7fffffff);
        m = key < m ? key : m;
    }
    if (n == 0) return std::numeric_limits<float>::infinity();
    const int32_t bits = m ^ ((m >> 31) & 0x7fffffff);
    float r;
    std::memcpy(&r, &bits, 4);
    if (r == 0.0f)
        for (size_t i = 0; i < n; ++i)
            if (d[i] == 0.0f) return d[i];
    return r;
}

void reshape(raster::ImageRGBA8& im, int w, int h) {
    im.width = w;
    im.height = h;
    im.pixels.resize(size_t(w) * size_t(h) * 4);
}

// 0 .. triangle count - 1 of the mesh, in `buf`.
const std::vector<uint32_t>& blob_triangles(const raster::Mesh& m, std::vector<uint32_t>& buf) {
    buf.resize(m.triangle_count());
    for (size_t t = 0; t < buf.size(); ++t) buf[t] = uint32_t(t);
    return buf;
}

// One group's part of a frame, kept from frame to frame (its vectors keep
// their storage).
struct BlobOut {
    bool visible = false;
    Billboard billboard;
    BlobInfo info;
    Status status;
    // The group's own branches up to its outline (attach.hpp): copies of the
    // scene's segments, and which segment each is.
    std::vector<plant::Segment> pieces;
    std::vector<uint32_t> piece_source;
};

void side_view(const raster::Mesh& blob, const raster::Camera& cam, int w, int h, raster::ImageRGBA8& out) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : blob.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 c = (lo + hi) * 0.5f;
    const float r = glm::length(hi - lo) * 0.5f + 1e-6f;
    const glm::mat3 rot = glm::transpose(glm::mat3(cam.view));
    const glm::vec3 right = rot[0], up = rot[1];
    raster::Camera side = raster::look_at_ortho(c + right * (3.0f * r), c, up, r * 1.1f, w, h, r, 5.0f * r);
    raster::ThreadPool one(1);
    raster::Mesh m = blob;
    m.materials[0].diffuse = glm::vec3(0.75f);
    raster::ClipMesh cm = raster::transform(m, side, one);
    raster::GBuffer g;
    if (!raster::rasterize(cm, {}, g, one)) return;
    raster::ShadeOptions so;
    so.background = glm::vec4(1.0f);
    raster::LightSet ls;
    ls.ambient = glm::vec3(0.25f);
    raster::Light l;
    l.vector = right + up * 0.5f;
    l.diffuse = 0.75f;
    l.specular = 0.0f;
    ls.lights.push_back(l);
    raster::shade_phong(cm, g, ls, so, out, one);
}

// A group drawn alone into `region` and shrink-wrapped, in region pixels.
struct Wrap {
    bool on_screen = false;
    float depth = 1.0f;
    glm::vec2 centre{0.0f};
    float radius = 0.0f;
    ShrinkWrap sw;
    size_t outside = 0; // covered pixels outside the fitted outline (OutlineFit::Leaves)
};

// One worker's buffers, reused from blob to blob and from frame to frame
// (they grow to the largest region the worker meets; equalize makes every
// worker's as large as the largest), so a blob allocates nothing.
struct Scratch {
    raster::GBuffer group, blob;
    CoverageMask cov;
    std::vector<uint8_t> inside, need;
    std::vector<uint32_t> prim;
    std::vector<float> ink;
    std::vector<int> span_begin, span_end;
    std::vector<uint32_t> blob_tris;
    raster::ImageRGBA8 abstract, mask, detail; // the mix is made over the detail
    Wrap wrap;
    std::vector<float> shrink;          // shrink_wrap's coordinates
    std::vector<glm::vec2> poly, grown; // the outline; the one room_for_outline measures
    BsplineScratch spline;
    PolygonScratch fill;
    FitScratch fit;
    HeightField hf;
    raster::Mesh blob_mesh;
    std::vector<glm::dvec3> blob_vertices;
    raster::ClipMesh blob_clip;
    raster::DrawScratch draw;
    OutlineScratch outline;
    WashScratch wash;
    PieceScratch pieces;
};

// Every buffer of a worker's scratch with its slot, in a fixed order.
template <class F>
void each_buffer(Scratch& s, F&& f) {
    int slot = 0;
    auto v = [&](auto& vec) { f(slot++, vec); };
    auto gbuffer = [&](raster::GBuffer& g) {
        v(g.depth);
        v(g.id);
        v(g.prim);
        v(g.b1);
        v(g.b2);
    };
    gbuffer(s.group);
    gbuffer(s.blob);
    v(s.cov.covered);
    v(s.inside);
    v(s.need);
    v(s.prim);
    v(s.ink);
    v(s.span_begin);
    v(s.span_end);
    v(s.blob_tris);
    for (raster::ImageRGBA8* im : {&s.abstract, &s.mask, &s.detail}) v(im->pixels);
    v(s.wrap.sw.points);
    v(s.wrap.sw.steps);
    v(s.wrap.sw.landed);
    v(s.shrink);
    v(s.poly);
    v(s.grown);
    for (BsplineScratch* b : {&s.spline, &s.fit.spline}) {
        v(b->weights);
        v(b->xs);
        v(b->ys);
        v(b->ox);
        v(b->oy);
    }
    for (PolygonScratch* p : {&s.fill, &s.fit.fill}) {
        v(p->start);
        v(p->fill);
        v(p->xs);
    }
    v(s.fit.dir);
    v(s.fit.rel);
    v(s.fit.push);
    v(s.fit.poly);
    v(s.fit.start);
    v(s.fit.segs);
    v(s.fit.lo);
    v(s.fit.len);
    v(s.fit.at);
    v(s.hf.h);
    v(s.blob_mesh.positions);
    v(s.blob_mesh.normals);
    v(s.blob_mesh.uvs);
    v(s.blob_mesh.indices);
    v(s.blob_mesh.object_ids);
    v(s.blob_mesh.material_ids);
    v(s.blob_mesh.materials);
    v(s.blob_vertices);
    v(s.blob_clip.clip);
    v(s.blob_clip.screen);
    v(s.outline.inside);
    v(s.outline.widths);
    v(s.outline.edge);
    v(s.wash.scene.lights);
    v(s.wash.blend.lights);
    v(s.wash.floats);
    v(s.wash.bytes);
    v(s.wash.where);
    v(s.pieces.cut);
    v(s.pieces.up);
    v(s.pieces.reach);
    v(s.pieces.full);
}

// Which worker draws which group varies from frame to frame, so after a
// frame every buffer is grown to the largest of its slot in any worker: a
// frame drawn again then needs no more than every worker holds.
void equalize(std::vector<Scratch>& all, std::vector<size_t>& most) {
    most.clear();
    for (Scratch& s : all)
        each_buffer(s, [&](int slot, auto& v) {
            if (most.size() <= size_t(slot)) most.resize(size_t(slot) + 1, 0);
            most[size_t(slot)] = std::max(most[size_t(slot)], v.capacity());
        });
    for (Scratch& s : all) each_buffer(s, [&](int slot, auto& v) { v.reserve(most[size_t(slot)]); });
    for (Scratch& a : all)
        for (const Scratch& b : all) a.draw.reserve_like(b.draw);
}

// The region grown to hold the outline through `points` (region pixels)
// with `pad` pixels of room, clamped to the frame.
raster::Rect room_for_outline(raster::Rect region, const std::vector<glm::vec2>& points,
                              const BlobOptions& opt, int pad, int fw, int fh, Scratch& sc) {
    std::vector<glm::vec2>& poly = sc.grown;
    bspline_closed(points, opt.spline_samples, true, opt.outline_curve, poly, sc.spline);
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (const glm::vec2& p : poly) {
        x0 = std::min(x0, p.x);
        y0 = std::min(y0, p.y);
        x1 = std::max(x1, p.x);
        y1 = std::max(y1, p.y);
    }
    if (!(x1 >= x0 && y1 >= y0)) return region;
    const float lim = 1e6f;
    const int bx0 = std::max(0, std::min(region.x, region.x + int(std::floor(std::max(x0, -lim))) - pad));
    const int by0 = std::max(0, std::min(region.y, region.y + int(std::floor(std::max(y0, -lim))) - pad));
    const int bx1 = std::min(
        fw, std::max(region.x + region.width, region.x + int(std::ceil(std::min(x1, lim))) + pad + 1));
    const int by1 = std::min(
        fh, std::max(region.y + region.height, region.y + int(std::ceil(std::min(y1, lim))) + pad + 1));
    return raster::Rect{bx0, by0, bx1 - bx0, by1 - by0};
}

// One plane of a G-buffer over `from` grown in place to `to` (which holds
// it): each pixel moves to its place in the bigger rows, the new pixels take
// `empty`, as a G-buffer resized to `to` and copied into would hold. The
// rows move last to first, so none is overwritten before it has moved.
template <class T>
void grow_plane(std::vector<T>& v, raster::Rect from, raster::Rect to, T empty) {
    const size_t W = size_t(from.width), GW = size_t(to.width);
    const size_t dx = size_t(from.x - to.x), dy = size_t(from.y - to.y);
    v.resize(GW * size_t(to.height), empty);
    for (size_t y = size_t(from.height); y-- > 0;) {
        const size_t a = y * W, b = (y + dy) * GW + dx;
        if (a != b)
            std::copy_backward(v.begin() + ptrdiff_t(a), v.begin() + ptrdiff_t(a + W),
                               v.begin() + ptrdiff_t(b + W));
    }
    for (size_t y = 0; y < size_t(to.height); ++y) {
        T* row = v.data() + y * GW;
        if (y < dy || y >= dy + size_t(from.height)) {
            std::fill(row, row + GW, empty);
        } else {
            std::fill(row, row + dx, empty);
            std::fill(row + dx + W, row + GW, empty);
        }
    }
}

// Group render (into sc.group, sc.cov) and, with `shrink`, the shrink-wrap
// and the fit (BlobOptions::outline_fit); with `shade` the render keeps what
// the detail pass needs (barycentrics). A fitted outline that leaves less
// than `pad` pixels of the region around it grows the region (charging
// `budget` the new pixels): the group's pixels are moved into the bigger
// buffer (the region already held all of them, so the new pixels are empty,
// as a render there would leave them), the points with them, and the fit
// checks the moved outline.
Status wrap_group(const raster::ClipMesh& tree, const std::vector<uint32_t>& tris, bool closed,
                  raster::Rect& region, int pad, const BlobOptions& opt, bool shrink, bool shade, Scratch& sc,
                  Wrap& w, raster::WorkBudget* budget) {
    raster::ThreadPool one(1);
    w.on_screen = false;
    w.centre = glm::vec2(0.0f);
    w.radius = 0.0f;
    w.outside = 0;
    w.sw.centre = glm::vec2(0.0f);
    w.sw.radius = 0.0f;
    raster::GBuffer& g = sc.group;
    if (Status s = group_render(tree, tris, region, g, one, budget, closed, shade, &sc.draw); !s) return s;
    CoverageMask& cov = sc.cov;
    auto coverage = [&] {
        const size_t npix = size_t(region.width) * size_t(region.height);
        cov.width = region.width;
        cov.height = region.height;
        cov.covered.resize(npix);
        const uint32_t* id = g.id.data();
        uint8_t* covered = cov.covered.data();
        for (size_t i = 0; i < npix; ++i) covered[i] = id[i] != 0;
    };
    coverage();
    w.depth = min_depth(g.depth.data(), size_t(region.width) * size_t(region.height));
    w.on_screen = std::isfinite(w.depth);
    if (!w.on_screen || !shrink) return {};
    w.centre = coverage_centroid(cov);
    w.radius = enclosing_radius(cov, w.centre);
    shrink_wrap(cov, w.centre, w.radius, opt.control_points, opt.shrink_step, opt.scalar_reference, w.sw,
                sc.shrink);
    if (opt.outline_fit != OutlineFit::Leaves) return {};
    outermost_points(cov, w.sw);
    w.outside = fit_to_leaves(cov, w.sw, opt.spline_samples, opt.outline_curve, opt.scalar_reference,
                              sc.inside, sc.fit);
    const raster::Rect grown =
        room_for_outline(region, w.sw.points, opt, pad, tree.camera.width, tree.camera.height, sc);
    if (grown.x == region.x && grown.y == region.y && grown.width == region.width &&
        grown.height == region.height)
        return {};
    const int64_t more =
        int64_t(grown.width) * int64_t(grown.height) - int64_t(region.width) * int64_t(region.height);
    if (Status s = raster::charge(budget, uint64_t(std::max<int64_t>(more, 0))); !s) return s;
    const int dx = region.x - grown.x, dy = region.y - grown.y;
    grow_plane(g.depth, region, grown, std::numeric_limits<float>::infinity());
    grow_plane(g.id, region, grown, 0u);
    grow_plane(g.prim, region, grown, 0u);
    grow_plane(g.b1, region, grown, 0.0f);
    grow_plane(g.b2, region, grown, 0.0f);
    g.width = grown.width;
    g.height = grown.height;
    g.origin_x = grown.x;
    g.origin_y = grown.y;
    region = grown;
    coverage();
    const glm::vec2 shift = glm::vec2(float(dx), float(dy));
    w.centre += shift;
    w.sw.centre = w.centre;
    for (glm::vec2& p : w.sw.points) p += shift;
    w.outside = fit_to_leaves(cov, w.sw, opt.spline_samples, opt.outline_curve, opt.scalar_reference,
                              sc.inside, sc.fit);
    return {};
}

// The region of a planned shape: the group's box and the control points'
// box (interpolated points may leave the group's box), with `pad`.
raster::Rect planned_region(raster::Rect box, const BlobShape& shape, int pad, int fw, int fh) {
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (const glm::vec2& p : shape.points) {
        x0 = std::min(x0, p.x);
        y0 = std::min(y0, p.y);
        x1 = std::max(x1, p.x);
        y1 = std::max(y1, p.y);
    }
    if (!(x1 >= x0)) return box;
    int bx0 = std::max(0, int(std::floor(std::max(x0, -1e6f))) - pad);
    int by0 = std::max(0, int(std::floor(std::max(y0, -1e6f))) - pad);
    int bx1 = std::min(fw, int(std::ceil(std::min(x1, 1e6f))) + pad + 1);
    int by1 = std::min(fh, int(std::ceil(std::min(y1, 1e6f))) + pad + 1);
    if (box.width > 0) {
        bx0 = std::min(bx0, box.x);
        by0 = std::min(by0, box.y);
        bx1 = std::max(bx1, box.x + box.width);
        by1 = std::max(by1, box.y + box.height);
    }
    if (bx1 <= bx0 || by1 <= by0) return raster::Rect{};
    return raster::Rect{bx0, by0, bx1 - bx0, by1 - by0};
}

// Group k's blob into `r` (its storage reused).
void render_blob(const Shared& sh, size_t k, raster::Rect region, const BlobShape* planned, Scratch& sc,
                 BlobStageTimes& times, BlobGroupPasses* passes, BlobOut& r) {
    r.visible = false;
    r.status = {};
    r.billboard.fade_under.clear();
    r.info.control_points.clear();
    r.info.missed_points = 0;
    r.info.outside_pixels = 0;
    r.pieces.clear();
    r.piece_source.clear();
    raster::ThreadPool one(1);
    auto t = Clock::now();
    const plant::LeafGroup& group = sh.scene.grouping.groups[sh.scene.leafy[k]];
    const std::vector<uint32_t>& tris = sh.scene.triangles[k];
    if (planned && !planned->visible) return;
    if (region.width <= 0) return;
    raster::GBuffer& g = sc.group;
    Wrap& w = sc.wrap;
    if (Status s = wrap_group(sh.tree, tris, sh.scene.mesh.closed_leaves, region, sh.pad, sh.opt, !planned,
                              true, sc, w, sh.budget);
        !s) {
        r.status = s;
        return;
    }
    const int W = region.width, H = region.height;
    const size_t npix = size_t(W) * size_t(H);
    CoverageMask& cov = sc.cov;
    const glm::vec2 origin(float(region.x), float(region.y));
    float depth = w.depth;
    if (planned) {
        // The shape comes from the keyframes; the pixels (the detail) are this frame's.
        depth = planned->depth;
        w.centre = planned->centre - origin;
        w.sw.points.resize(planned->points.size());
        for (size_t i = 0; i < planned->points.size(); ++i) w.sw.points[i] = planned->points[i] - origin;
        w.sw.landed.assign(planned->points.size(), 1);
        w.sw.steps.assign(planned->points.size(), 0);
        float rr = 0.0f;
        for (const glm::vec2& p : w.sw.points) rr = std::max(rr, glm::length(p - w.centre));
        w.radius = rr;
    }
    times.group_render += since(t);
    if (!planned && !w.on_screen) return; // nothing on screen

    // Shrink-wrap and outline.
    const glm::vec2 centre = w.centre;
    const float radius = w.radius;
    const ShrinkWrap& sw = w.sw;
    times.shrink_wrap += since(t);
    std::vector<glm::vec2>& poly = sc.poly;
    bspline_closed(sw.points, sh.opt.spline_samples, sh.opt.scalar_reference, sh.opt.outline_curve, poly,
                   sc.spline);
    std::vector<uint8_t>& inside = sc.inside;
    fill_polygon(poly, W, H, inside, sc.fill);
    times.spline += since(t);

    // Blob geometry: peaks, height field, mesh at the group's depth.
    std::array<glm::vec2, 3> peaks;
    if (planned)
        for (size_t i = 0; i < 3; ++i) peaks[i] = planned->peaks[i] - origin;
    else
        peaks = peak_centres(sw.points, centre);
    double mean_r = 0.0;
    for (const glm::vec2& p : sw.points) mean_r += double(glm::length(p - centre));
    mean_r /= double(std::max<size_t>(sw.points.size(), 1));
    const float sigma = std::max(1.0f, sh.opt.gaussian_width * float(mean_r));
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const glm::vec2& p : poly) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    lo = glm::max(lo - 2.0f, glm::vec2(0.0f)) + origin;
    hi = glm::min(hi + 2.0f, glm::vec2(float(W), float(H))) + origin;
    std::array<glm::vec2, 3> fpeaks{peaks[0] + origin, peaks[1] + origin, peaks[2] + origin};
    HeightField& hf = sc.hf;
    height_field(lo, hi, fpeaks, sigma, limits::kHeightFieldCells, hf);
    float vz = view_depth(sh.camera, glm::vec3(group.centre));
    if (!(vz < 0.0f)) vz = -1e-3f;
    raster::Mesh& blob = sc.blob_mesh;
    blob_mesh(hf, sh.camera, vz, sh.opt.blob_height, sh.scene.leaf_colour, blob, sc.blob_vertices);
    raster::ClipMesh& bcm = sc.blob_clip;
    raster::transform(blob, sh.camera, one, bcm);
    raster::GBuffer& bg = sc.blob;
    // The blob mesh lies over the outline's box: drawn only there (a
    // sub-rectangle gives the pixels a whole-frame draw gives), the rest of
    // the region is empty.
    raster::DrawOptions bd;
    bd.scratch = &sc.draw;
    {
        raster::Rect box = screen_rect(bcm, blob_triangles(blob, sc.blob_tris), 1);
        const int x0 = std::max(box.x, region.x), y0 = std::max(box.y, region.y);
        const int x1 = std::min(box.x + box.width, region.x + region.width);
        const int y1 = std::min(box.y + box.height, region.y + region.height);
        bd.region = x1 > x0 && y1 > y0 ? raster::Rect{x0, y0, x1 - x0, y1 - y0} : region;
    }
    // With passes to keep, the blob's G-buffer, wash and mask are kept
    // whole; otherwise they are made tile by tile, mixed at once (below).
    const bool all = passes != nullptr;
    if (all) {
        if (Status s = raster::rasterize(bcm, bd, bg, one); !s) {
            r.status = s;
            return;
        }
    }
    times.geometry += since(t);

    // The outline's ink first: where it is 1 the billboard is the ink alone.
    std::vector<float>& ink = sc.ink;
    outline_ink(poly, inside, W, H, sh.outline, ink, sh.opt.scalar_reference, &sc.outline);
    std::vector<uint8_t>& need = sc.need;
    need.resize(npix);
    for (size_t i = 0; i < npix; ++i) need[i] = uint8_t(inside[i] & uint8_t(ink[i] != 1.0f));
    times.outline += since(t);

    // Wash, mask, detail. The billboard shows the mix only inside the
    // outline and not under full ink (clip_to_outline: there the mix is
    // multiplied by 1 - ink = 0), so without passes to keep, the wash, the
    // mask and the detail are shaded only where `need`; the other pixels of
    // these images take their empty values and never reach the billboard.
    raster::ShadeOptions so;
    so.scalar_reference = sh.opt.scalar_reference;
    so.background = glm::vec4(0.0f);
    raster::ImageRGBA8 &abstract = sc.abstract, &mask = sc.mask, &detail = sc.detail;
    WashOptions wo;
    wo.only = all ? nullptr : need.data();
    wo.out = region;
    wo.scalar_reference = sh.opt.scalar_reference;
    wo.scratch = &sc.wash;
    if (all)
        shade_wash_and_mask(blob, bg, sh.scene.leaf_colour, sh.opt.scene_lights, sh.blend, abstract, mask,
                            wo);
    reshape(detail, W, H);
    if (all) {
        raster::shade_phong(sh.tree, g, sh.opt.scene_lights, so, detail, one);
    } else {
        // The group's triangles outside the outline are dropped for the
        // Phong pass (nothing reads g.prim after it but the silhouettes,
        // which must still see every leaf's neighbours: they get a copy).
        if (sh.opt.silhouettes) {
            sc.prim.resize(npix);
            for (size_t i = 0; i < npix; ++i) sc.prim[i] = need[i] ? g.prim[i] : 0u;
            std::swap(sc.prim, g.prim);
        } else {
            uint32_t* prim = g.prim.data();
            const uint8_t* in = need.data();
            for (size_t i = 0; i < npix; ++i) prim[i] = in[i] ? prim[i] : 0u;
        }
        raster::shade_phong(sh.tree, g, sh.opt.scene_lights, so, detail, one);
        if (sh.opt.silhouettes) std::swap(sc.prim, g.prim);
    }
    if (sh.opt.silhouettes)
        draw_silhouettes(g, sh.scene.mesh.triangle_element,
                         silhouette_colour(sh.scene.leaf_colour, sh.opt.silhouette_tone), detail);
    if (passes) {
        passes->detail = detail;
        flatten(passes->detail, {255, 255, 255, 255});
    }
    // Empty detail pixels take the wash. The mix is per byte, so it is made
    // only over each row's span of inside pixels, the only ones
    // clip_to_outline reads (the rest of `combined` is left as it was).
    raster::ImageRGBA8& detail_filled = detail;
    std::vector<int>&x0s = sc.span_begin, &x1s = sc.span_end;
    x0s.assign(size_t(H), 0);
    x1s.assign(size_t(H), 0);
    for (int y = 0; y < H; ++y) {
        const uint8_t* in = inside.data() + size_t(y) * size_t(W);
        int x0 = 0, x1 = W;
        while (x0 < W && !in[x0]) ++x0;
        while (x1 > x0 && !in[x1 - 1]) --x1;
        x0s[size_t(y)] = x0;
        x1s[size_t(y)] = x1;
        if (!all) continue;
        for (size_t i = size_t(y) * size_t(W) + size_t(x0), end = size_t(y) * size_t(W) + size_t(x1); i < end;
             ++i)
            if (!cov.covered[i]) std::copy_n(&abstract.pixels[i * 4], 4, &detail_filled.pixels[i * 4]);
    }
    times.shading += since(t);

    // In place over the detail: the mix reads each byte before it writes it,
    // and nothing reads the detail after (a fifth less memory per worker).
    raster::ImageRGBA8& combined = detail_filled;
    if (!all) {
        // The wash and the mask tile by tile, each pixel mixed at once (the
        // same bytes as the whole images, the fill and the mix below).
        WashMix wm;
        wm.colour = sh.scene.leaf_colour;
        wm.scene = &sh.opt.scene_lights;
        wm.blend = &sh.blend;
        wm.out = region;
        wm.need = need.data();
        wm.covered = cov.covered.data();
        wm.amount = sh.opt.detail;
        wm.detail = &detail;
        wm.scalar_reference = sh.opt.scalar_reference;
        wm.scratch = &sc.wash;
        if (Status s = wash_and_mix(bcm, blob, bd, wm, one); !s) {
            r.status = s;
            return;
        }
        for (int y = 0; y < H; ++y) mix_unshaded(wm, y, x0s[size_t(y)], x1s[size_t(y)]);
    }
    for (int y = 0; all && y < H; ++y) {
        const size_t at = (size_t(y) * size_t(W) + size_t(x0s[size_t(y)])) * 4;
        const size_t bytes = size_t(x1s[size_t(y)] - x0s[size_t(y)]) * 4;
        if (sh.opt.scalar_reference)
            combine_scalar(&abstract.pixels[at], &mask.pixels[at], &detail_filled.pixels[at], sh.opt.detail,
                           &combined.pixels[at], bytes);
        else
            combine_simd(&abstract.pixels[at], &mask.pixels[at], &detail_filled.pixels[at], sh.opt.detail,
                         &combined.pixels[at], bytes);
    }
    times.combine += since(t);

    r.billboard.id = group.id;
    r.billboard.depth = depth;
    {
        const glm::vec4 c = sh.camera.view_proj() * glm::vec4(glm::vec3(group.centre), 1.0f);
        r.billboard.centre_depth = c.w > 0.0f ? c.z / c.w * 0.5f + 0.5f : depth;
    }
    // Kept to the drawn pixels' box until the composite (the passes show
    // the whole region).
    raster::Rect crop;
    clip_to_outline(combined, inside, ink, sh.ink_colour, r.billboard.image, &r.billboard.span_begin,
                    &r.billboard.span_end, all ? nullptr : &crop);
    r.billboard.region =
        all ? region : raster::Rect{region.x + crop.x, region.y + crop.y, crop.width, crop.height};
    if (planned && planned->alpha < 1.0f) // fading in or out
        for (size_t i = 3; i < r.billboard.image.pixels.size(); i += 4)
            r.billboard.image.pixels[i] =
                raster::to_u8(float(r.billboard.image.pixels[i]) / 255.0f * planned->alpha);
    times.outline += since(t);

    r.visible = true;
    r.info.id = group.id;
    r.info.region = region;
    r.info.depth = depth;
    r.info.outside_pixels = planned ? 0 : w.outside;
    for (size_t i = 0; i < sw.points.size(); ++i) {
        r.info.control_points.push_back(sw.points[i] + origin);
        if (!sw.landed[i]) ++r.info.missed_points;
    }
    if (sh.opt.attach_branches && !sh.scene.segments.empty()) {
        attached_pieces(sh.scene, k, sh.opt.structure_level, sh.camera, region, inside, r.pieces,
                        r.piece_source, &sc.pieces);
        times.attach += since(t);
    }

    if (passes) {
        passes->id = group.id;
        passes->region = region;
        raster::ShadeOptions white;
        white.background = glm::vec4(1.0f);
        raster::shade_ids(g, white, passes->group);
        passes->shrink = raster::ImageRGBA8(W, H);
        raster::shade_flat(g, glm::vec4(0.55f, 0.6f, 0.55f, 1.0f), white, passes->shrink);
        for (int i = 0; i < int(sw.points.size()); ++i) {
            const glm::vec2 s0 = start_point(centre, radius, i, int(sw.points.size()));
            draw_line(passes->shrink, s0, sw.points[size_t(i)], {200, 200, 200, 255});
        }
        for (size_t i = 0; i < poly.size(); ++i)
            draw_line(passes->shrink, poly[i], poly[(i + 1) % poly.size()], {30, 60, 220, 255});
        for (size_t i = 0; i < sw.points.size(); ++i)
            draw_dot(passes->shrink, sw.points[i], 2,
                     sw.landed[i] ? Rgba8{220, 30, 30, 255} : Rgba8{240, 160, 0, 255});
        draw_dot(passes->shrink, centre, 2, {0, 0, 0, 255});
        passes->peaks = raster::ImageRGBA8(W, H);
        fill_image(passes->peaks, {255, 255, 255, 255});
        for (size_t i = 0; i < inside.size(); ++i)
            if (inside[i]) std::copy_n(&mask.pixels[i * 4], 4, &passes->peaks.pixels[i * 4]);
        const int n = hf.cells + 1;
        auto gp = [&](int i, int j) {
            return glm::vec2(hf.lo.x + (hf.hi.x - hf.lo.x) * float(i) / float(hf.cells),
                             hf.lo.y + (hf.hi.y - hf.lo.y) * float(j) / float(hf.cells)) -
                   origin;
        };
        for (int j = 0; j < n; ++j) draw_line(passes->peaks, gp(0, j), gp(hf.cells, j), {170, 170, 200, 255});
        for (int i = 0; i < n; ++i) draw_line(passes->peaks, gp(i, 0), gp(i, hf.cells), {170, 170, 200, 255});
        for (size_t i = 0; i < poly.size(); ++i)
            draw_line(passes->peaks, poly[i], poly[(i + 1) % poly.size()], {30, 60, 220, 255});
        const Rgba8 pc[3] = {{220, 30, 30, 255}, {30, 160, 30, 255}, {30, 30, 220, 255}};
        for (size_t i = 0; i < sw.points.size(); ++i)
            draw_dot(passes->peaks, sw.points[i], 1, pc[(3 * i) / sw.points.size()]);
        for (int i = 0; i < 3; ++i) draw_dot(passes->peaks, peaks[size_t(i)], 3, pc[i]);
        side_view(blob, sh.camera, W, H, passes->side);
        passes->abstract = abstract;
        passes->mask = mask;
        passes->billboard = r.billboard.image;
        flatten(passes->billboard, {255, 255, 255, 255});
    }
}

// The outline widths for this frame: BlobOptions::outline_reference.
std::pair<float, float> frame_outline_widths(const BlobOptions& o, const raster::Camera& camera) {
    const float scale = o.outline_reference > 0.0f
                            ? float(std::min(camera.width, camera.height)) / o.outline_reference
                            : 1.0f;
    return {std::min(o.outline_width * scale, limits::kMaxOutlineWidth),
            std::min(o.outline_wide_width * scale, limits::kMaxOutlineWidth)};
}

} // namespace

Status validate_blob_options(const BlobOptions& o) {
    if (o.control_points < 3 || o.control_points > limits::kMaxControlPoints)
        return bad("control points: expected 3 to " + std::to_string(limits::kMaxControlPoints) + ", got " +
                   std::to_string(o.control_points));
    if (!(o.shrink_step > 0.0f && o.shrink_step < 1.0f))
        return bad("shrink step: expected a number in (0, 1), got " + std::to_string(o.shrink_step));
    if (o.spline_samples < 1 || o.spline_samples > limits::kMaxSplineSamples)
        return bad("spline samples: expected 1 to " + std::to_string(limits::kMaxSplineSamples) + ", got " +
                   std::to_string(o.spline_samples));
    if (!(o.gaussian_width > 0.0f && o.gaussian_width <= 10.0f))
        return bad("gaussian width: expected a number in (0, 10], got " + std::to_string(o.gaussian_width));
    if (!(o.blob_height >= 0.0f && o.blob_height <= 100.0f))
        return bad("blob height: expected a number in [0, 100], got " + std::to_string(o.blob_height));
    if (!(o.outline_width >= 0.0f && o.outline_width <= limits::kMaxOutlineWidth) ||
        !(o.outline_wide_width >= 0.0f && o.outline_wide_width <= limits::kMaxOutlineWidth))
        return bad("outline widths: expected 0 to " + std::to_string(int(limits::kMaxOutlineWidth)) +
                   " pixels");
    if (!(o.outline_reference >= 0.0f && o.outline_reference <= 16384.0f))
        return bad("outline reference: expected 0 to 16384 pixels, got " +
                   std::to_string(o.outline_reference));
    if (o.outline_fit != OutlineFit::Paper && o.outline_fit != OutlineFit::Leaves)
        return bad("outline fit: expected paper or leaves, got " + std::to_string(int(o.outline_fit)));
    if (o.outline_curve != OutlineCurve::BSpline && o.outline_curve != OutlineCurve::ThroughPoints)
        return bad("outline curve: expected bspline or through-points, got " +
                   std::to_string(int(o.outline_curve)));
    if (!(o.outline_mix >= 0.0f && o.outline_mix <= 1.0f))
        return bad("outline mix: expected a number in [0, 1], got " + std::to_string(o.outline_mix));
    if (!(o.detail >= 0.0f && o.detail <= 1.0f))
        return bad("detail: expected a number in [0, 1], got " + std::to_string(o.detail));
    if (!(o.silhouette_tone >= -1.0f && o.silhouette_tone <= 1.0f))
        return bad("silhouette tone: expected a number in [-1, 1], got " + std::to_string(o.silhouette_tone));
    if (!finite3(o.outline_color) || !std::isfinite(o.outline_direction.x) ||
        !std::isfinite(o.outline_direction.y))
        return bad("outline colour and direction: expected finite numbers");
    if (!finite3(o.blend_light.direction) || glm::length(o.blend_light.direction) == 0.0f ||
        !std::isfinite(o.blend_light.strength) || !std::isfinite(o.blend_light.diffuse) ||
        !std::isfinite(o.blend_light.ambient))
        return bad("blend light: expected a nonzero direction and finite shares");
    if (o.scene_lights.lights.size() > size_t(raster::limits::kMaxLights))
        return make_error(ErrorKind::LimitExceeded,
                          "scene lights: at most " + std::to_string(raster::limits::kMaxLights) + ", got " +
                              std::to_string(o.scene_lights.lights.size()));
    return {};
}

Result<BlobFrame> render_blobs(const plant::TreeModel& model, const BlobOptions& options,
                               const raster::Camera& camera, raster::ThreadPool& pool, BlobPasses* passes) {
    if (Status s = validate_blob_options(options); !s) return s.error();
    auto scene = build_blob_scene(model, options);
    if (!scene) return scene.error();
    return render_blobs(scene.value(), options, camera, pool, passes);
}

// What a workspace keeps (render_blobs.hpp BlobWorkspace).
struct BlobWorkspace::Kept {
    raster::ClipMesh tree; // the scene's mesh through the camera
    raster::LightSet blend;
    raster::GBuffer structure; // the structure's G-buffer (then its depth with the attached branches)
    StructureScratch structure_scratch;
    AttachScratch attach;
    std::vector<raster::Rect> regions;
    std::vector<uint32_t> order_of_work;
    std::vector<BlobOut> outs; // per group
    std::vector<BlobStageTimes> worker_times;
    std::vector<Scratch> scratch; // per worker
    std::vector<Billboard> billboards;
    std::vector<uint32_t> billboard_group; // billboard -> leafy index
    std::vector<int64_t> billboard_of;     // leafy index -> billboard
    std::vector<plant::Segment> pieces;
    std::vector<uint32_t> piece_source, piece_object;
    std::vector<float> push_depth;
    std::vector<size_t> order;
    std::vector<size_t> most; // equalize's
};

BlobWorkspace::BlobWorkspace() = default;
BlobWorkspace::~BlobWorkspace() = default;
BlobWorkspace::BlobWorkspace(BlobWorkspace&&) noexcept = default;
BlobWorkspace& BlobWorkspace::operator=(BlobWorkspace&&) noexcept = default;

Result<BlobFrame> render_blobs(const BlobScene& scene, const BlobOptions& options,
                               const raster::Camera& camera, raster::ThreadPool& pool, BlobPasses* passes,
                               raster::WorkBudget* budget, const FramePlan* plan, CompositeTrace* trace) {
    BlobFrame frame;
    BlobRenderOptions how;
    how.passes = passes;
    how.budget = budget;
    how.plan = plan;
    how.trace = trace;
    if (Status s = render_blobs_into(scene, options, camera, pool, frame, how); !s) return s.error();
    return frame;
}

Status render_blobs_into(const BlobScene& scene, const BlobOptions& options, const raster::Camera& camera,
                         raster::ThreadPool& pool, BlobFrame& frame, const BlobRenderOptions& how) {
    BlobPasses* const passes = how.passes;
    raster::WorkBudget* const budget = how.budget;
    const FramePlan* const plan = how.plan;
    if (Status s = validate_blob_options(options); !s) return s;
    if (plan && plan->shapes.size() != scene.leafy.size())
        return make_error(ErrorKind::Internal, "frame plan: " + std::to_string(plan->shapes.size()) +
                                                   " shapes for " + std::to_string(scene.leafy.size()) +
                                                   " groups");
    auto t0 = Clock::now(), t = t0;
    std::optional<BlobWorkspace> own;
    BlobWorkspace& workspace = how.workspace ? *how.workspace : own.emplace();
    if (!workspace.kept) workspace.kept = std::make_unique<BlobWorkspace::Kept>();
    BlobWorkspace::Kept& ws = *workspace.kept;
    raster::ImageRGBA8& image = how.image ? *how.image : frame.image;
    if (how.image) frame.image = {};
    frame.times = {};
    raster::ClipMesh& tree = ws.tree;
    raster::transform(scene.mesh.mesh, camera, pool, tree);
    if (!tree.status) return tree.status;

    blend_lights(options.blend_light, camera, ws.blend);
    Shared sh{scene, options, camera, tree, ws.blend, {}, {}, budget};
    std::tie(sh.outline.thin, sh.outline.wide) = frame_outline_widths(options, camera);
    glm::vec2 dir(options.outline_direction.x, -options.outline_direction.y);
    const float dl = glm::length(dir);
    sh.outline.direction = dl > 0.0f ? dir / dl : glm::vec2(0.0f);
    sh.ink_colour = scene.leaf_colour + (options.outline_color - scene.leaf_colour) * options.outline_mix;

    // Structure branches, z-buffered into the frame (only their screen box
    // is drawn and shaded; the rest of the frame is the background). It needs
    // nothing of the blobs, so it is one more job beside them (the first),
    // drawn on one thread like a blob.
    raster::GBuffer& sg = ws.structure;
    sg.reshape(0, 0); // none until drawn (its storage kept)
    sg.origin_x = sg.origin_y = 0;
    // Screen boxes from the clip-space positions as they are read: a table
    // of every vertex's screen position would hold 16 bytes a vertex for
    // the whole frame and save no work (a leaf's vertices are one group's).
    const raster::Rect structure_region = screen_rect(tree, scene.structure_triangles, 1);
    Status structure_status;
    double structure_seconds = since(t);
    auto render_structure = [&] {
        auto ts = Clock::now();
        raster::ThreadPool one(1);
        structure_status = draw_structure(tree, scene.structure_triangles, structure_region,
                                          options.scene_lights, options.background, options.scalar_reference,
                                          sg, image, one, budget, &ws.structure_scratch);
        if (passes) passes->structure = image;
        structure_seconds += since(ts);
    };

    // Each group's rectangle: its triangles' screen box plus room for the
    // outline. The largest go first, so the last blob a worker takes is a
    // small one and the workers finish together (the bytes do not depend on
    // the order: each blob has its own output).
    const size_t n = scene.leafy.size();
    const int pad = int(std::ceil(sh.outline.wide)) + 3;
    sh.pad = pad;
    std::vector<raster::Rect>& regions = ws.regions;
    std::vector<uint32_t>& order_of_work = ws.order_of_work;
    regions.assign(n, raster::Rect{});
    order_of_work.resize(n);
    pool.run(uint32_t(n), [&](uint32_t k, int) {
        regions[k] = screen_rect(tree, scene.triangles[k], pad);
        if (plan && plan->shapes[k].visible)
            regions[k] = planned_region(regions[k], plan->shapes[k], pad, camera.width, camera.height);
    });
    for (size_t k = 0; k < n; ++k) order_of_work[k] = uint32_t(k);
    auto area = [&](uint32_t k) { return int64_t(regions[k].width) * int64_t(regions[k].height); };
    // Each group's per-pixel passes (coverage, shrink-wrap, outline, wash,
    // detail, combine, billboard) visit its rectangle: charged before any runs.
    uint64_t group_pixels = 0;
    for (size_t k = 0; k < n; ++k) group_pixels += uint64_t(std::max<int64_t>(area(uint32_t(k)), 0));
    if (Status s = raster::charge(budget, group_pixels); !s) return s;
    // Largest first, equal areas in group order (a stable sort's order,
    // without its buffer).
    std::sort(order_of_work.begin(), order_of_work.end(), [&](uint32_t a, uint32_t b) {
        const int64_t sa = area(a), sb = area(b);
        return sa != sb ? sa > sb : a < b;
    });
    std::vector<BlobOut>& outs = ws.outs;
    outs.resize(n);
    std::vector<BlobStageTimes>& worker_times = ws.worker_times;
    worker_times.assign(size_t(pool.size()), BlobStageTimes{});
    std::vector<Scratch>& scratch = ws.scratch;
    if (scratch.size() < size_t(pool.size())) scratch.resize(size_t(pool.size()));
    std::vector<BlobGroupPasses> group_passes(passes ? n : 0);
    pool.run(uint32_t(n + 1), [&](uint32_t j, int worker) {
        if (j == 0) return render_structure();
        const uint32_t k = order_of_work[j - 1];
        render_blob(sh, k, regions[k], plan ? &plan->shapes[k] : nullptr, scratch[size_t(worker)],
                    worker_times[size_t(worker)], passes ? &group_passes[k] : nullptr, outs[k]);
    });
    equalize(scratch, ws.most);
    if (!structure_status) return structure_status;
    frame.times.structure = structure_seconds;
    // The visible groups' billboards, moved here to be composited (and back
    // to their groups after, so their storage is kept).
    std::vector<Billboard>& billboards = ws.billboards;
    std::vector<uint32_t>& billboard_group = ws.billboard_group;
    std::vector<int64_t>& billboard_of = ws.billboard_of;
    billboards.clear();
    billboard_group.clear();
    billboard_of.assign(n, -1);
    // The groups' own branches (attach.hpp), in group order, with the group's
    // id and, per id, its billboard's depth.
    std::vector<plant::Segment>& pieces = ws.pieces;
    std::vector<uint32_t>&piece_source = ws.piece_source, &piece_object = ws.piece_object;
    std::vector<float>& push_depth = ws.push_depth;
    pieces.clear();
    piece_source.clear();
    piece_object.clear();
    push_depth.clear();
    for (size_t k = 0; k < n; ++k) {
        if (!outs[k].status) return outs[k].status;
        if (!outs[k].visible) continue;
        if (!outs[k].pieces.empty()) {
            const uint32_t id = outs[k].billboard.id;
            if (push_depth.size() <= id) push_depth.resize(size_t(id) + 1, 0.0f);
            push_depth[id] = outs[k].billboard.depth;
            pieces.insert(pieces.end(), outs[k].pieces.begin(), outs[k].pieces.end());
            piece_source.insert(piece_source.end(), outs[k].piece_source.begin(), outs[k].piece_source.end());
            piece_object.resize(pieces.size(), id);
        }
        billboard_of[k] = int64_t(billboards.size());
        billboards.push_back(std::move(outs[k].billboard));
        billboard_group.push_back(uint32_t(k));
        if (passes) passes->groups.push_back(std::move(group_passes[k]));
    }
    // Back to their groups on every way out from here.
    struct GiveBack {
        std::vector<Billboard>& billboards;
        const std::vector<uint32_t>& group;
        std::vector<BlobOut>& outs;
        ~GiveBack() {
            for (size_t j = 0; j < billboards.size(); ++j)
                outs[group[j]].billboard = std::move(billboards[j]);
            billboards.clear();
        }
    } give_back{billboards, billboard_group, outs};
    for (const BlobStageTimes& w : worker_times) {
        frame.times.group_render += w.group_render;
        frame.times.shrink_wrap += w.shrink_wrap;
        frame.times.spline += w.spline;
        frame.times.geometry += w.geometry;
        frame.times.shading += w.shading;
        frame.times.combine += w.combine;
        frame.times.outline += w.outline;
        frame.times.attach += w.attach;
    }
    since(t);
    if (!pieces.empty()) {
        if (Status s = draw_attached(scene, pieces, piece_source, piece_object, push_depth, camera, options,
                                     sg, image, pool, budget, &ws.attach);
            !s)
            return s;
        if (passes) passes->structure = image;
        frame.times.attach += since(t);
    }
    // The structure's depth (with the attached branches), if any.
    const raster::GBuffer* structure_depth = sg.width > 0 && sg.height > 0 ? &sg : nullptr;
    std::vector<size_t>& order = ws.order;
    if (plan) {
        // The animation's order and cross-fades.
        order.clear();
        for (uint32_t k : plan->order)
            if (k < n && billboard_of[k] >= 0) order.push_back(size_t(billboard_of[k]));
        if (order.size() != billboards.size())
            return make_error(ErrorKind::Internal, "frame plan: the order misses a visible blob");
        for (const BlobFade& f : plan->fades)
            if (f.front < n && f.under < n && billboard_of[f.front] >= 0 && billboard_of[f.under] >= 0)
                billboards[size_t(billboard_of[f.front])].fade_under.push_back(
                    {uint32_t(billboard_of[f.under]), f.s});
    } else {
        painter_order(billboards, order);
    }
    composite(billboards, order, structure_depth, image, pool);
    if (how.trace)
        trace_composite(billboards, order, structure_depth, camera.width, camera.height, *how.trace, pool);
    // The blobs' infos in painter's order (copied over the kept ones, whose
    // storage is reused).
    frame.blobs.resize(order.size());
    for (size_t i = 0; i < order.size(); ++i) frame.blobs[i] = outs[billboard_group[order[i]]].info;
    frame.times.composite = since(t);
    frame.times.total = std::chrono::duration<double>(Clock::now() - t0).count();
    return {};
}

Result<std::vector<BlobShape>> blob_shapes(const BlobScene& scene, const BlobOptions& options,
                                           const raster::Camera& camera, raster::ThreadPool& pool,
                                           raster::WorkBudget* budget) {
    if (Status s = validate_blob_options(options); !s) return s.error();
    const raster::ClipMesh tree = raster::transform(scene.mesh.mesh, camera, pool);
    if (!tree.status) return tree.status.error();
    const size_t n = scene.leafy.size();
    const int pad = int(std::ceil(frame_outline_widths(options, camera).second)) + 3; // render_blobs' regions
    std::vector<BlobShape> out(n);
    std::vector<Status> status(n);
    std::vector<Scratch> scratch(size_t(pool.size()));
    pool.run(uint32_t(n), [&](uint32_t k, int worker) {
        raster::Rect region = screen_rect(tree, scene.triangles[k], pad);
        BlobShape& b = out[k];
        b.id = scene.grouping.groups[scene.leafy[k]].id;
        if (region.width <= 0) return;
        Wrap w;
        status[k] = wrap_group(tree, scene.triangles[k], scene.mesh.closed_leaves, region, pad, options, true,
                               false, scratch[size_t(worker)], w, budget);
        if (!status[k] || !w.on_screen) return;
        const glm::vec2 origin(float(region.x), float(region.y));
        const auto peaks = peak_centres(w.sw.points, w.centre);
        b.visible = true;
        b.depth = w.depth;
        b.centre = w.centre + origin;
        for (const glm::vec2& p : w.sw.points) b.points.push_back(p + origin);
        for (size_t i = 0; i < 3; ++i) b.peaks[i] = peaks[i] + origin;
    });
    for (const Status& s : status)
        if (!s) return s.error();
    return out;
}

} // namespace canopy::npr::blobs
