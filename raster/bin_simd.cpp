// The SIMD twin of bin_triangle's common case (all three vertices with
// outcode 0): triangles in lanes, the integer box, area and pixel-centre
// tests. Small triangles (vertices within 16 pixels of each other: every
// triangle of a dense mesh) in int32 lanes, where their area and edge
// values are exact; a vector holding a larger one in double lanes, exact for
// any triangle inside the guard band (|x|, |y| < 2^24 sub-pixels, so every
// product and sum stays under 2^53, with a region origin within 2^24).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/bin_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "raster/pipeline.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Tiles x0..x1, y0..y1 of a pixel box (coordinates >= 0) packed as the
// chunk lists want them: 8 bits each, x0 | y0 << 8 | x1 << 16 | y1 << 24.
HWY_INLINE uint32_t tile_range(int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
    constexpr int s = kTileShift;
    return uint32_t(x0 >> s) | uint32_t(y0 >> s) << 8 | uint32_t(x1 >> s) << 16 | uint32_t(y1 >> s) << 24;
}

// The vertices of triangles [done, done + lanes) relative to the region
// origin (ox, oy), in lanes, and whether all three of each are plain.
template <typename T>
HWY_INLINE void GatherVertices(const DrawContext& dc, const uint32_t* tris, size_t done, size_t lanes, T ox,
                               T oy, T (&vx)[3][BinLanes::kMax], T (&vy)[3][BinLanes::kMax], BinLanes& out) {
    const uint32_t* indices = dc.cm->mesh->indices.data();
    const ClipMesh::Screen* screen = dc.cm->screen.data();
    for (size_t j = 0; j < lanes; ++j) {
        const uint32_t* idx = &indices[size_t(tris[done + j]) * 3];
        uint32_t any = 0;
        for (int k = 0; k < 3; ++k) {
            const ClipMesh::Screen& s = screen[idx[k]];
            vx[k][j] = T(s.x) - ox;
            vy[k][j] = T(s.y) - oy;
            any |= s.outcode;
        }
        out.plain[done + j] = any == 0;
    }
}

