// The SIMD twin of bin_triangle's common case (all three vertices with
// outcode 0): triangles in lanes, the integer box, area and pixel-centre
// tests in double lanes, where they are exact: an unclipped vertex lies within
// the guard band, |x|, |y| < 2^24 sub-pixels, so every product and sum below
// stays under 2^53 (with a region origin within 2^24 sub-pixels).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/bin_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "raster/pipeline.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

size_t BinSimd(const DrawContext& dc, const uint32_t* tris, size_t n, BinLanes& out) {
    const hn::ScalableTag<double> d;
    const size_t lanes = hn::Lanes(d);
    if (lanes > BinLanes::kMax) return 0;
    const ClipMesh& cm = *dc.cm;
    const uint32_t* indices = cm.mesh->indices.data();
    const ClipMesh::Screen* screen = cm.screen.data();
    alignas(64) double vx[3][BinLanes::kMax], vy[3][BinLanes::kMax];
    const auto sub = hn::Set(d, double(limits::kSubpixel)), inv_sub = hn::Set(d, 1.0 / limits::kSubpixel);
    const auto half = hn::Set(d, double(limits::kSubpixel / 2));
    const auto zero = hn::Zero(d), one = hn::Set(d, 1.0), two = hn::Set(d, 2.0), four = hn::Set(d, 4.0);
    const auto wx0 = hn::Set(d, double(dc.wbox.x0)), wx1 = hn::Set(d, double(dc.wbox.x1));
    const auto wy0 = hn::Set(d, double(dc.wbox.y0)), wy1 = hn::Set(d, double(dc.wbox.y1));
    const double ox = double(dc.ox), oy = double(dc.oy);
    // Regions far from the frame (none of whose pixels such a triangle can
    // reach) would take the coordinates past the exact range: the scalar path.
    if (ox < -0x1p24 || ox > 0x1p24 || oy < -0x1p24 || oy > 0x1p24) return 0;
    const Cull cull = dc.opt.cull;
    size_t done = 0;
    for (; done + lanes <= n; done += lanes) {
        for (size_t j = 0; j < lanes; ++j) {
            const uint32_t* idx = &indices[size_t(tris[done + j]) * 3];
            uint32_t any = 0;
            for (int k = 0; k < 3; ++k) {
                const ClipMesh::Screen& s = screen[idx[k]];
                vx[k][j] = double(s.x) - ox;
                vy[k][j] = double(s.y) - oy;
                any |= s.outcode;
            }
            out.plain[done + j] = any == 0;
        }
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
        const hn::Vec<decltype(d)> px[3] = {ax, bx, cx}, py[3] = {ay, by, cy};
        hn::Mask<decltype(d)> in[4];
        for (int c = 0; c < 4; ++c) {
            const double fc = double(c);
            // Centre c of a box of at most four: columns first, as rows of w.
            const auto cdx =
                hn::IfThenElse(w1, zero, hn::IfThenElse(w2, hn::Set(d, double(c & 1)), hn::Set(d, fc)));
            const auto cdy =
                hn::IfThenElse(w1, hn::Set(d, fc), hn::IfThenElse(w2, hn::Set(d, double(c >> 1)), zero));
            const auto Xc = hn::Add(X, hn::Mul(cdx, sub)), Yc = hn::Add(Y, hn::Mul(cdy, sub));
            auto inside = hn::Lt(hn::Set(d, fc), count);
            for (int k = 0; k < 3; ++k) {
                const int i = (k + 1) % 3, j = (k + 2) % 3;
                const auto dx = hn::Sub(px[j], px[i]), dy = hn::Sub(py[j], py[i]);
                // Top or left edge: inside where E >= 0; else E >= 1.
                const auto top_left = hn::Or(hn::And(hn::Eq(dy, zero), hn::Gt(dx, zero)), hn::Lt(dy, zero));
                const auto t = hn::IfThenZeroElse(top_left, one);
                const auto c0 = hn::Sub(hn::Mul(dy, px[i]), hn::Mul(dx, py[i]));
                const auto e = hn::Add(hn::Sub(hn::Mul(dx, Yc), hn::Mul(dy, Xc)), c0);
                inside = hn::And(inside, hn::Ge(e, t));
            }
            in[c] = inside;
        }
        const auto covers = hn::Or(hn::Or(in[0], in[1]), hn::Or(in[2], in[3]));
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
            if (k8[j] != 0.0) {
                out.box[done + j][0] = int32_t(b0[j]);
                out.box[done + j][1] = int32_t(b1[j]);
                out.box[done + j][2] = int32_t(b2[j]);
                out.box[done + j][3] = int32_t(b3[j]);
            }
        }
    }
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
