// The SIMD outline: the pixels of a row in lanes, the same float operations
// in the same order as outline_row_scalar (clamps as min/max, IEEE sqrt).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "npr/blobs/outline_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "npr/blobs/outline.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::npr::blobs::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Buffers hold at least x1 rounded up to whole vectors (outline_ink pads).
void OutlineRowSimd(const OutlineEdge& e, const uint8_t* inside, float* ink, int y, int x0, int x1) {
    const hn::ScalableTag<float> df;
    const hn::ScalableTag<int32_t> di;
    const hn::Rebind<uint8_t, decltype(di)> d8;
    const int n = int(hn::Lanes(df));
    // The callers pad their buffers for 16 lanes: a wider vector (SVE at
    // 1024 or 2048 bits) would run past them, so it takes the scalar twin.
    if (n > 16) return outline_row_scalar(e, inside, ink, y, x0, x1);
    const float dxs = e.bx - e.ax, dys = e.by - e.ay;
    const float len2 = dxs * dxs + dys * dys;
    const float invs = len2 > 0.0f ? 1.0f / len2 : 0.0f;
    const float qys = float(y) + 0.5f - e.ay;
    const auto dx = hn::Set(df, dxs), dy = hn::Set(df, dys), inv = hn::Set(df, invs), qy = hn::Set(df, qys);
    const auto zero = hn::Zero(df), one = hn::Set(df, 1.0f), half = hn::Set(df, 0.5f);
    const auto wa = hn::Set(df, e.wa), dw = hn::Set(df, e.wb - e.wa);
    const auto iota = hn::Iota(df, 0.0f);
    for (int x = x0; x < x1; x += n) {
        const auto qx = hn::Sub(hn::Add(hn::Add(hn::Set(df, float(x)), iota), half), hn::Set(df, e.ax));
        const auto t = hn::Min(hn::Max(hn::Mul(hn::Add(hn::Mul(qx, dx), hn::Mul(qy, dy)), inv), zero), one);
        const auto rx = hn::Sub(qx, hn::Mul(t, dx)), ry = hn::Sub(qy, hn::Mul(t, dy));
        const auto d = hn::Sqrt(hn::Add(hn::Mul(rx, rx), hn::Mul(ry, ry)));
        const auto w = hn::Add(wa, hn::Mul(dw, t));
        const auto cin = hn::Min(hn::Max(hn::Sub(hn::Add(w, half), d), zero), one);
        const auto cout = hn::Min(hn::Max(hn::Sub(half, d), zero), one);
        const auto in =
            hn::RebindMask(df, hn::Ne(hn::PromoteTo(di, hn::LoadU(d8, inside + x)), hn::Zero(di)));
        const auto c = hn::IfThenElse(in, cin, cout);
        const auto live = hn::RebindMask(df, hn::Lt(hn::Iota(di, 0), hn::Set(di, x1 - x)));
        const auto old = hn::LoadU(df, ink + x);
        hn::StoreU(hn::IfThenElse(live, hn::Max(old, c), old), df, ink + x);
    }
}

} // namespace HWY_NAMESPACE
} // namespace canopy::npr::blobs::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::npr::blobs::detail {
HWY_EXPORT(OutlineRowSimd);
void outline_row_simd(const OutlineEdge& e, const uint8_t* inside, float* ink, int y, int x0, int x1) {
    HWY_DYNAMIC_DISPATCH(OutlineRowSimd)(e, inside, ink, y, x0, x1);
}
} // namespace canopy::npr::blobs::detail
#endif
