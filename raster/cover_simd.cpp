// The SIMD coverage kernel: the same pixels, depths and barycentrics as
// cover_scalar, a row of pixels per vector (two rows for a narrow box), and
// every sample of a multisampled triangle in one call. Edge values are exact
// int32 lanes (fits_int32 guards the range), converted and interpolated with
// the same float operations in the same order as the reference.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/cover_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include <algorithm>
#include <cstdlib>

#include "raster/pipeline.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET != HWY_SCALAR
// Boxes at most half a vector wide: two rows per vector (lanes [0, n/2) row
// y, [n/2, n) row y + 1), the same per-pixel operations as below.
template <class DI, class DF, class DU>
HWY_INLINE void CoverTwoRows(DI di, DF df, DU du, const TriSetup& t, const SampleEdges& se,
                             const CoverContext& ctx, int xa, int xb) {
    const hn::Half<DF> dh;
    const hn::Half<DU> duh;
    const int half = int(hn::Lanes(di)) / 2;
    const auto lane = hn::Iota(di, 0);
    const auto col = hn::And(lane, hn::Set(di, half - 1));
    const auto upper = hn::Gt(lane, hn::Set(di, half - 1));
    const auto down = hn::IfThenElseZero(upper, hn::Set(di, 1));
    // Lane offsets: col pixels right, `down` rows down (|b| * 256 < 2^24, checked by the caller).
    const auto s0 = hn::Add(hn::Mul(col, hn::Set(di, t.a[0] * limits::kSubpixel)),
                            hn::Mul(down, hn::Set(di, t.b[0] * limits::kSubpixel)));
    const auto s1 = hn::Add(hn::Mul(col, hn::Set(di, t.a[1] * limits::kSubpixel)),
                            hn::Mul(down, hn::Set(di, t.b[1] * limits::kSubpixel)));
    const auto s2 = hn::Add(hn::Mul(col, hn::Set(di, t.a[2] * limits::kSubpixel)),
                            hn::Mul(down, hn::Set(di, t.b[2] * limits::kSubpixel)));
    const auto t0 = hn::Set(di, int32_t(t.t[0]) - 1), t1 = hn::Set(di, int32_t(t.t[1]) - 1),
               t2 = hn::Set(di, int32_t(t.t[2]) - 1);
    const auto cols = hn::Lt(col, hn::Set(di, xb - xa + 1));
    const auto inv_area = hn::Set(df, t.inv_area);
    const auto z0 = hn::Set(df, t.z[0]), z1 = hn::Set(df, t.z[1]), z2 = hn::Set(df, t.z[2]);
    const auto w0 = hn::Set(df, t.w[0]), w1 = hn::Set(df, t.w[1]), w2 = hn::Set(df, t.w[2]);
    const auto u0 = hn::Set(df, t.u[0]), u1 = hn::Set(df, t.u[1]), u2 = hn::Set(df, t.u[2]);
    const auto v0 = hn::Set(df, t.v[0]), v1 = hn::Set(df, t.v[1]), v2 = hn::Set(df, t.v[2]);
    const auto object = hn::Set(duh, t.object), prim = hn::Set(duh, t.prim);
    const auto half_lanes = hn::FirstN(dh, size_t(half));
    const int64_t X = int64_t(xa) * limits::kSubpixel + limits::kSubpixel / 2;
    for (int s = 0; s < se.samples; ++s) {
        TileBuffer& tile = *se.tile[s];
        const int64_t* const c = se.c[s];
        const int ya = std::max(se.y0[s], ctx.tile_y), yb = std::min(se.y1[s], ctx.tile_y + ctx.height - 1);
        for (int y = ya; y <= yb; y += 2) {
            const int64_t Y = int64_t(y) * limits::kSubpixel + limits::kSubpixel / 2;
            const bool two = y + 1 <= yb;
            const auto e0 = hn::Add(hn::Set(di, int32_t(t.a[0] * X + t.b[0] * Y + c[0])), s0);
            const auto e1 = hn::Add(hn::Set(di, int32_t(t.a[1] * X + t.b[1] * Y + c[1])), s1);
            const auto e2 = hn::Add(hn::Set(di, int32_t(t.a[2] * X + t.b[2] * Y + c[2])), s2);
            auto lanes_on = two ? cols : hn::AndNot(upper, cols);
            auto inside = hn::And(hn::And(hn::Gt(e0, t0), hn::Gt(e1, t1)), hn::And(hn::Gt(e2, t2), lanes_on));
            if (hn::AllFalse(di, inside)) continue;
            const auto l1 = hn::Mul(hn::ConvertTo(df, e1), inv_area);
            const auto l2 = hn::Mul(hn::ConvertTo(df, e2), inv_area);
            const auto z = hn::Add(hn::Add(z0, hn::Mul(l1, z1)), hn::Mul(l2, z2));
            const size_t i = size_t(y - ctx.tile_y) * kTileStride + size_t(xa - ctx.tile_x);
            const size_t i2 = two ? i + kTileStride : i; // row y + 1, or (all masked) row y again
            const auto depth = hn::Combine(df, hn::LoadU(dh, tile.depth + i2), hn::LoadU(dh, tile.depth + i));
            const auto pass = hn::And(hn::RebindMask(df, inside), hn::Lt(z, depth));
            if (hn::AllFalse(df, pass)) continue;
            auto b1 = hn::Zero(df), b2 = hn::Zero(df);
            if (ctx.bary) {
                const auto iw = hn::Add(hn::Add(w0, hn::Mul(l1, w1)), hn::Mul(l2, w2));
                const auto bu = hn::Add(hn::Add(u0, hn::Mul(l1, u1)), hn::Mul(l2, u2));
                const auto bv = hn::Add(hn::Add(v0, hn::Mul(l1, v1)), hn::Mul(l2, v2));
                b1 = hn::Div(bu, iw);
                b2 = hn::Div(bv, iw);
            }
            const auto pv = hn::VecFromMask(df, pass);
            // Only the half's own lanes: on SVE a half vector is a whole register
            // whose lanes past Lanes(dh) hold the other row (LowerHalf is the
            // identity), and BlendedStore writes every lane its mask sets.
            const auto lo = hn::And(hn::MaskFromVec(hn::LowerHalf(dh, pv)), half_lanes);
            const auto hi = hn::And(hn::MaskFromVec(hn::UpperHalf(dh, pv)), half_lanes);
            hn::BlendedStore(hn::LowerHalf(dh, z), lo, dh, tile.depth + i);
            if (ctx.bary) {
                hn::BlendedStore(hn::LowerHalf(dh, b1), lo, dh, tile.b1 + i);
                hn::BlendedStore(hn::LowerHalf(dh, b2), lo, dh, tile.b2 + i);
            }
            const auto ulo = hn::RebindMask(duh, lo);
            hn::BlendedStore(object, ulo, duh, tile.id + i);
            hn::BlendedStore(prim, ulo, duh, tile.prim + i);
            if (!two) continue;
            hn::BlendedStore(hn::UpperHalf(dh, z), hi, dh, tile.depth + i2);
            if (ctx.bary) {
                hn::BlendedStore(hn::UpperHalf(dh, b1), hi, dh, tile.b1 + i2);
                hn::BlendedStore(hn::UpperHalf(dh, b2), hi, dh, tile.b2 + i2);
            }
            const auto uhi = hn::RebindMask(duh, hi);
            hn::BlendedStore(object, uhi, duh, tile.id + i2);
            hn::BlendedStore(prim, uhi, duh, tile.prim + i2);
        }
    }
    (void)du;
}
#endif

