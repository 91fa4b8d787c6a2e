// The SIMD twin of transform_scalar (rasterizer.cpp): vertices in lanes,
// the clip-space product in float and the projection to 24.8 fixed point in
// double, with the reference's operations in its order, so every target gives
// its bits. Lanes follow the double vector (a float vector of the same lane
// count holds the float stage).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/transform_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "raster/pipeline.hpp"

static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::vec4) == 4 * sizeof(float),
              "positions and clip coordinates are read and written as packed floats");

HWY_BEFORE_NAMESPACE();
namespace canopy::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

size_t TransformSimd(const TransformParams& tp, const glm::vec3* pos, size_t n, glm::vec4* clip,
                     ClipMesh::Screen* screen) {
    const hn::ScalableTag<double> dd;
    const hn::Rebind<float, decltype(dd)> df;
    const hn::Rebind<int32_t, decltype(dd)> di;
    const hn::Rebind<uint32_t, decltype(dd)> du;
    const size_t lanes = hn::Lanes(dd);
    constexpr size_t kMax = 64; // more lanes than any target has
    if (lanes > kMax) return 0;
    alignas(64) float sz[kMax], sw[kMax];
    alignas(64) int32_t sx[kMax], sy[kMax];
    alignas(64) uint32_t sc[kMax];
    const float* m = tp.m;
    const auto gx = hn::Set(df, tp.gx), gy = hn::Set(df, tp.gy);
    const auto half = hn::Set(dd, 0.5), sub = hn::Set(dd, double(limits::kSubpixel));
    const auto width = hn::Set(dd, double(tp.width)), height = hn::Set(dd, double(tp.height));
    const auto lim = hn::Set(dd, double(1 << 30));
    const auto bit = [&](auto mask, uint32_t b) {
        return hn::IfThenElseZero(hn::RebindMask(du, mask), hn::Set(du, b));
    };
    size_t i = 0;
    for (; i + lanes <= n; i += lanes) {

        hn::Vec<decltype(df)> px, py, pz;
        hn::LoadInterleaved3(df, &pos[i].x, px, py, pz);
        // Row r of the clip-space product (no arrays of vectors: SVE's are sizeless).
        const auto row = [&](int r) {
            return hn::Add(
                hn::Add(hn::Add(hn::Mul(hn::Set(df, m[r]), px), hn::Mul(hn::Set(df, m[4 + r]), py)),
                        hn::Mul(hn::Set(df, m[8 + r]), pz)),
                hn::Set(df, m[12 + r]));
        };
        const auto cx = row(0), cy = row(1), cz = row(2), cw = row(3);
        hn::StoreInterleaved4(cx, cy, cz, cw, df, &clip[i].x);
        const auto finite =
            hn::And(hn::And(hn::IsFinite(cx), hn::IsFinite(cy)), hn::And(hn::IsFinite(cz), hn::IsFinite(cw)));
        const auto ncw = hn::Neg(cw);
        auto code = hn::Or(bit(hn::Lt(cz, ncw), kOutNear), bit(hn::Gt(cz, cw), kOutFar));
        code = hn::Or(code, hn::Or(bit(hn::Lt(cx, ncw), kOutLeft), bit(hn::Gt(cx, cw), kOutRight)));
        code = hn::Or(code, hn::Or(bit(hn::Lt(cy, ncw), kOutBottom), bit(hn::Gt(cy, cw), kOutTop)));
        code = hn::Or(code,
                      bit(hn::Or(hn::Gt(hn::Abs(cx), hn::Mul(gx, cw)), hn::Gt(hn::Abs(cy), hn::Mul(gy, cw))),
                          kOutGuard));
        // project_vertex, in double.
        const auto x = hn::PromoteTo(dd, cx), y = hn::PromoteTo(dd, cy);
        const auto z = hn::PromoteTo(dd, cz), w = hn::PromoteTo(dd, cw);
        const auto inv = hn::Div(hn::Set(dd, 1.0), w);
        const auto fsx = hn::Mul(hn::Add(hn::Mul(hn::Mul(x, inv), half), half), width);
        const auto fsy = hn::Mul(hn::Sub(half, hn::Mul(hn::Mul(y, inv), half)), height);
        const auto fx = hn::Floor(hn::Add(hn::Mul(fsx, sub), half));
        const auto fy = hn::Floor(hn::Add(hn::Mul(fsy, sub), half));
        const auto okd = hn::And(hn::And(hn::IsFinite(fx), hn::IsFinite(fy)),
                                 hn::And(hn::Le(hn::Abs(fx), lim), hn::Le(hn::Abs(fy), lim)));
        // Masks do not change lane size: carry the flag over as a value.
        const auto ok = hn::RebindMask(
            du, hn::Gt(hn::DemoteTo(df, hn::IfThenElseZero(okd, hn::Set(dd, 1.0))), hn::Zero(df)));
        const auto fin = hn::RebindMask(du, finite);
        const auto clipped = hn::Ne(hn::And(code, hn::Set(du, kNeedsClip)), hn::Zero(du));
        // Lanes that keep a projection: finite, no clipping needed, in range.
        const auto keep = hn::AndNot(clipped, hn::And(fin, ok));
        const auto nonfinite = hn::Set(du, kOutNonFinite);
        auto oc = hn::IfThenElse(fin, code, nonfinite);
        oc = hn::IfThenElse(hn::AndNot(clipped, hn::AndNot(ok, fin)), hn::Or(code, nonfinite), oc);
        const auto keepi = hn::RebindMask(di, keep);
        // Lanes outside `okd` are zeroed before the demotion (keep is a subset
        // of ok), so no NaN is converted to int: undefined in Highway's EMU128.
        const auto ix = hn::IfThenElseZero(keepi, hn::DemoteTo(di, hn::IfThenElseZero(okd, fx)));
        const auto iy = hn::IfThenElseZero(keepi, hn::DemoteTo(di, hn::IfThenElseZero(okd, fy)));
        const auto zf = hn::DemoteTo(df, hn::Add(hn::Mul(hn::Mul(z, inv), half), half));
        const auto wf = hn::DemoteTo(df, inv);
        const auto keepf = hn::RebindMask(df, keep);
        hn::Store(ix, di, sx);
        hn::Store(iy, di, sy);
        hn::Store(hn::IfThenElseZero(keepf, zf), df, sz);
        hn::Store(hn::IfThenElseZero(keepf, wf), df, sw);
        hn::Store(oc, du, sc);
        for (size_t k = 0; k < lanes; ++k) {
            ClipMesh::Screen& s = screen[i + k];
            s.x = sx[k];
            s.y = sy[k];
            s.z = sz[k];
            s.inv_w = sw[k];
            s.outcode = sc[k];
        }
    }
    return i;
}

} // namespace HWY_NAMESPACE
} // namespace canopy::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::raster::detail {
HWY_EXPORT(TransformSimd);
size_t transform_simd(const TransformParams& tp, const glm::vec3* pos, size_t n, glm::vec4* clip,
                      ClipMesh::Screen* screen) {
    return HWY_DYNAMIC_DISPATCH(TransformSimd)(tp, pos, n, clip, screen);
}
} // namespace canopy::raster::detail
#endif