// Double lanes, exact for every triangle inside the guard band: triangles
// [done, done + lanes of double) of `tris`.
HWY_NOINLINE void BinDoubleBlock(const DrawContext& dc, const uint32_t* tris, size_t done, BinLanes& out) {
    const hn::ScalableTag<double> d;
    const size_t lanes = hn::Lanes(d);
    alignas(64) double vx[3][BinLanes::kMax], vy[3][BinLanes::kMax];
    const auto sub = hn::Set(d, double(limits::kSubpixel)), inv_sub = hn::Set(d, 1.0 / limits::kSubpixel);
    const auto half = hn::Set(d, double(limits::kSubpixel / 2));
    const auto zero = hn::Zero(d), one = hn::Set(d, 1.0), two = hn::Set(d, 2.0), four = hn::Set(d, 4.0);
    const auto wx0 = hn::Set(d, double(dc.wbox.x0)), wx1 = hn::Set(d, double(dc.wbox.x1));
    const auto wy0 = hn::Set(d, double(dc.wbox.y0)), wy1 = hn::Set(d, double(dc.wbox.y1));
    const double ox = double(dc.ox), oy = double(dc.oy);
    const Cull cull = dc.opt.cull;
    GatherVertices(dc, tris, done, lanes, ox, oy, vx, vy, out);
    const auto ax = hn::Load(d, vx[0]), bx0 = hn::Load(d, vx[1]), cx0 = hn::Load(d, vx[2]);
    const auto ay = hn::Load(d, vy[0]), by0 = hn::Load(d, vy[1]), cy0 = hn::Load(d, vy[2]);
    // Pixels whose centre lies in the vertices' box, clamped to the writable box.
    const auto lo = [&](auto v) {
        return hn::Floor(hn::Mul(hn::Add(hn::Sub(v, half), hn::Set(d, 255.0)), inv_sub));
    };
    const auto hi = [&](auto v) { return hn::Floor(hn::Mul(hn::Sub(v, half), inv_sub)); };
    const auto x0 = hn::Max(lo(hn::Min(hn::Min(ax, bx0), cx0)), wx0);
    const auto x1 = hn::Min(hi(hn::Max(hn::Max(ax, bx0), cx0)), wx1);
    const auto y0 = hn::Max(lo(hn::Min(hn::Min(ay, by0), cy0)), wy0);
    const auto y1 = hn::Min(hi(hn::Max(hn::Max(ay, by0), cy0)), wy1);
    const auto area =
        hn::Sub(hn::Mul(hn::Sub(bx0, ax), hn::Sub(cy0, ay)), hn::Mul(hn::Sub(by0, ay), hn::Sub(cx0, ax)));
    const auto front = hn::Lt(area, zero);
    auto nonempty = hn::And(hn::And(hn::Le(x0, x1), hn::Le(y0, y1)), hn::Ne(area, zero));
    if (cull == Cull::Back) nonempty = hn::And(nonempty, front);
    if (cull == Cull::Front) nonempty = hn::AndNot(front, nonempty);
    // emit()'s edges: vertices 1 and 2 swapped for a negative area.
    const auto bx = hn::IfThenElse(front, cx0, bx0), by = hn::IfThenElse(front, cy0, by0);
    const auto cx = hn::IfThenElse(front, bx0, cx0), cy = hn::IfThenElse(front, by0, cy0);
    const auto w = hn::Add(hn::Sub(x1, x0), one), h = hn::Add(hn::Sub(y1, y0), one);
    const auto count = hn::Mul(w, h);
    const auto small = hn::And(nonempty, hn::Le(count, four));
    const auto X = hn::Add(hn::Mul(x0, sub), half), Y = hn::Add(hn::Mul(y0, sub), half);
    const auto w1 = hn::Eq(w, one), w2 = hn::Eq(w, two);
    // SVE vectors and masks are sizeless: no arrays of them, so the three
    // edges are three calls (edge k from vertex k+1 to k+2, as emit()'s).
    auto covers = hn::Lt(zero, zero); // all false
    for (int c = 0; c < 4; ++c) {
        const double fc = double(c);
        // Centre c of a box of at most four: columns first, as rows of w.
        const auto cdx =
            hn::IfThenElse(w1, zero, hn::IfThenElse(w2, hn::Set(d, double(c & 1)), hn::Set(d, fc)));
        const auto cdy =
            hn::IfThenElse(w1, hn::Set(d, fc), hn::IfThenElse(w2, hn::Set(d, double(c >> 1)), zero));
        const auto Xc = hn::Add(X, hn::Mul(cdx, sub)), Yc = hn::Add(Y, hn::Mul(cdy, sub));
        const auto edge_in = [&](auto xi, auto yi, auto xj, auto yj) {
            const auto dx = hn::Sub(xj, xi), dy = hn::Sub(yj, yi);
            // Top or left edge: inside where E >= 0; else E >= 1.
            const auto top_left = hn::Or(hn::And(hn::Eq(dy, zero), hn::Gt(dx, zero)), hn::Lt(dy, zero));
            const auto t = hn::IfThenZeroElse(top_left, one);
            const auto c0 = hn::Sub(hn::Mul(dy, xi), hn::Mul(dx, yi));
            const auto e = hn::Add(hn::Sub(hn::Mul(dx, Yc), hn::Mul(dy, Xc)), c0);
            return hn::Ge(e, t);
        };
        auto inside = hn::Lt(hn::Set(d, fc), count);
        inside = hn::And(inside, edge_in(bx, by, cx, cy));
        inside = hn::And(inside, edge_in(cx, cy, ax, ay));
        inside = hn::And(inside, edge_in(ax, ay, bx, by));
        covers = hn::Or(covers, inside);
    }
    const auto keep = hn::And(nonempty, hn::Or(hn::Not(small), covers));
    alignas(64) double k8[BinLanes::kMax], b0[BinLanes::kMax], b1[BinLanes::kMax], b2[BinLanes::kMax],
        b3[BinLanes::kMax];
    hn::Store(hn::IfThenElseZero(keep, one), d, k8);
    hn::Store(x0, d, b0);
    hn::Store(y0, d, b1);
    hn::Store(x1, d, b2);
    hn::Store(y1, d, b3);
    for (size_t j = 0; j < lanes; ++j) {
        out.keep[done + j] = k8[j] != 0.0;
        if (k8[j] != 0.0)
            out.range[done + j] = tile_range(int32_t(b0[j]), int32_t(b1[j]), int32_t(b2[j]), int32_t(b3[j]));
    }
}