// The samples of `se` (each with its own edge constants and rows) over the
// columns of t's box, which holds every sample's: a column outside a
// sample's own box is outside the triangle there, so its edge tests fail.
// t.simd and the lane width are the caller's to check.
template <bool kMaskedStores>
HWY_INLINE void CoverRowKernel(const TriSetup& t, const SampleEdges& se, const CoverContext& ctx) {
    const hn::ScalableTag<int32_t> di;
    const hn::ScalableTag<float> df;
    const hn::ScalableTag<uint32_t> du;
    const int n = int(hn::Lanes(di));
    const int xa = std::max(t.x0, ctx.tile_x), xb = std::min(t.x1, ctx.tile_x + ctx.width - 1);
#if HWY_TARGET != HWY_SCALAR
    // A narrow triangle (its own box at most n/2 wide, so its edges' b are
    // small enough for the row step in int32) takes two rows per vector.
    const int ya = std::max(t.y0, ctx.tile_y), yb = std::min(t.y1, ctx.tile_y + ctx.height - 1);
    const int64_t lim = int64_t(1) << 24;
    if (n >= 8 && t.x1 - t.x0 + 1 <= n / 2 && yb > ya &&
        std::llabs(int64_t(t.b[0]) * limits::kSubpixel) < lim &&
        std::llabs(int64_t(t.b[1]) * limits::kSubpixel) < lim &&
        std::llabs(int64_t(t.b[2]) * limits::kSubpixel) < lim) {
        CoverTwoRows(di, df, du, t, se, ctx, xa, xb);
        return;
    }
#endif

    // Lane j of edge k adds j steps of one pixel: j * a[k] * 256 (fits, by fits_int32).
    const auto lane = hn::Iota(di, 0);
    const auto s0 = hn::Mul(lane, hn::Set(di, t.a[0] * limits::kSubpixel));
    const auto s1 = hn::Mul(lane, hn::Set(di, t.a[1] * limits::kSubpixel));
    const auto s2 = hn::Mul(lane, hn::Set(di, t.a[2] * limits::kSubpixel));
    const auto t0 = hn::Set(di, int32_t(t.t[0]) - 1), t1 = hn::Set(di, int32_t(t.t[1]) - 1),
               t2 = hn::Set(di, int32_t(t.t[2]) - 1);
    const auto inv_area = hn::Set(df, t.inv_area);
    const auto z0 = hn::Set(df, t.z[0]), z1 = hn::Set(df, t.z[1]), z2 = hn::Set(df, t.z[2]);
    const auto w0 = hn::Set(df, t.w[0]), w1 = hn::Set(df, t.w[1]), w2 = hn::Set(df, t.w[2]);
    const auto u0 = hn::Set(df, t.u[0]), u1 = hn::Set(df, t.u[1]), u2 = hn::Set(df, t.u[2]);
    const auto v0 = hn::Set(df, t.v[0]), v1 = hn::Set(df, t.v[1]), v2 = hn::Set(df, t.v[2]);
    const auto object = hn::Set(du, t.object), prim = hn::Set(du, t.prim);
    // One vector to the next: n pixels right (n <= 16, so |n a 256| < 2^30
    // by fits_int32's overrun bound; every sum is an edge value it bounds).
    const auto step0 = hn::Set(di, int32_t(n) * t.a[0] * limits::kSubpixel);
    const auto step1 = hn::Set(di, int32_t(n) * t.a[1] * limits::kSubpixel);
    const auto step2 = hn::Set(di, int32_t(n) * t.a[2] * limits::kSubpixel);
    const int64_t X0 = int64_t(xa) * limits::kSubpixel + limits::kSubpixel / 2;

    for (int s = 0; s < se.samples; ++s) {
        TileBuffer& tile = *se.tile[s];
        const int64_t* const c = se.c[s];
        const int ya = std::max(se.y0[s], ctx.tile_y), yb = std::min(se.y1[s], ctx.tile_y + ctx.height - 1);
        for (int y = ya; y <= yb; ++y) {
            const int64_t Y = int64_t(y) * limits::kSubpixel + limits::kSubpixel / 2;
            const size_t row = size_t(y - ctx.tile_y) * kTileStride;
            auto e0 = hn::Add(hn::Set(di, int32_t(t.a[0] * X0 + t.b[0] * Y + c[0])), s0);
            auto e1 = hn::Add(hn::Set(di, int32_t(t.a[1] * X0 + t.b[1] * Y + c[1])), s1);
            auto e2 = hn::Add(hn::Set(di, int32_t(t.a[2] * X0 + t.b[2] * Y + c[2])), s2);
            for (int x = xa; x <= xb;
                 x += n, e0 = hn::Add(e0, step0), e1 = hn::Add(e1, step1), e2 = hn::Add(e2, step2)) {
                auto inside = hn::And(hn::And(hn::Gt(e0, t0), hn::Gt(e1, t1)),
                                      hn::And(hn::Gt(e2, t2), hn::Lt(lane, hn::Set(di, xb - x + 1))));
                if (hn::AllFalse(di, inside)) continue;
                const auto l1 = hn::Mul(hn::ConvertTo(df, e1), inv_area);
                const auto l2 = hn::Mul(hn::ConvertTo(df, e2), inv_area);
                const auto z = hn::Add(hn::Add(z0, hn::Mul(l1, z1)), hn::Mul(l2, z2));
                const size_t i = row + size_t(x - ctx.tile_x);
                const auto old_depth = hn::LoadU(df, tile.depth + i);
                const auto pass = hn::And(hn::RebindMask(df, inside), hn::Lt(z, old_depth));
                if (hn::AllFalse(df, pass)) continue;
                const auto pu = hn::RebindMask(du, pass);
                if constexpr (kMaskedStores) {
                    // AVX-512 stores under a mask natively, without reloading the old
                    // values. A one-sample draw loses by it (measured: 3 % of a region
                    // frame, perhaps a later load of the same lanes waiting on the
                    // masked store); the samples of a multisampled one, whose
                    // consecutive stores go to different tiles, gain (8 % of the
                    // 10 k sphere at 4 samples).
                    hn::BlendedStore(z, pass, df, tile.depth + i);
                    if (ctx.bary) {
                        const auto iw = hn::Add(hn::Add(w0, hn::Mul(l1, w1)), hn::Mul(l2, w2));
                        const auto bu = hn::Add(hn::Add(u0, hn::Mul(l1, u1)), hn::Mul(l2, u2));
                        const auto bv = hn::Add(hn::Add(v0, hn::Mul(l1, v1)), hn::Mul(l2, v2));
                        hn::BlendedStore(hn::Div(bu, iw), pass, df, tile.b1 + i);
                        hn::BlendedStore(hn::Div(bv, iw), pass, df, tile.b2 + i);
                    }
                    hn::BlendedStore(object, pu, du, tile.id + i);
                    hn::BlendedStore(prim, pu, du, tile.prim + i);
                } else {
                    // The tile row is padded for the vector (kTileStride) and the
                    // buffer is this worker's: a blend written back whole is the
                    // masked store's bytes, and cheaper than one on some CPUs.
                    hn::StoreU(hn::IfThenElse(pass, z, old_depth), df, tile.depth + i);
                    if (ctx.bary) {
                        const auto iw = hn::Add(hn::Add(w0, hn::Mul(l1, w1)), hn::Mul(l2, w2));
                        const auto bu = hn::Add(hn::Add(u0, hn::Mul(l1, u1)), hn::Mul(l2, u2));
                        const auto bv = hn::Add(hn::Add(v0, hn::Mul(l1, v1)), hn::Mul(l2, v2));
                        hn::StoreU(hn::IfThenElse(pass, hn::Div(bu, iw), hn::LoadU(df, tile.b1 + i)), df,
                                   tile.b1 + i);
                        hn::StoreU(hn::IfThenElse(pass, hn::Div(bv, iw), hn::LoadU(df, tile.b2 + i)), df,
                                   tile.b2 + i);
                    }
                    hn::StoreU(hn::IfThenElse(pu, object, hn::LoadU(du, tile.id + i)), du, tile.id + i);
                    hn::StoreU(hn::IfThenElse(pu, prim, hn::LoadU(du, tile.prim + i)), du, tile.prim + i);
                }
            }
        }
    }
}

