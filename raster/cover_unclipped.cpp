// Set-up and coverage fused for the common triangle (no clipping), in one
// tile. Most triangles of a dense mesh cover a few pixels or none: their box
// in the tile is walked with exact integer edge values first, and the float
// set-up (1/area, the planes) is done only when a pixel centre is inside.
// Every value is computed with the operations of emit() and cover_scalar()
// in their order, so the bytes are theirs.
//
// Compiled once per SIMD target (the loop over a tile's triangles is
// dispatched once per tile and chunk), so the stamp kernel is inlined into
// the set-up of each triangle instead of called through a dispatch table.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/cover_unclipped.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include <algorithm>
#include <utility>

#include "raster/cover_stamp-inl.h"
#include "raster/pipeline.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::raster::detail {
namespace HWY_NAMESPACE {
namespace {

// Boxes (in the tile) of at most this many pixels take the scalar walk.
constexpr int kSmallBox = 12;

struct Vert {
    int64_t x, y;
    float z, inv_w;
};

// What a triangle's set-up shares between the samples of a multisampled
// draw: its vertices (in sub-pixels of the frame, not yet of the region),
// area, winding and material. Nothing here depends on the origin.
struct Prepared {
    Vert v[3];
    int64_t area; // > 0, after the swap
    bool front;
    int o1, o2; // original vertex order after the swap (emit's v[]): 0, then 1 and 2 or 2 and 1
    uint16_t material;
    bool cutout;
    int64_t minx, maxx, miny, maxy; // the vertices' box
    // Made on first need and kept for the other samples.
    bool ready = false;
    Planes planes{};
    uint32_t object = 0;
};

// A prepared triangle's edges at the origin (0, 0): a sample's are these with
// the constant term shifted (CoverPrepared), the same integers its own
// vertices would give, so a multisampled draw makes them once.
struct Edges {
    int64_t ea[3], eb[3], ec[3], et[3];
    PlaneInputs pin;
    uint32_t prim;
    bool small_span;
};

// The planes and object of a prepared triangle, made once.
HWY_INLINE const Planes& PlanesOf(const Mesh& mesh, uint32_t tri, const PlaneInputs& pin, Prepared& p) {
    if (!p.ready) {
        p.planes = make_planes(pin);
        p.object = mesh.object_of(tri);
        p.ready = true;
    }
    return p.planes;
}

// False when the triangle has no area or is culled: it covers nothing at
// any origin.
HWY_INLINE bool Prepare(const DrawContext& dc, uint32_t tri, Prepared& p) {
    const ClipMesh& cm = *dc.cm;
    const Mesh& mesh = *cm.mesh;
    const uint32_t* idx = &mesh.indices[size_t(tri) * 3];
    for (int i = 0; i < 3; ++i) {
        const ClipMesh::Screen& s = cm.screen[idx[i]];
        p.v[i] = {s.x, s.y, s.z, s.inv_w};
    }
    const Vert* v = p.v;
    // A difference of differences: the same integer relative to any origin.
    int64_t area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area == 0) return false;
    p.front = area < 0;
    if ((dc.opt.cull == Cull::Back && !p.front) || (dc.opt.cull == Cull::Front && p.front)) return false;
    p.o1 = 1;
    p.o2 = 2;
    if (area < 0) {
        std::swap(p.o1, p.o2);
        area = -area;
    }
    p.area = area;
    p.minx = std::min({v[0].x, v[1].x, v[2].x});
    p.maxx = std::max({v[0].x, v[1].x, v[2].x});
    p.miny = std::min({v[0].y, v[1].y, v[2].y});
    p.maxy = std::max({v[0].y, v[1].y, v[2].y});
    p.material = mesh.material_of(tri);
    p.cutout = false;
    if (dc.cutouts) {
        const Material& m = mesh.materials[p.material];
        p.cutout = m.alpha_cutoff > 0.0f && m.texture >= 0;
    }
    return true;
}

// Edge k is opposite vertex k (emit's loop).
HWY_INLINE void MakeEdges(uint32_t tri, const Prepared& pr, Edges& ed) {
    const Vert* pv[3] = {&pr.v[0], &pr.v[pr.o1], &pr.v[pr.o2]};
    for (int k = 0; k < 3; ++k) {
        const Vert& a = *pv[(k + 1) % 3];
        const Vert& b = *pv[(k + 2) % 3];
        const int64_t dx = b.x - a.x, dy = b.y - a.y;
        ed.ea[k] = -dy;
        ed.eb[k] = dx;
        ed.ec[k] = dy * a.x - dx * a.y;
        ed.et[k] = ((dy == 0 && dx > 0) || dy < 0) ? 0 : 1;
    }
    PlaneInputs& pin = ed.pin;
    for (int k = 0; k < 3; ++k) {
        pin.z[k] = pv[k]->z;
        pin.inv_w[k] = pv[k]->inv_w;
    }
    pin.o1 = pr.o1;
    pin.o2 = pr.o2;
    pin.area = pr.area;
    ed.prim = (tri + 1) | (pr.front ? 0u : kBackFaceBit);
    // Within 64 pixels a side every edge value fits int32 lanes (|E| <
    // 2^30 with the vector overrun, see fits_int32).
    const int64_t span = int64_t(64) * limits::kSubpixel;
    ed.small_span = pr.maxx - pr.minx <= span && pr.maxy - pr.miny <= span;
}

// The pixels whose centres lie in a prepared triangle's vertex box at dc's
// origin, cut to the writable box (inclusive; empty when x0 > x1 or y0 > y1).
HWY_INLINE PixelBox BoxAt(const DrawContext& dc, const Prepared& pr) {
    const int64_t half = limits::kSubpixel / 2;
    const int64_t minx = pr.minx - dc.ox, maxx = pr.maxx - dc.ox;
    const int64_t miny = pr.miny - dc.oy, maxy = pr.maxy - dc.oy;
    return {std::max<int64_t>((minx - half + limits::kSubpixel - 1) >> limits::kSubpixelBits, dc.wbox.x0),
            std::max<int64_t>((miny - half + limits::kSubpixel - 1) >> limits::kSubpixelBits, dc.wbox.y0),
            std::min<int64_t>((maxx - half) >> limits::kSubpixelBits, dc.wbox.x1),
            std::min<int64_t>((maxy - half) >> limits::kSubpixelBits, dc.wbox.y1)};
}

// Covers a prepared triangle at dc's origin (a sample's, when multisampled).
// Relative to an origin (ox, oy) every vertex moves by -(ox, oy): the box
// with it, the edges' slopes not at all, and their constant term
// dy (a.x - ox) - dx (a.y - oy) = c + ea ox + eb oy, exactly in int64.
// `shared`: the edges made once for every sample; nullptr = made here, once
// a pixel centre is in the box (a one-sample draw: most small triangles of a
// dense mesh hold none).
HWY_INLINE void CoverPrepared(const DrawContext& dc, uint32_t tri, Prepared& pr, const Edges* shared,
                              const CoverContext& ctx, TileBuffer& tile, bool scalar_reference) {
    const ClipMesh& cm = *dc.cm;
    const Mesh& mesh = *cm.mesh;
    const PixelBox box = BoxAt(dc, pr);
    const int64_t bx0 = box.x0, bx1 = box.x1, by0 = box.y0, by1 = box.y1;
    const int xa = int(std::max<int64_t>(bx0, ctx.tile_x)),
              xb = int(std::min<int64_t>(bx1, ctx.tile_x + ctx.width - 1));
    const int ya = int(std::max<int64_t>(by0, ctx.tile_y)),
              yb = int(std::min<int64_t>(by1, ctx.tile_y + ctx.height - 1));
    if (xa > xb || ya > yb) return;

    const uint16_t material = pr.material;
    if (pr.cutout) { // the reference path, texture and all
        TriSetup t;
        if (!setup_unclipped(cm, tri, dc.opt, dc.region, dc.ox, dc.oy, t)) return;
        cover_scalar(t, ctx, tile);
        return;
    }

    Edges own;
    if (!shared) MakeEdges(tri, pr, own);
    const Edges& ed = shared ? *shared : own;
    const int64_t* const ea = ed.ea;
    const int64_t* const eb = ed.eb;
    const int64_t* const et = ed.et;
    int64_t ec[3];
    for (int k = 0; k < 3; ++k) ec[k] = ed.ec[k] + ea[k] * dc.ox + eb[k] * dc.oy;
    const PlaneInputs& pin = ed.pin;
    const uint32_t prim = ed.prim;
    const bool small_span = ed.small_span;
    if (!scalar_reference && small_span && xb - xa < 4) {
        StampSetup st;
        const int64_t X = int64_t(xa) * limits::kSubpixel + limits::kSubpixel / 2;
        const int64_t Y = int64_t(ya) * limits::kSubpixel + limits::kSubpixel / 2;
        for (int k = 0; k < 3; ++k) {
            st.e[k] = int32_t(ea[k] * X + eb[k] * Y + ec[k]);
            st.ax[k] = int32_t(ea[k] * limits::kSubpixel);
            st.by[k] = int32_t(eb[k] * limits::kSubpixel);
            st.t[k] = int32_t(et[k]);
        }
        st.x = xa - ctx.tile_x;
        st.y = ya - ctx.tile_y;
        st.w = xb - xa + 1;
        st.h = yb - ya + 1;
        st.prim = prim;
        st.object = mesh.object_of(tri);
        st.tri = pin;
        st.bary = ctx.bary;
        if (CoverStamp(st, tile)) return;
    }
    if ((xb - xa + 1) * (yb - ya + 1) > kSmallBox) {
        TriSetup t;
        for (int k = 0; k < 3; ++k) {
            t.a[k] = int32_t(ea[k]);
            t.b[k] = int32_t(eb[k]);
            t.c[k] = ec[k];
            t.t[k] = uint8_t(et[k]);
        }
        t.cutout = 0;
        t.x0 = int32_t(bx0);
        t.y0 = int32_t(by0);
        t.x1 = int32_t(bx1);
        t.y1 = int32_t(by1);
        const Planes& pl = PlanesOf(mesh, tri, pin, pr);
        t.inv_area = pl.inv_area;
        for (int k = 0; k < 3; ++k) {
            t.z[k] = pl.z[k];
            t.w[k] = pl.w[k];
            t.u[k] = pl.u[k];
            t.v[k] = pl.v[k];
        }
        t.prim = prim;
        t.object = pr.object;
        t.material = material;
        t.simd = small_span || fits_int32(t) ? 1 : 0;
        if (scalar_reference)
            cover_scalar(t, ctx, tile);
        else
            cover_simd(t, ctx, tile);
        return;
    }

    bool ready = false;
    Planes pl{};
    uint32_t object = 0;
    const int64_t step0 = ea[0] * limits::kSubpixel, step1 = ea[1] * limits::kSubpixel,
                  step2 = ea[2] * limits::kSubpixel;
    const int64_t X0 = int64_t(xa) * limits::kSubpixel + limits::kSubpixel / 2;
    for (int y = ya; y <= yb; ++y) {
        const int64_t Y = int64_t(y) * limits::kSubpixel + limits::kSubpixel / 2;
        int64_t e0 = ea[0] * X0 + eb[0] * Y + ec[0];
        int64_t e1 = ea[1] * X0 + eb[1] * Y + ec[1];
        int64_t e2 = ea[2] * X0 + eb[2] * Y + ec[2];
        const size_t row = size_t(y - ctx.tile_y) * kTileStride;
        for (int x = xa; x <= xb; ++x, e0 += step0, e1 += step1, e2 += step2) {
            if (e0 < et[0] || e1 < et[1] || e2 < et[2]) continue;
            if (!ready) {
                pl = PlanesOf(mesh, tri, pin, pr);
                object = pr.object;
                ready = true;
            }
            const float l1 = float(e1) * pl.inv_area;
            const float l2 = float(e2) * pl.inv_area;
            const float z = (pl.z[0] + l1 * pl.z[1]) + l2 * pl.z[2];
            const size_t i = row + size_t(x - ctx.tile_x);
            if (!(z < tile.depth[i])) continue;
            tile.depth[i] = z;
            tile.id[i] = object;
            tile.prim[i] = prim;
            if (!ctx.bary) continue;
            const float iw = (pl.w[0] + l1 * pl.w[1]) + l2 * pl.w[2];
            const float bu = (pl.u[0] + l1 * pl.u[1]) + l2 * pl.u[2];
            const float bv = (pl.v[0] + l1 * pl.v[1]) + l2 * pl.v[2];
            tile.b1[i] = bu / iw;
            tile.b2[i] = bv / iw;
        }
    }
}

// The row kernel for every sample of a multisampled triangle in one call
// (cover_simd_samples): its set-up, planes and vector constants made once
// instead of once per sample. False, having drawn nothing, when the
// triangle's boxes are small enough for the stamp or the scalar walk of
// CoverPrepared (the same bytes either way).
HWY_INLINE bool CoverRowsSamples(const DrawContext* dcs, int samples, uint32_t tri, Prepared& pr,
                                 const Edges& ed, const CoverContext& ctx, TileBuffer* const* tiles) {
    const Mesh& mesh = *dcs[0].cm->mesh;
    SampleEdges se;
    int64_t ux0 = 0, ux1 = -1, uy0 = 0, uy1 = -1; // the union of the samples' boxes
    int m = 0;
    for (int s = 0; s < samples; ++s) {
        const DrawContext& dc = dcs[s];
        const PixelBox box = BoxAt(dc, pr);
        const int64_t bx0 = box.x0, bx1 = box.x1, by0 = box.y0, by1 = box.y1;
        if (std::max<int64_t>(bx0, ctx.tile_x) > std::min<int64_t>(bx1, ctx.tile_x + ctx.width - 1) ||
            std::max<int64_t>(by0, ctx.tile_y) > std::min<int64_t>(by1, ctx.tile_y + ctx.height - 1))
            continue; // this sample covers nothing in the tile
        for (int k = 0; k < 3; ++k) se.c[m][k] = ed.ec[k] + ed.ea[k] * dc.ox + ed.eb[k] * dc.oy;
        se.y0[m] = int32_t(by0);
        se.y1[m] = int32_t(by1);
        se.tile[m] = tiles[s];
        if (m == 0) {
            ux0 = bx0, ux1 = bx1, uy0 = by0, uy1 = by1;
        } else {
            ux0 = std::min(ux0, bx0), ux1 = std::max(ux1, bx1);
            uy0 = std::min(uy0, by0), uy1 = std::max(uy1, by1);
        }
        ++m;
    }
    if (m == 0) return true;
    const int64_t xa = std::max<int64_t>(ux0, ctx.tile_x),
                  xb = std::min<int64_t>(ux1, ctx.tile_x + ctx.width - 1);
    const int64_t ya = std::max<int64_t>(uy0, ctx.tile_y),
                  yb = std::min<int64_t>(uy1, ctx.tile_y + ctx.height - 1);
    if ((xb - xa + 1) * (yb - ya + 1) <= kSmallBox || (ed.small_span && xb - xa < 4)) return false;
    se.samples = m;
    TriSetup t;
    for (int k = 0; k < 3; ++k) {
        t.a[k] = int32_t(ed.ea[k]);
        t.b[k] = int32_t(ed.eb[k]);
        t.c[k] = se.c[0][k];
        t.t[k] = uint8_t(ed.et[k]);
    }
    t.cutout = 0;
    t.x0 = int32_t(ux0);
    t.y0 = int32_t(uy0);
    t.x1 = int32_t(ux1);
    t.y1 = int32_t(uy1);
    // Exact in int32 lanes over the union box at every sample's constants.
    bool fits = true;
    if (!ed.small_span)
        for (int s = 0; s < m && fits; ++s) {
            for (int k = 0; k < 3; ++k) t.c[k] = se.c[s][k];
            fits = fits_int32(t);
        }
    const Planes& pl = PlanesOf(mesh, tri, ed.pin, pr);
    t.inv_area = pl.inv_area;
    for (int k = 0; k < 3; ++k) {
        t.c[k] = se.c[0][k];
        t.z[k] = pl.z[k];
        t.w[k] = pl.w[k];
        t.u[k] = pl.u[k];
        t.v[k] = pl.v[k];
    }
    t.prim = ed.prim;
    t.object = pr.object;
    t.material = pr.material;
    t.simd = fits ? 1 : 0;
    cover_simd_samples(t, se, ctx);
    return true;
}

HWY_INLINE void CoverUnclipped(const DrawContext& dc, uint32_t tri, const CoverContext& ctx, TileBuffer& tile,
                               bool scalar_reference) {
    Prepared p;
    if (Prepare(dc, tri, p)) CoverPrepared(dc, tri, p, nullptr, ctx, tile, scalar_reference);
}

// Fetches the vertices of the triangles 4 and 8 entries ahead: a tile's
// triangles are scattered over the mesh.
HWY_INLINE void PrefetchAhead(const DrawContext& dc, const uint32_t* items, size_t k, size_t n) {
    const uint32_t* const indices = dc.cm->mesh->indices.data();
    const ClipMesh::Screen* const screen = dc.cm->screen.data();
    if (k + 8 < n && !(items[k + 8] & kClippedEntry)) __builtin_prefetch(&indices[size_t(items[k + 8]) * 3]);
    if (k + 4 < n && !(items[k + 4] & kClippedEntry)) {
        const uint32_t* ahead = &indices[size_t(items[k + 4]) * 3];
        __builtin_prefetch(&screen[ahead[0]]);
        __builtin_prefetch(&screen[ahead[1]]);
        __builtin_prefetch(&screen[ahead[2]]);
    }
}

} // namespace

