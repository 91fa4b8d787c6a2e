// raster/cover_stamp-inl.h: the stamp kernel, a triangle at most 4 pixels
// wide in the tile covered 4 columns x (lanes / 4) rows per vector (4x4
// with AVX-512), so a small triangle takes one or two vectors instead of a
// branch per pixel or a half-empty row vector. (8 columns x 2 rows for boxes
// 5 to 8 wide measured no faster than the two-row kernel and the scalar
// walk: not used.) The same pixels, depths and barycentrics as cover_scalar:
// exact int32 edge values, then its float operations in its order, lane by
// lane.
//
// An "-inl.h" header: included by cover_unclipped.cpp, compiled once per
// target, so the per-triangle set-up calls the kernel without a dispatch.

// Per-target include guard (see dmath-inl.h).
#if defined(CANOPY_COVER_STAMP_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef CANOPY_COVER_STAMP_INL_H_
#undef CANOPY_COVER_STAMP_INL_H_
#else
#define CANOPY_COVER_STAMP_INL_H_
#endif

#include "hwy/highway.h"
#include "raster/pipeline.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET != HWY_SCALAR
// The tag of one stamp row when a vector holds R rows.
template <int R, class D>
HWY_INLINE auto RowTag(D d) {
    if constexpr (R == 1)
        return d;
    else if constexpr (R == 2)
        return hn::Half<D>();
    else
        return hn::Half<hn::Half<D>>();
}

// Row r of a stamp lives in lanes [r * C, r * C + C): the C pixels at
// p + r * kTileStride. Rows from `valid` on repeat row 0, so nothing past
// the tile is read.
template <int R, class D, typename T>
HWY_INLINE hn::Vec<D> LoadStamp(D d, const T* p, int valid) {
    const auto dr = RowTag<R>(d);
    if constexpr (R == 1) {
        (void)valid;
        return hn::LoadU(d, p);
    } else if constexpr (R == 2) {
        const auto q0 = hn::LoadU(dr, p);
        const auto q1 = valid > 1 ? hn::LoadU(dr, p + kTileStride) : q0;
        return hn::Combine(d, q1, q0);
    } else {
        const hn::Half<D> dh;
        const auto q0 = hn::LoadU(dr, p);
        const auto q1 = valid > 1 ? hn::LoadU(dr, p + kTileStride) : q0;
        const auto q2 = valid > 2 ? hn::LoadU(dr, p + 2 * kTileStride) : q0;
        const auto q3 = valid > 3 ? hn::LoadU(dr, p + 3 * kTileStride) : q0;
        return hn::Combine(d, hn::Combine(dh, q3, q2), hn::Combine(dh, q1, q0));
    }
}

// Row r of a stamp vector.
template <int R, int r, class D>
HWY_INLINE auto StampRow(D d, hn::Vec<D> v) {
    if constexpr (R == 1) {
        return v;
    } else if constexpr (R == 2) {
        const hn::Half<D> dh;
        if constexpr (r == 0)
            return hn::LowerHalf(dh, v);
        else
            return hn::UpperHalf(dh, v);
    } else {
        const hn::Half<D> dh;
        const hn::Half<decltype(dh)> dq;
        const auto h = r < 2 ? hn::LowerHalf(dh, v) : hn::UpperHalf(dh, v);
        if constexpr ((r & 1) == 0)
            return hn::LowerHalf(dq, h);
        else
            return hn::UpperHalf(dq, h);
    }
    (void)d;
}

// Stores row r of the five G-buffer values where `pv` (pass as a float
// vector, all-ones lanes) is set.
template <int R, int r, class DF, class V>
HWY_INLINE void StoreStampRow(DF df, V pv, V z, V b1, V b2, uint32_t object, uint32_t prim, TileBuffer& tile,
                              size_t i, int valid, bool bary) {
    if constexpr (r < R) {
        // Rows from `valid` on lie past the box, maybe past the tile: not
        // even a masked store goes there (some CPUs fault on masked-out
        // lanes of vextract to memory). The rows before are stored with
        // their masks as they are: a branch on an empty row mispredicts more
        // than the stores cost.
        if (r >= valid) return;
        const auto dr = RowTag<R>(df);
        const hn::RebindToUnsigned<decltype(dr)> dur;
        // Only the row's own lanes: on SVE a row's vector is a whole
        // register holding the other rows past Lanes(dr) (LowerHalf is the
        // identity), and BlendedStore writes every lane its mask sets.
        const auto m = hn::And(hn::MaskFromVec(StampRow<R, r>(df, pv)), hn::FirstN(dr, hn::Lanes(dr)));
        const size_t at = i + size_t(r) * kTileStride;
        hn::BlendedStore(StampRow<R, r>(df, z), m, dr, tile.depth + at);
        if (bary) {
            hn::BlendedStore(StampRow<R, r>(df, b1), m, dr, tile.b1 + at);
            hn::BlendedStore(StampRow<R, r>(df, b2), m, dr, tile.b2 + at);
        }
        const auto mu = hn::RebindMask(dur, m);
        hn::BlendedStore(hn::Set(dur, object), mu, dur, tile.id + at);
        hn::BlendedStore(hn::Set(dur, prim), mu, dur, tile.prim + at);
    }
}