// A tile row is padded for 16 lanes (kTileStride): a wider vector (SVE at
// 1024 or 2048 bits) would load past it, so it takes the scalar walk.
HWY_INLINE bool VectorFitsTile() {
    return hn::Lanes(hn::ScalableTag<float>()) <= 16;
}

void CoverSimd(const TriSetup& t, const CoverContext& ctx, TileBuffer& tile) {
    if (t.cutout || !t.simd || !VectorFitsTile()) {
        cover_scalar(t, ctx, tile);
        return;
    }
    SampleEdges se;
    se.samples = 1;
    for (int k = 0; k < 3; ++k) se.c[0][k] = t.c[k];
    se.y0[0] = t.y0;
    se.y1[0] = t.y1;
    se.tile[0] = &tile;
    CoverRowKernel<false>(t, se, ctx);
}

void CoverSimdSamples(const TriSetup& t, const SampleEdges& se, const CoverContext& ctx) {
    if (!t.cutout && t.simd && VectorFitsTile()) {
        CoverRowKernel<HWY_TARGET <= HWY_AVX3>(t, se, ctx);
        return;
    }
    // The reference, sample by sample: t with each sample's constants and rows.
    TriSetup one = t;
    for (int s = 0; s < se.samples; ++s) {
        for (int k = 0; k < 3; ++k) one.c[k] = se.c[s][k];
        one.y0 = se.y0[s];
        one.y1 = se.y1[s];
        cover_scalar(one, ctx, *se.tile[s]);
    }
}

} // namespace HWY_NAMESPACE
} // namespace canopy::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::raster::detail {
HWY_EXPORT(CoverSimd);
HWY_EXPORT(CoverSimdSamples);
void cover_simd(const TriSetup& t, const CoverContext& ctx, TileBuffer& tile) {
    HWY_DYNAMIC_DISPATCH(CoverSimd)(t, ctx, tile);
}
void cover_simd_samples(const TriSetup& t, const SampleEdges& se, const CoverContext& ctx) {
    HWY_DYNAMIC_DISPATCH(CoverSimdSamples)(t, se, ctx);
}
} // namespace canopy::raster::detail
#endif
