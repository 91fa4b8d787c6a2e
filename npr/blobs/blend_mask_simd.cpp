// The SIMD mix of wash and detail: bytes promoted to float lanes, the same
// operations in the same order as combine_scalar, to_u8 by comparisons; and
// the wash and mask lighting of a row of pixels, lanes = pixels, the same
// operations in the same order as wash_row_scalar (IEEE sqrt and divide).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "npr/blobs/blend_mask_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "npr/blobs/blend_mask.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::npr::blobs {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void CombineSimd(const uint8_t* abstract, const uint8_t* mask, const uint8_t* detail, float amount,
                 uint8_t* out, size_t bytes) {
    const hn::ScalableTag<float> df;
    const hn::ScalableTag<int32_t> di;
    const hn::Rebind<uint8_t, decltype(di)> d8;
    const size_t n = hn::Lanes(df);
    const auto k = hn::Set(df, 1.0f / 255.0f), one = hn::Set(df, 1.0f), vamount = hn::Set(df, amount);
    const auto zero = hn::Zero(df), s255 = hn::Set(df, 255.0f), half = hn::Set(df, 0.5f);
    size_t i = 0;
    for (; i + n <= bytes; i += n) {
        const auto A = hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(d8, abstract + i)));
        const auto M = hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(d8, mask + i)));
        const auto D = hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(d8, detail + i)));
        const auto a = hn::Sub(one, hn::Mul(vamount, hn::Sub(one, hn::Mul(M, k))));
        const auto c = hn::Add(hn::Mul(hn::Mul(A, k), a), hn::Mul(hn::Mul(D, k), hn::Sub(one, a)));
        auto q = hn::ConvertTo(di, hn::Add(hn::Mul(c, s255), half));
        q = hn::IfThenElse(hn::RebindMask(di, hn::Ge(c, one)), hn::Set(di, 255), q);
        q = hn::IfThenElseZero(hn::RebindMask(di, hn::Gt(c, zero)), q);
        hn::StoreU(hn::DemoteTo(d8, q), d8, out + i);
    }
    if (i < bytes) combine_scalar(abstract + i, mask + i, detail + i, amount, out + i, bytes - i);
}

template <class D, class V>
V ToU8Lanes(D df, V c) {
    const hn::RebindToSigned<D> di;
    const auto one = hn::Set(df, 1.0f);
    // Clamped to [0, 1] first (the masks below give the same bytes), so no
    // lane converts NaN or an out-of-range value (undefined in EMU128).
    const auto cc = hn::Min(hn::IfThenElseZero(hn::Gt(c, hn::Zero(df)), c), one);
    auto q = hn::ConvertTo(di, hn::Add(hn::Mul(cc, hn::Set(df, 255.0f)), hn::Set(df, 0.5f)));
    q = hn::IfThenElse(hn::RebindMask(di, hn::Ge(c, one)), hn::Set(di, 255), q);
    q = hn::IfThenElseZero(hn::RebindMask(di, hn::Gt(c, hn::Zero(df))), q);
    return hn::BitCast(df, q);
}

// sum_c += dc_c * nl over the lights whose length is positive and n.l/len > 0,
// in light order, as light_terms in blend_mask.cpp.
// The sums come back in s0..s2 (s0 only for one channel): SVE vectors are
// sizeless, so no arrays of them.
template <int Channels, class D, class V>
void LightLanes(D df, const detail::WashLights& ls, V nx, V ny, V nz, V px, V py, V pz, V& s0, V& s1, V& s2) {
    static_assert(Channels == 1 || Channels == 3);
    s0 = hn::Set(df, ls.ambient[0]);
    if (Channels == 3) {
        s1 = hn::Set(df, ls.ambient[1]);
        s2 = hn::Set(df, ls.ambient[2]);
    }
    const auto zero = hn::Zero(df);
    for (const detail::WashLight& l : ls.lights) {
        V dx = hn::Set(df, l.x), dy = hn::Set(df, l.y), dz = hn::Set(df, l.z), len = hn::Set(df, l.len);
        if (l.point) {
            dx = hn::Sub(dx, px);
            dy = hn::Sub(dy, py);
            dz = hn::Sub(dz, pz);
            len = hn::Sqrt(hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz)));
        } else if (!(l.len > 0.0f)) {
            continue;
        }
        const auto dot = hn::Add(hn::Add(hn::Mul(nx, dx), hn::Mul(ny, dy)), hn::Mul(nz, dz));
        const auto nl = hn::Div(dot, len);
        const auto use = hn::And(hn::Gt(len, zero), hn::Gt(nl, zero));
        const auto add = [&](V& sum, int c) {
            sum = hn::IfThenElse(use, hn::Add(sum, hn::Mul(hn::Set(df, l.dc[c]), nl)), sum);
        };
        add(s0, 0);
        if (Channels == 3) {
            add(s1, 1);
            add(s2, 2);
        }
    }
}