void CoverItemsSamples(const DrawContext* dcs, int samples, const uint32_t* items, size_t n,
                       const TriSetup* clipped, const CoverContext& ctx, TileBuffer* const* tiles,
                       bool scalar_reference) {
    for (size_t k = 0; k < n; ++k) {
        const uint32_t e = items[k];
        PrefetchAhead(dcs[0], items, k, n);
        if (!(e & kClippedEntry)) {
            // One fetch, winding test and edge set-up for all the samples;
            // each sample's box, edge offsets and kernel at its own origin.
            Prepared p;
            if (!Prepare(dcs[0], e, p)) continue;
            Edges ed;
            MakeEdges(e, p, ed);
            // Under 3 pixels wide, the box spans at most 4 pixel centres at
            // any sample (the offsets lie within one pixel), so it takes the
            // stamp: CoverRowsSamples would work out the samples' boxes only
            // to say so (16 % of a 1 M sphere's frame at 4 samples).
            const bool narrow = ed.small_span && p.maxx - p.minx < 3 * limits::kSubpixel;
            if (!scalar_reference && !p.cutout && !narrow &&
                CoverRowsSamples(dcs, samples, e, p, ed, ctx, tiles))
                continue;
            for (int s = 0; s < samples; ++s)
                CoverPrepared(dcs[s], e, p, &ed, ctx, *tiles[s], scalar_reference);
            continue;
        }
        const TriSetup& t = clipped[e & kClippedIndexMask];
        TileBuffer& tile = *tiles[clipped_sample(e)];
        if (scalar_reference)
            cover_scalar(t, ctx, tile);
        else
            cover_simd(t, ctx, tile);
    }
}

