// The SIMD B-spline: spans in lanes, the same weights and the same order of
// operations as bspline_scalar, so the same bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "npr/blobs/bspline_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include <vector>

#include "npr/blobs/bspline.hpp"
#include "npr/blobs/limits.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::npr::blobs::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void BsplineSimd(const float* xs, const float* ys, int n, const float* weights, int samples, float* ox,
                 float* oy) {
    const hn::ScalableTag<float> df;
    const int lanes = int(hn::Lanes(df));
    // ex[k] = P[(k - 1) mod n], long enough for whole vectors at every span:
    // on the stack for an outline's points (at most kMaxControlPoints), on
    // the heap only beyond.
    const int len = n + 3 + lanes;
    constexpr int kOnStack = limits::kMaxControlPoints + 3 + 64;
    float sx[kOnStack], sy[kOnStack];
    std::vector<float> hx, hy;
    float* ex = sx;
    float* ey = sy;
    if (len > kOnStack) {
        hx.resize(size_t(len));
        hy.resize(size_t(len));
        ex = hx.data();
        ey = hy.data();
    }
    for (int k = 0; k < len; ++k) {
        const int i = ((k - 1) % n + n) % n;
        ex[k] = xs[i];
        ey[k] = ys[i];
    }
    HWY_ALIGN float tx[64], ty[64];
    for (int i = 0; i < n; i += lanes) {
        const auto x0 = hn::LoadU(df, &ex[size_t(i)]), x1 = hn::LoadU(df, &ex[size_t(i + 1)]);
        const auto x2 = hn::LoadU(df, &ex[size_t(i + 2)]), x3 = hn::LoadU(df, &ex[size_t(i + 3)]);
        const auto y0 = hn::LoadU(df, &ey[size_t(i)]), y1 = hn::LoadU(df, &ey[size_t(i + 1)]);
        const auto y2 = hn::LoadU(df, &ey[size_t(i + 2)]), y3 = hn::LoadU(df, &ey[size_t(i + 3)]);
        for (int j = 0; j < samples; ++j) {
            const float* w = weights + 4 * j;
            const auto w0 = hn::Set(df, w[0]), w1 = hn::Set(df, w[1]), w2 = hn::Set(df, w[2]),
                       w3 = hn::Set(df, w[3]);
            const auto x =
                hn::Add(hn::Add(hn::Add(hn::Mul(w0, x0), hn::Mul(w1, x1)), hn::Mul(w2, x2)), hn::Mul(w3, x3));
            const auto y =
                hn::Add(hn::Add(hn::Add(hn::Mul(w0, y0), hn::Mul(w1, y1)), hn::Mul(w2, y2)), hn::Mul(w3, y3));
            hn::Store(x, df, tx);
            hn::Store(y, df, ty);
            for (int l = 0; l < lanes && i + l < n; ++l) {
                ox[(i + l) * samples + j] = tx[l];
                oy[(i + l) * samples + j] = ty[l];
            }
        }
    }
}

} // namespace HWY_NAMESPACE
} // namespace canopy::npr::blobs::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::npr::blobs::detail {
HWY_EXPORT(BsplineSimd);
void bspline_simd(const float* xs, const float* ys, int n, const float* weights, int samples, float* ox,
                  float* oy) {
    HWY_DYNAMIC_DISPATCH(BsplineSimd)(xs, ys, n, weights, samples, ox, oy);
}
} // namespace canopy::npr::blobs::detail
#endif