void WashRowSimd(const detail::WashLights& scene, const detail::WashLights& blend, glm::vec3 colour,
                 const detail::WashRow& row, int n) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::Rebind<uint8_t, decltype(di)> d8;
    const int lanes = int(hn::Lanes(df));
    // The callers pad their buffers for 16 lanes: a wider vector (SVE at
    // 1024 or 2048 bits) would run past them, so it takes the scalar twin.
    if (lanes > 16) return detail::wash_row_scalar(scene, blend, colour, row, n);
    const auto zero = hn::Zero(df);
    const auto cr = hn::Set(df, colour.r), cg = hn::Set(df, colour.g), cb = hn::Set(df, colour.b);
    for (int i = 0; i < n; i += lanes) {
        auto nx = hn::LoadU(df, row.nx + i), ny = hn::LoadU(df, row.ny + i), nz = hn::LoadU(df, row.nz + i);
        const auto len = hn::Sqrt(hn::Add(hn::Add(hn::Mul(nx, nx), hn::Mul(ny, ny)), hn::Mul(nz, nz)));
        const auto pos = hn::Gt(len, zero);
        nx = hn::IfThenElse(pos, hn::Div(nx, len), zero);
        ny = hn::IfThenElse(pos, hn::Div(ny, len), zero);
        nz = hn::IfThenElse(pos, hn::Div(nz, len), hn::Set(df, 1.0f));
        const auto s = hn::LoadU(df, row.s + i);
        nx = hn::Mul(nx, s);
        ny = hn::Mul(ny, s);
        nz = hn::Mul(nz, s);
        const auto px = hn::LoadU(df, row.px + i), py = hn::LoadU(df, row.py + i),
                   pz = hn::LoadU(df, row.pz + i);
        decltype(nx) w0, w1, w2, m, unused1, unused2;
        LightLanes<3>(df, scene, nx, ny, nz, px, py, pz, w0, w1, w2);
        LightLanes<1>(df, blend, nx, ny, nz, px, py, pz, m, unused1, unused2);
        const auto store = [&](decltype(nx) v, uint8_t* dst) {
            hn::StoreU(hn::DemoteTo(d8, hn::BitCast(di, ToU8Lanes(df, v))), d8, dst);
        };
        store(hn::Mul(cr, w0), row.r + i);
        store(hn::Mul(cg, w1), row.g + i);
        store(hn::Mul(cb, w2), row.b + i);
        store(m, row.a + i);
    }
}

} // namespace HWY_NAMESPACE
} // namespace canopy::npr::blobs
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::npr::blobs {
HWY_EXPORT(CombineSimd);
void combine_simd(const uint8_t* abstract, const uint8_t* mask, const uint8_t* detail, float amount,
                  uint8_t* out, size_t bytes) {
    HWY_DYNAMIC_DISPATCH(CombineSimd)(abstract, mask, detail, amount, out, bytes);
}
HWY_EXPORT(WashRowSimd);
namespace detail {
void wash_row_simd(const WashLights& scene, const WashLights& blend, glm::vec3 colour, const WashRow& row,
                   int n) {
    HWY_DYNAMIC_DISPATCH(WashRowSimd)(scene, blend, colour, row, n);
}
} // namespace detail
} // namespace canopy::npr::blobs
#endif
