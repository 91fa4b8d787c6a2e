// The SIMD shrink-wrap: control points in lanes, the same float operations
// in the same order as shrink_points_scalar, so the same bits. The mask
// lookup is per lane (a byte gather); the steps are vector arithmetic.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "npr/blobs/shrink_wrap_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "npr/blobs/limits.hpp"
#include "npr/blobs/shrink_wrap.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::npr::blobs::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Arrays must hold n rounded up to whole vectors (shrink_wrap pads by 16).
void ShrinkPointsSimd(const CoverageMask& mask, float cx, float cy, float step, float* xs, float* ys,
                      int* steps, uint8_t* landed, int n) {
    const hn::ScalableTag<float> df;
    const hn::ScalableTag<int32_t> di;
    const int lanes = int(hn::Lanes(df));
    // The callers pad their buffers for 16 lanes: a wider vector (SVE at
    // 1024 or 2048 bits) would run past them, so it takes the scalar twin.
    if (lanes > 16) return shrink_points_scalar(mask, cx, cy, step, xs, ys, steps, landed, n);
    const auto vcx = hn::Set(df, cx), vcy = hn::Set(df, cy), vstep = hn::Set(df, step);
    const auto zero = hn::Zero(df), w = hn::Set(df, float(mask.width)), h = hn::Set(df, float(mask.height));
    HWY_ALIGN float tx[64], ty[64];
    HWY_ALIGN int32_t tc[64];
    for (int base = 0; base < n; base += lanes) {
        auto x = hn::LoadU(df, xs + base), y = hn::LoadU(df, ys + base);
        auto done = hn::Lt(hn::Iota(di, 0), hn::Set(di, 0)); // all false
        auto nsteps = hn::Zero(di);
        const auto live = hn::Lt(hn::Iota(di, 0), hn::Set(di, n - base));
        for (int s = 0;; ++s) {
            const auto inr =
                hn::And(hn::And(hn::Ge(x, zero), hn::Ge(y, zero)), hn::And(hn::Lt(x, w), hn::Lt(y, h)));
            hn::Store(x, df, tx);
            hn::Store(y, df, ty);
            hn::Store(hn::IfThenElseZero(hn::RebindMask(di, inr), hn::Set(di, 1)), di, tc);
            for (int j = 0; j < lanes; ++j)
                if (tc[j])
                    tc[j] =
                        mask.covered[size_t(int(ty[j])) * size_t(mask.width) + size_t(int(tx[j]))] ? 1 : 0;
            const auto cov = hn::Ne(hn::Load(di, tc), hn::Zero(di));
            done = hn::Or(done, cov);
            if (hn::AllTrue(di, hn::Or(done, hn::Not(live))) || s == limits::kMaxShrinkSteps) break;
            const auto move = hn::RebindMask(df, hn::Not(done));
            x = hn::IfThenElse(move, hn::Add(x, hn::Mul(vstep, hn::Sub(vcx, x))), x);
            y = hn::IfThenElse(move, hn::Add(y, hn::Mul(vstep, hn::Sub(vcy, y))), y);
            nsteps = hn::Add(nsteps, hn::IfThenElseZero(hn::Not(done), hn::Set(di, 1)));
        }
        const auto hit = hn::RebindMask(df, done);
        hn::StoreU(hn::IfThenElse(hit, x, vcx), df, xs + base);
        hn::StoreU(hn::IfThenElse(hit, y, vcy), df, ys + base);
        hn::StoreU(nsteps, di, steps + base);
        hn::Store(hn::IfThenElseZero(done, hn::Set(di, 1)), di, tc);
        for (int j = 0; j < lanes && base + j < n; ++j) landed[base + j] = uint8_t(tc[j]);
    }
}

} // namespace HWY_NAMESPACE
} // namespace canopy::npr::blobs::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::npr::blobs::detail {
HWY_EXPORT(ShrinkPointsSimd);
void shrink_points_simd(const CoverageMask& mask, float cx, float cy, float step, float* xs, float* ys,
                        int* steps, uint8_t* landed, int n) {
    HWY_DYNAMIC_DISPATCH(ShrinkPointsSimd)(mask, cx, cy, step, xs, ys, steps, landed, n);
}
} // namespace canopy::npr::blobs::detail
#endif
