// The group drawn alone and shrink-wrapped (Dudley & Grimm §4.2, Fig. 4 a-c)
// for render_blob.cpp and blob_shapes: its coverage, nearest depth and (for
// the detail) its shaded tiles, kept tile by tile or in a G-buffer, then the
// shrink-wrap and the outline's fit (npr/blobs/blob_work.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "npr/blobs/attach.hpp"
#include "npr/blobs/blob_work.hpp"
#include "npr/blobs/detail.hpp"
#include "npr/blobs/grow_plane.hpp"
#include "npr/blobs/limits.hpp"
#include "npr/common/draw.hpp"
#include "raster/limits.hpp"
#include "raster/samples.hpp"
#include "raster/shade.hpp"

namespace canopy::npr::blobs::work {
namespace {

// The smallest of n depths, as a one-by-one std::min fold gives it. The
// rasterizer never stores a NaN depth (empty pixels hold +inf), so the fold
// is a minimum in float order, found here on integer keys (which order like
// the floats and vectorise); only -0 and +0, equal as floats, tell the fold's
// order apart: it keeps the first zero, so a zero result is looked up.
// A depth's integer key, ordered as the floats are (-0 just below +0).
int32_t depth_key(const float* d) {
    int32_t b;
    std::memcpy(&b, d, 4);
    return b ^ ((b >> 31) & 0x7fffffff);
}
// The depth of a key (the mapping is its own inverse).
float key_depth(int32_t key) {
    const int32_t bits = key ^ ((key >> 31) & 0x7fffffff);
    float r;
    std::memcpy(&r, &bits, 4);
    return r;
}

float min_depth(const float* d, size_t n) {
    int32_t m = std::numeric_limits<int32_t>::max();
    for (size_t i = 0; i < n; ++i) {
        const int32_t key = depth_key(d + i);
        m = key < m ? key : m;
    }
    if (n == 0) return std::numeric_limits<float>::infinity();
    const float r = key_depth(m);
    if (r == 0.0f)
        for (size_t i = 0; i < n; ++i)
            if (d[i] == 0.0f) return d[i];
    return r;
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

// A group render kept tile by tile without a G-buffer (GroupKeep): the
// coverage (id != 0, as from the G-buffer), the smallest depth as min_depth
// over the G-buffer gives it, and with `detail`/`prim` the tiles' colours and
// prims. The draw runs on one thread, so the tiles come one at a time.
struct KeptTiles {
    size_t width = 0; // the region's
    uint8_t* covered = nullptr;
    uint8_t* detail = nullptr;
    uint32_t* prim = nullptr;
    // The smallest depth key (min_depth's) and the first zero depth in row
    // order, which min_depth returns when the smallest depth is zero.
    mutable int32_t key = std::numeric_limits<int32_t>::max();
    mutable size_t zero_at = std::numeric_limits<size_t>::max();
    mutable float zero = 0.0f;

    void take(const raster::TileView& t, const uint8_t* rgba, size_t rgba_stride) const {
        for (int y = 0; y < t.height; ++y) {
            const size_t at = size_t(t.y + y) * width + size_t(t.x);
            if (!t.prim) {
                std::memset(covered + at, 0, size_t(t.width));
                if (detail) std::memset(detail + at * 4, 0, size_t(t.width) * 4);
                if (prim) std::fill_n(prim + at, size_t(t.width), 0u);
                continue;
            }
            const size_t row = size_t(y) * t.stride;
            const uint32_t* p = t.prim + row;
            const uint32_t* id = t.id + row;
            const float* d = t.depth + row;
            uint8_t* c = covered + at;
            int32_t m = std::numeric_limits<int32_t>::max();
            for (int x = 0; x < t.width; ++x) {
                // id and depth mean something only where prim != 0.
                c[x] = uint8_t(uint8_t(p[x] != 0) & uint8_t(id[x] != 0));
                const int32_t k = p[x] != 0 ? depth_key(d + x) : std::numeric_limits<int32_t>::max();
                m = k < m ? k : m;
            }
            key = m < key ? m : key;
            if (m <= 0 && m >= -1) // a zero of either sign in this row
                for (int x = 0; x < t.width; ++x)
                    if (p[x] != 0 && d[x] == 0.0f && at + size_t(x) < zero_at) {
                        zero_at = at + size_t(x);
                        zero = d[x];
                    }
            if (detail && rgba)
                std::memcpy(detail + at * 4, rgba + size_t(y) * rgba_stride, size_t(t.width) * 4);
            if (prim) std::copy_n(p, size_t(t.width), prim + at);
        }
    }
    float depth() const {
        if (key == std::numeric_limits<int32_t>::max()) return std::numeric_limits<float>::infinity();
        const float r = key_depth(key);
        return r == 0.0f ? zero : r;
    }
};

struct KeptShaded final : raster::ShadedTileConsumer {
    const KeptTiles* kept;
    void consume(const raster::ShadedTile& t) const override { kept->take(t.g, t.rgba, t.rgba_stride); }
};
struct KeptPlain final : raster::TileConsumer {
    const KeptTiles* kept;
    void consume(const raster::TileView& t) const override { kept->take(t, nullptr, 0); }
};

// The group drawn tile by tile into sc.cov (and sc.detail, sc.prim) with
// group_render's draw options; the smallest depth into `depth`.
Status render_kept(const raster::ClipMesh& tree, const std::vector<uint32_t>& tris, bool closed,
                   raster::Rect region, const GroupKeep& keep, Scratch& sc, float& depth,
                   raster::WorkBudget* budget, bool scalar_reference) {
    raster::ThreadPool one(1);
    const size_t npix = size_t(region.width) * size_t(region.height);
    sc.cov.width = region.width;
    sc.cov.height = region.height;
    sc.cov.covered.resize(npix);
    KeptTiles kept;
    kept.width = size_t(region.width);
    kept.covered = sc.cov.covered.data();
    if (keep.lights) {
        reshape(sc.detail, region.width, region.height);
        kept.detail = sc.detail.pixels.data();
    }
    if (keep.lights && keep.prim) {
        sc.prim.resize(npix);
        kept.prim = sc.prim.data();
    }
    const bool multisampled = keep.lights && keep.samples > 1;
    if (multisampled) kept.detail = nullptr; // drawn apart, below
    raster::DrawOptions d;
    d.scratch = &sc.draw;
    d.scalar_reference = scalar_reference;
    d.barycentrics = keep.lights != nullptr;
    d.cull = closed ? raster::Cull::Back : raster::Cull::None;
    d.budget = budget;
    d.region = region;
    d.triangles = tris;
    Status s;
    if (multisampled) {
        KeptPlain c;
        c.kept = &kept;
        d.barycentrics = false;
        if (keep.shape)
            s = raster::rasterize_tiles(tree, d, c, one);
        else
            std::fill(sc.cov.covered.begin(), sc.cov.covered.end(), uint8_t(0));
        if (s) {
            d.samples = keep.samples;
            s = raster::render_phong(tree, d, *keep.lights, keep.so, sc.detail, one);
        }
    } else if (keep.lights) {
        KeptShaded c;
        c.kept = &kept;
        s = raster::render_phong_tiles(tree, d, *keep.lights, keep.so, c, one);
    } else {
        KeptPlain c;
        c.kept = &kept;
        s = raster::rasterize_tiles(tree, d, c, one);
    }
    depth = kept.depth();
    return s;
}

} // namespace

// Group render (into sc.cov and what `keep` says) and, with `shrink`, the
// shrink-wrap and the fit (blob_work.hpp).
Status wrap_group(const raster::ClipMesh& tree, const std::vector<uint32_t>& tris, bool closed,
                  raster::Rect& region, int pad, const BlobOptions& opt, bool shrink, const GroupKeep& keep,
                  Scratch& sc, Wrap& w, raster::WorkBudget* budget) {
    raster::ThreadPool one(1);
    w.on_screen = false;
    w.centre = glm::vec2(0.0f);
    w.radius = 0.0f;
    w.outside = 0;
    w.sw.centre = glm::vec2(0.0f);
    w.sw.radius = 0.0f;
    raster::GBuffer& g = sc.group;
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
    if (keep.gbuffer) {
        if (Status s = group_render(tree, tris, region, g, one, budget, closed, keep.barycentrics, &sc.draw,
                                    opt.scalar_reference);
            !s)
            return s;
        coverage();
        w.depth = min_depth(g.depth.data(), size_t(region.width) * size_t(region.height));
    } else if (Status s =
                   render_kept(tree, tris, closed, region, keep, sc, w.depth, budget, opt.scalar_reference);
               !s) {
        return s;
    }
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
    if (Status s = raster::charge(budget, uint64_t(std::max<int64_t>(more, 0)) * uint64_t(keep.samples)); !s)
        return s;
    const int dx = region.x - grown.x, dy = region.y - grown.y;
    if (keep.gbuffer) {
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
    } else {
        grow_plane(cov.covered, region, grown, uint8_t(0));
        cov.width = grown.width;
        cov.height = grown.height;
        if (keep.lights) {
            grow_plane(sc.detail.pixels, region, grown, uint8_t(0), 4);
            sc.detail.width = grown.width;
            sc.detail.height = grown.height;
        }
        if (keep.lights && keep.prim) grow_plane(sc.prim, region, grown, 0u);
        region = grown;
    }
    const glm::vec2 shift = glm::vec2(float(dx), float(dy));
    w.centre += shift;
    w.sw.centre = w.centre;
    for (glm::vec2& p : w.sw.points) p += shift;
    w.outside = fit_to_leaves(cov, w.sw, opt.spline_samples, opt.outline_curve, opt.scalar_reference,
                              sc.inside, sc.fit);
    return {};
}

} // namespace canopy::npr::blobs::work