// C columns by R = lanes / C rows per vector.
template <int C>
HWY_INLINE bool CoverStampC(const StampSetup& s, TileBuffer& tile) {
    const hn::ScalableTag<int32_t> di;
    const hn::ScalableTag<float> df;
    constexpr int N = int(hn::MaxLanes(hn::ScalableTag<float>()));
    if constexpr (N < C || N / C > 4) {
        (void)s;
        (void)tile;
        return false;
    } else {
        constexpr int R = N / C; // rows per vector
        const auto lane = hn::Iota(di, 0);
        const auto col = hn::And(lane, hn::Set(di, C - 1));
        const auto row = hn::ShiftRight < C == 4 ? 2 : 3 > (lane);
        // Lane offsets: col pixels right, row pixels down.
        const auto o0 = hn::Add(hn::Mul(col, hn::Set(di, s.ax[0])), hn::Mul(row, hn::Set(di, s.by[0])));
        const auto o1 = hn::Add(hn::Mul(col, hn::Set(di, s.ax[1])), hn::Mul(row, hn::Set(di, s.by[1])));
        const auto o2 = hn::Add(hn::Mul(col, hn::Set(di, s.ax[2])), hn::Mul(row, hn::Set(di, s.by[2])));
        const auto t0 = hn::Set(di, s.t[0] - 1), t1 = hn::Set(di, s.t[1] - 1), t2 = hn::Set(di, s.t[2] - 1);
        const auto cols = hn::Lt(col, hn::Set(di, s.w));
        Planes pl{};
        bool ready = false;
        for (int y = 0; y < s.h; y += R) {
            const int valid = s.h - y < R ? s.h - y : R;
            const auto e0 = hn::Add(hn::Set(di, s.e[0] + y * s.by[0]), o0);
            const auto e1 = hn::Add(hn::Set(di, s.e[1] + y * s.by[1]), o1);
            const auto e2 = hn::Add(hn::Set(di, s.e[2] + y * s.by[2]), o2);
            const auto on = hn::And(cols, hn::Lt(row, hn::Set(di, valid)));
            const auto inside = hn::And(hn::And(hn::Gt(e0, t0), hn::Gt(e1, t1)), hn::And(hn::Gt(e2, t2), on));
            if (hn::AllFalse(di, inside)) continue;
            if (!ready) {
                pl = make_planes(s.tri);
                ready = true;
            }
            const auto l1 = hn::Mul(hn::ConvertTo(df, e1), hn::Set(df, pl.inv_area));
            const auto l2 = hn::Mul(hn::ConvertTo(df, e2), hn::Set(df, pl.inv_area));
            const auto z = hn::Add(hn::Add(hn::Set(df, pl.z[0]), hn::Mul(l1, hn::Set(df, pl.z[1]))),
                                   hn::Mul(l2, hn::Set(df, pl.z[2])));
            const size_t i = size_t(s.y + y) * kTileStride + size_t(s.x);
            const auto pass =
                hn::And(hn::RebindMask(df, inside), hn::Lt(z, LoadStamp<R>(df, tile.depth + i, valid)));
            if (hn::AllFalse(df, pass)) continue;
            auto b1 = hn::Zero(df), b2 = hn::Zero(df);
            if (s.bary) {
                const auto iw = hn::Add(hn::Add(hn::Set(df, pl.w[0]), hn::Mul(l1, hn::Set(df, pl.w[1]))),
                                        hn::Mul(l2, hn::Set(df, pl.w[2])));
                const auto bu = hn::Add(hn::Add(hn::Set(df, pl.u[0]), hn::Mul(l1, hn::Set(df, pl.u[1]))),
                                        hn::Mul(l2, hn::Set(df, pl.u[2])));
                const auto bv = hn::Add(hn::Add(hn::Set(df, pl.v[0]), hn::Mul(l1, hn::Set(df, pl.v[1]))),
                                        hn::Mul(l2, hn::Set(df, pl.v[2])));
                b1 = hn::Div(bu, iw);
                b2 = hn::Div(bv, iw);
            }
            const auto pv = hn::VecFromMask(df, pass);
            StoreStampRow<R, 0>(df, pv, z, b1, b2, s.object, s.prim, tile, i, valid, s.bary);
            StoreStampRow<R, 1>(df, pv, z, b1, b2, s.object, s.prim, tile, i, valid, s.bary);
            StoreStampRow<R, 2>(df, pv, z, b1, b2, s.object, s.prim, tile, i, valid, s.bary);
            StoreStampRow<R, 3>(df, pv, z, b1, b2, s.object, s.prim, tile, i, valid, s.bary);
        }
        return true;
    }
}
#endif

HWY_INLINE bool CoverStamp(const StampSetup& s, TileBuffer& tile) {
#if HWY_TARGET == HWY_SCALAR
    (void)s;
    (void)tile;
    return false;
#else
    return CoverStampC<4>(s, tile);
#endif
}

} // namespace HWY_NAMESPACE
} // namespace canopy::raster::detail
HWY_AFTER_NAMESPACE();

#endif // CANOPY_COVER_STAMP_INL_H_