// Int32 lanes (twice as many), for triangles whose vertices lie within
// 2^12 sub-pixels (16 pixels) of each other: their area and edge values are
// exact in int32 then. A vector with a larger triangle goes to the double
// lanes.
HWY_INLINE void BinIntBlock(const DrawContext& dc, const uint32_t* tris, size_t done, BinLanes& out) {
    const hn::ScalableTag<int32_t> di;
    const size_t lanes = hn::Lanes(di);
    alignas(64) int32_t vx[3][BinLanes::kMax], vy[3][BinLanes::kMax];
    const int32_t ox = int32_t(dc.ox), oy = int32_t(dc.oy); // within 2^24 (checked by the caller)
    // Unprojected vertices (outcode set) hold 0; plain ones |x|, |y| < 2^24.
    GatherVertices(dc, tris, done, lanes, ox, oy, vx, vy, out);
    const auto ax = hn::Load(di, vx[0]), bx0 = hn::Load(di, vx[1]), cx0 = hn::Load(di, vx[2]);
    const auto ay = hn::Load(di, vy[0]), by0 = hn::Load(di, vy[1]), cy0 = hn::Load(di, vy[2]);
    const auto minx = hn::Min(hn::Min(ax, bx0), cx0), maxx = hn::Max(hn::Max(ax, bx0), cx0);
    const auto miny = hn::Min(hn::Min(ay, by0), cy0), maxy = hn::Max(hn::Max(ay, by0), cy0);
    const auto lim = hn::Set(di, 1 << 12);
    if (!hn::AllTrue(di, hn::And(hn::Lt(hn::Sub(maxx, minx), lim), hn::Lt(hn::Sub(maxy, miny), lim)))) {
        const size_t dl = hn::Lanes(hn::ScalableTag<double>());
        for (size_t f = done; f < done + lanes; f += dl) BinDoubleBlock(dc, tris, f, out);
        return;
    }
    // Pixels whose centre lies in the vertices' box (floor by the arithmetic
    // shift), clamped to the writable box.
    const auto half = hn::Set(di, limits::kSubpixel / 2), up = hn::Set(di, limits::kSubpixel - 1);
    const auto x0 = hn::Max(hn::ShiftRight<limits::kSubpixelBits>(hn::Add(hn::Sub(minx, half), up)),
                            hn::Set(di, int32_t(dc.wbox.x0)));
    const auto x1 =
        hn::Min(hn::ShiftRight<limits::kSubpixelBits>(hn::Sub(maxx, half)), hn::Set(di, int32_t(dc.wbox.x1)));
    const auto y0 = hn::Max(hn::ShiftRight<limits::kSubpixelBits>(hn::Add(hn::Sub(miny, half), up)),
                            hn::Set(di, int32_t(dc.wbox.y0)));
    const auto y1 =
        hn::Min(hn::ShiftRight<limits::kSubpixelBits>(hn::Sub(maxy, half)), hn::Set(di, int32_t(dc.wbox.y1)));
    const auto zero = hn::Zero(di), one = hn::Set(di, 1), two = hn::Set(di, 2);
    // |differences| < 2^12: products < 2^24, their difference < 2^25.
    const auto area =
        hn::Sub(hn::Mul(hn::Sub(bx0, ax), hn::Sub(cy0, ay)), hn::Mul(hn::Sub(by0, ay), hn::Sub(cx0, ax)));
    const auto front = hn::Lt(area, zero);
    auto nonempty = hn::AndNot(hn::Or(hn::Gt(x0, x1), hn::Gt(y0, y1)), hn::Ne(area, zero));
    const Cull cull = dc.opt.cull;
    if (cull == Cull::Back) nonempty = hn::And(nonempty, front);
    if (cull == Cull::Front) nonempty = hn::AndNot(front, nonempty);
    // emit()'s edges: vertices 1 and 2 swapped for a negative area.
    const auto bx = hn::IfThenElse(front, cx0, bx0), by = hn::IfThenElse(front, cy0, by0);
    const auto cx = hn::IfThenElse(front, bx0, cx0), cy = hn::IfThenElse(front, by0, cy0);
    // A nonempty box is at most 17 pixels a side here; other lanes count 0.
    const auto w = hn::IfThenElseZero(nonempty, hn::Add(hn::Sub(x1, x0), one));
    const auto h = hn::IfThenElseZero(nonempty, hn::Add(hn::Sub(y1, y0), one));
    const auto count = hn::Mul(w, h);
    const auto small = hn::And(nonempty, hn::Lt(count, hn::Set(di, 5)));
    const auto sub = hn::Set(di, limits::kSubpixel);
    // Box origin: only small lanes matter below; the others get 0 so no product can overflow.
    const auto X = hn::IfThenElseZero(small, hn::Add(hn::Mul(x0, sub), half));
    const auto Y = hn::IfThenElseZero(small, hn::Add(hn::Mul(y0, sub), half));
    const auto w1 = hn::Eq(w, one), w2 = hn::Eq(w, two);
    // No arrays of (sizeless SVE) vectors: the edges are three calls, as above.
    const auto px0 = hn::IfThenElseZero(small, ax), px1 = hn::IfThenElseZero(small, bx),
               px2 = hn::IfThenElseZero(small, cx);
    const auto py0 = hn::IfThenElseZero(small, ay), py1 = hn::IfThenElseZero(small, by),
               py2 = hn::IfThenElseZero(small, cy);
    auto covers = hn::Lt(zero, zero); // all false
    for (int c = 0; c < 4; ++c) {
        // Centre c of a box of at most four: columns first, as rows of w.
        const auto cdx = hn::IfThenElse(w1, zero, hn::IfThenElse(w2, hn::Set(di, c & 1), hn::Set(di, c)));
        const auto cdy = hn::IfThenElse(w1, hn::Set(di, c), hn::IfThenElse(w2, hn::Set(di, c >> 1), zero));
        const auto Xc = hn::Add(X, hn::Mul(cdx, sub)), Yc = hn::Add(Y, hn::Mul(cdy, sub));
        const auto edge_in = [&](auto xi, auto yi, auto xj, auto yj) {
            const auto dx = hn::Sub(xj, xi), dy = hn::Sub(yj, yi);
            // Top or left edge: inside where E >= 0; else E >= 1.
            const auto top_left = hn::Or(hn::And(hn::Eq(dy, zero), hn::Gt(dx, zero)), hn::Lt(dy, zero));
            const auto t = hn::IfThenZeroElse(top_left, one);
            // The double lanes' E = dx * Yc - dy * Xc + (dy * px - dx * py), regrouped:
            // the same integer, each product below 2^24 (the centre is within the box).
            const auto e = hn::Sub(hn::Mul(dx, hn::Sub(Yc, yi)), hn::Mul(dy, hn::Sub(Xc, xi)));
            return hn::Gt(e, hn::Sub(t, one)); // e >= t
        };
        auto inside = hn::Lt(hn::Set(di, c), count);
        inside = hn::And(inside, edge_in(px1, py1, px2, py2));
        inside = hn::And(inside, edge_in(px2, py2, px0, py0));
        inside = hn::And(inside, edge_in(px0, py0, px1, py1));
        covers = hn::Or(covers, inside);
    }
    const auto keep = hn::And(nonempty, hn::Or(hn::Not(small), covers));
    constexpr int s = kTileShift;
    const auto range =
        hn::Or(hn::Or(hn::ShiftRight<s>(x0), hn::ShiftLeft<8>(hn::ShiftRight<s>(y0))),
               hn::Or(hn::ShiftLeft<16>(hn::ShiftRight<s>(x1)), hn::ShiftLeft<24>(hn::ShiftRight<s>(y1))));
    alignas(64) int32_t k8[BinLanes::kMax], r8[BinLanes::kMax];
    hn::Store(hn::VecFromMask(di, keep), di, k8);
    hn::Store(range, di, r8);
    for (size_t j = 0; j < lanes; ++j) {
        out.keep[done + j] = k8[j] != 0;
        out.range[done + j] = uint32_t(r8[j]);
    }
}

size_t BinSimd(const DrawContext& dc, const uint32_t* tris, size_t n, BinLanes& out) {
    const size_t lanes = hn::Lanes(hn::ScalableTag<int32_t>());
    if (lanes > BinLanes::kMax) return 0;
    // Regions far from the frame (none of whose pixels such a triangle can
    // reach) would take the coordinates past the exact range: the scalar path.
    if (dc.ox < -(int64_t(1) << 24) || dc.ox > (int64_t(1) << 24) || dc.oy < -(int64_t(1) << 24) ||
        dc.oy > (int64_t(1) << 24))
        return 0;
    size_t done = 0;
    for (; done + lanes <= n; done += lanes) BinIntBlock(dc, tris, done, out);
    return done;
}

} // namespace HWY_NAMESPACE
} // namespace canopy::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::raster::detail {
HWY_EXPORT(BinSimd);
size_t bin_simd(const DrawContext& dc, const uint32_t* tris, size_t n, BinLanes& out) {
    return HWY_DYNAMIC_DISPATCH(BinSimd)(dc, tris, n, out);
}
} // namespace canopy::raster::detail
#endif