void CoverItems(const DrawContext& dc, const uint32_t* items, size_t n, const TriSetup* clipped,
                const CoverContext& ctx, TileBuffer& tile, bool scalar_reference) {
    for (size_t k = 0; k < n; ++k) {
        const uint32_t e = items[k];
        PrefetchAhead(dc, items, k, n);
        if (!(e & kClippedEntry)) {
            CoverUnclipped(dc, e, ctx, tile, scalar_reference);
            continue;
        }
        const TriSetup& s = clipped[e & kClippedIndexMask];
        if (scalar_reference)
            cover_scalar(s, ctx, tile);
        else
            cover_simd(s, ctx, tile);
    }
}

} // namespace HWY_NAMESPACE
} // namespace canopy::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::raster::detail {
HWY_EXPORT(CoverItems);
HWY_EXPORT(CoverItemsSamples);
void cover_items_samples(const DrawContext* dcs, int samples, const uint32_t* items, size_t n,
                         const TriSetup* clipped, const CoverContext& ctx, TileBuffer* const* tiles,
                         bool scalar_reference) {
    HWY_DYNAMIC_DISPATCH(CoverItemsSamples)(dcs, samples, items, n, clipped, ctx, tiles, scalar_reference);
}
void cover_items(const DrawContext& dc, const uint32_t* items, size_t n, const TriSetup* clipped,
                 const CoverContext& ctx, TileBuffer& tile, bool scalar_reference) {
    HWY_DYNAMIC_DISPATCH(CoverItems)(dc, items, n, clipped, ctx, tile, scalar_reference);
}
} // namespace canopy::raster::detail
#endif
