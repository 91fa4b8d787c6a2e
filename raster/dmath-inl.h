// raster/dmath-inl.h: Highway SIMD twins of the float functions of
// raster/dmath.hpp (expf, exp2f, log2f, powf) for per-pixel shading kernels.
//
// Promise: every lane gives exactly the bits of the scalar function on that
// lane's inputs, on every Highway target. They are the same IEEE operations
// in the same order as raster/dmath.cpp (plain Mul/Add/Sub/Div, no MulAdd, no
// approximate reciprocal); special cases are computed for all lanes and then
// chosen with masks, so a NaN result is the canonical quiet NaN as in the
// scalar code. Keep the two files in step: tests/raster_dmath compares them.
//
// Use as any "-inl.h" header, from code compiled once per target through
// hwy/foreach_target.h (include it after hwy/highway.h, inside no namespace):
//   #include "raster/dmath-inl.h"
//   ... canopy::dmath::HWY_NAMESPACE::PowF(d, x, y) ...

// Per-target include guard: the toggle flips each time foreach_target.h
// re-includes the file for the next target.
#if defined(CANOPY_DMATH_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef CANOPY_DMATH_INL_H_
#undef CANOPY_DMATH_INL_H_
#else
#define CANOPY_DMATH_INL_H_
#endif

#include <cstdint>
#include <limits>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace canopy::dmath::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

namespace detail {

// Pairs hi + lo come back through two references: SVE vectors are sizeless,
// so no struct may hold them.

// Dekker's exact product (Veltkamp split by 4097 = 2^12 + 1).
template <class D>
HWY_INLINE void TwoProdF(D d, hn::Vec<D> a, hn::Vec<D> b, hn::Vec<D>& hi, hn::Vec<D>& lo) {
    const auto split = hn::Set(d, 4097.0f);
    const auto p = hn::Mul(a, b);
    const auto ca = hn::Mul(split, a);
    const auto ah = hn::Sub(ca, hn::Sub(ca, a));
    const auto al = hn::Sub(a, ah);
    const auto cb = hn::Mul(split, b);
    const auto bh = hn::Sub(cb, hn::Sub(cb, b));
    const auto bl = hn::Sub(b, bh);
    const auto err = hn::Add(hn::Add(hn::Add(hn::Sub(hn::Mul(ah, bh), p), hn::Mul(ah, bl)), hn::Mul(al, bh)),
                             hn::Mul(al, bl));
    hi = p;
    lo = err;
}

// 2^(hi + lo); lanes with NaN are fixed by the caller.
template <class D>
HWY_INLINE hn::Vec<D> Exp2FF(D d, hn::Vec<D> hi, hn::Vec<D> lo) {
    const hn::RebindToSigned<D> di;
    const auto magic = hn::Set(d, 12582912.0f);
    const auto k = hn::Sub(hn::Add(hi, magic), magic);
    const auto f = hn::Add(hn::Sub(hi, k), lo);
    auto p = hn::Set(d, 0x1.ffcbfcp-17f);
    p = hn::Add(hn::Set(d, 0x1.430912p-13f), hn::Mul(f, p));
    p = hn::Add(hn::Set(d, 0x1.5d87fep-10f), hn::Mul(f, p));
    p = hn::Add(hn::Set(d, 0x1.3b2ab6p-7f), hn::Mul(f, p));
    p = hn::Add(hn::Set(d, 0x1.c6b08ep-5f), hn::Mul(f, p));
    p = hn::Add(hn::Set(d, 0x1.ebfbe0p-3f), hn::Mul(f, p));
    p = hn::Add(hn::Set(d, 0x1.62e430p-1f), hn::Mul(f, p));
    p = hn::Add(hn::Set(d, 1.0f), hn::Mul(f, p));
    // Lanes outside [-151, 128] are replaced below; clamp k so their integer
    // work stays harmless.
    const auto kc = hn::Min(hn::Max(k, hn::Set(d, -151.0f)), hn::Set(d, 128.0f));
    const auto ki = hn::ConvertTo(di, kc);
    const auto k1 = hn::ShiftRight<1>(ki);
    const auto k2 = hn::Sub(ki, k1);
    const auto bias = hn::Set(di, 127);
    const auto s1 = hn::BitCast(d, hn::ShiftLeft<23>(hn::Add(k1, bias)));
    const auto s2 = hn::BitCast(d, hn::ShiftLeft<23>(hn::Add(k2, bias)));
    auto r = hn::Mul(hn::Mul(p, s1), s2);
    r = hn::IfThenElse(hn::Gt(hi, hn::Set(d, 128.0f)), hn::Inf(d), r);
    r = hn::IfThenElse(hn::Lt(hi, hn::Set(d, -151.0f)), hn::Zero(d), r);
    return r;
}

// log2(x) as hi + lo for finite x > 0 (other lanes: garbage, fixed by the caller).
template <class D>
HWY_INLINE void Log2FF(D d, hn::Vec<D> x, hn::Vec<D>& hi, hn::Vec<D>& lo_out) {
    const hn::RebindToSigned<D> di;
    const auto denorm = hn::Lt(x, hn::Set(d, 0x1p-126f));
    x = hn::IfThenElse(denorm, hn::Mul(x, hn::Set(d, 0x1p23f)), x);
    auto e = hn::IfThenElseZero(denorm, hn::Set(d, -23.0f));
    const auto b = hn::BitCast(di, x);
    const auto mant = hn::And(b, hn::Set(di, 0x7fffff));
    auto ex = hn::Sub(hn::ShiftRight<23>(b), hn::Set(di, 127));
    const auto big = hn::Gt(mant, hn::Set(di, 0x3504f3));
    const auto mbits = hn::Or(mant, hn::IfThenElse(big, hn::Set(di, 0x3f000000), hn::Set(di, 0x3f800000)));
    ex = hn::IfThenElse(big, hn::Add(ex, hn::Set(di, 1)), ex);
    const auto m = hn::BitCast(d, mbits);
    e = hn::Add(e, hn::ConvertTo(d, ex));
    const auto two = hn::Set(d, 2.0f);
    const auto f = hn::Sub(m, hn::Set(d, 1.0f));
    const auto dh = hn::Add(two, f);
    const auto dl = hn::Sub(f, hn::Sub(dh, two));
    const auto sh = hn::Div(f, dh);
    hn::Vec<D> p_hi, p_lo;
    TwoProdF(d, sh, dh, p_hi, p_lo);
    const auto sl = hn::Div(hn::Sub(hn::Sub(hn::Sub(f, p_hi), p_lo), hn::Mul(sh, dl)), dh);
    const auto z = hn::Mul(sh, sh);
    auto t = hn::Set(d, 2.0f / 11.0f);
    t = hn::Add(hn::Set(d, 2.0f / 9.0f), hn::Mul(z, t));
    t = hn::Add(hn::Set(d, 2.0f / 7.0f), hn::Mul(z, t));
    t = hn::Add(hn::Set(d, 2.0f / 5.0f), hn::Mul(z, t));
    t = hn::Add(hn::Set(d, 2.0f / 3.0f), hn::Mul(z, t));
    t = hn::Mul(hn::Mul(sh, z), t);
    const auto A = hn::Mul(two, sh);
    const auto B = hn::Add(hn::Mul(two, sl), t);
    const auto Lh = hn::Set(d, 0x1.715476p+0f);
    const auto Ll = hn::Set(d, 0x1.4ae0c0p-26f);
    hn::Vec<D> q_hi, q_lo;
    TwoProdF(d, A, Lh, q_hi, q_lo);
    const auto ql = hn::Add(q_lo, hn::Add(hn::Mul(A, Ll), hn::Mul(B, Lh)));
    const auto S = hn::Add(e, q_hi);
    const auto err = hn::Sub(q_hi, hn::Sub(S, e));
    const auto lo = hn::Add(err, ql);
    const auto H = hn::Add(S, lo);
    const auto bb = hn::Sub(H, S);
    const auto L = hn::Add(hn::Sub(S, hn::Sub(H, bb)), hn::Sub(lo, bb));
    hi = H;
    lo_out = L;
}

template <class D>
HWY_INLINE hn::Vec<D> NaNF(D d) {
    return hn::Set(d, std::numeric_limits<float>::quiet_NaN());
}

// float(r), as a C++ conversion rounds it: some targets' DemoteTo clamps
// to the largest float instead of giving infinity, so the lanes from
// FLT_MAX + half an ulp on (ties go to the even infinity) are set apart.
template <class DF, class DD>
HWY_INLINE hn::Vec<DF> DemoteF(DF df, DD dd, hn::Vec<DD> r) {
    const auto over = hn::IfThenElseZero(hn::Ge(r, hn::Set(dd, 0x1.ffffffp127)), hn::Set(dd, 1.0));
    return hn::IfThenElse(hn::Gt(hn::DemoteTo(df, over), hn::Set(df, 0.5f)), hn::Inf(df),
                          hn::DemoteTo(df, r));
}

// x^n for the whole n = y of the `whole` lanes (others: anything), as the
// scalar powf: in double, r *= p for each set bit of n from the lowest, p
// squared after each, then rounded to float. One exponent for every lane
// (the usual case: one material) needs no per-lane selects; the products are
// the same either way.
template <class D>
HWY_INLINE hn::Vec<D> PowWholeF(D d, hn::Vec<D> x, hn::Vec<D> y, hn::Mask<D> whole) {
#if HWY_TARGET == HWY_SCALAR
    const hn::Rebind<double, D> dd;
    const hn::Rebind<int64_t, D> di64;
    const hn::RebindToSigned<D> di;
    const auto n = hn::PromoteTo(di64, hn::ConvertTo(di, hn::IfThenElseZero(whole, y)));
    auto p = hn::PromoteTo(dd, x);
    auto r = hn::Set(dd, 1.0);
    for (int k = 0; k < 9; ++k) {
        const auto bit = hn::RebindMask(dd, hn::TestBit(n, hn::Set(di64, int64_t(1) << k)));
        r = hn::IfThenElse(bit, hn::Mul(r, p), r);
        p = hn::Mul(p, p);
    }
    return DemoteF(d, dd, r);
#else
    const hn::Half<D> dh;
    const hn::Rebind<double, decltype(dh)> dd;
    const hn::Rebind<int64_t, decltype(dh)> di64;
    const hn::RebindToSigned<decltype(dh)> dih;
    const hn::RebindToSigned<D> di;
    auto plo = hn::PromoteTo(dd, hn::LowerHalf(dh, x));
    auto phi = hn::PromoteTo(dd, hn::UpperHalf(dh, x));
    auto rlo = hn::Set(dd, 1.0), rhi = hn::Set(dd, 1.0);
    const float y0 = hn::GetLane(y);
    if (hn::AllTrue(d, hn::Eq(y, hn::Set(d, y0)))) {
        const int n = int(y0); // in [1, 256]: the caller's lanes are all whole
        for (int k = 0; (n >> k) != 0; ++k) {
            if ((n >> k) & 1) {
                rlo = hn::Mul(rlo, plo);
                rhi = hn::Mul(rhi, phi);
            }
            plo = hn::Mul(plo, plo);
            phi = hn::Mul(phi, phi);
        }
    } else {
        const auto n = hn::ConvertTo(di, hn::IfThenElseZero(whole, y)); // 0 in the other lanes
        const auto nlo = hn::PromoteTo(di64, hn::LowerHalf(dih, n));
        const auto nhi = hn::PromoteTo(di64, hn::UpperHalf(dih, n));
        for (int k = 0; k < 9; ++k) {
            const auto b = hn::Set(di64, int64_t(1) << k);
            rlo = hn::IfThenElse(hn::RebindMask(dd, hn::TestBit(nlo, b)), hn::Mul(rlo, plo), rlo);
            rhi = hn::IfThenElse(hn::RebindMask(dd, hn::TestBit(nhi, b)), hn::Mul(rhi, phi), rhi);
            plo = hn::Mul(plo, plo);
            phi = hn::Mul(phi, phi);
        }
    }
    return hn::Combine(d, DemoteF(dh, dd, rhi), DemoteF(dh, dd, rlo));
#endif
}

} // namespace detail

// 2^x, lane by lane equal to canopy::dmath::exp2f.
template <class D>
HWY_INLINE hn::Vec<D> Exp2F(D d, hn::Vec<D> x) {
    const auto r = detail::Exp2FF(d, x, hn::Zero(d));
    return hn::IfThenElse(hn::IsNaN(x), detail::NaNF(d), r);
}

// e^x, lane by lane equal to canopy::dmath::expf.
template <class D>
HWY_INLINE hn::Vec<D> ExpF(D d, hn::Vec<D> x) {
    // Clamp first so the split in TwoProdF cannot overflow (those lanes are
    // replaced below anyway).
    const auto xc = hn::Min(hn::Max(x, hn::Set(d, -110.0f)), hn::Set(d, 100.0f));
    hn::Vec<D> t_hi, t_lo;
    detail::TwoProdF(d, xc, hn::Set(d, 0x1.715476p+0f), t_hi, t_lo);
    const auto lo = hn::Add(t_lo, hn::Mul(xc, hn::Set(d, 0x1.4ae0c0p-26f)));
    auto r = detail::Exp2FF(d, t_hi, lo);
    r = hn::IfThenElse(hn::Gt(x, hn::Set(d, 100.0f)), hn::Inf(d), r);
    r = hn::IfThenElse(hn::Lt(x, hn::Set(d, -110.0f)), hn::Zero(d), r);
    return hn::IfThenElse(hn::IsNaN(x), detail::NaNF(d), r);
}

// log2(x), lane by lane equal to canopy::dmath::log2f.
template <class D>
HWY_INLINE hn::Vec<D> Log2F(D d, hn::Vec<D> x) {
    const auto inf = hn::Inf(d);
    // Keep the garbage lanes finite and positive.
    const auto ok = hn::And(hn::Gt(x, hn::Zero(d)), hn::Lt(x, inf));
    const auto xs = hn::IfThenElse(ok, x, hn::Set(d, 1.0f));
    hn::Vec<D> l_hi, l_lo;
    detail::Log2FF(d, xs, l_hi, l_lo);
    auto r = hn::Add(l_hi, l_lo);
    r = hn::IfThenElse(hn::Eq(x, inf), inf, r);
    r = hn::IfThenElse(hn::Eq(x, hn::Zero(d)), hn::Neg(inf), r);
    const auto bad = hn::Or(hn::IsNaN(x), hn::Lt(x, hn::Zero(d)));
    return hn::IfThenElse(bad, detail::NaNF(d), r);
}

// x^y for x >= 0, lane by lane equal to canopy::dmath::powf
// (powf(0, y > 0) == 0, powf(x, 0) == powf(1, y) == 1, NaN for x < 0).
template <class D>
HWY_INLINE hn::Vec<D> PowF(D d, hn::Vec<D> x, hn::Vec<D> y) {
    const auto zero = hn::Zero(d);
    const auto one = hn::Set(d, 1.0f);
    const auto inf = hn::Inf(d);
    const auto lim = hn::Set(d, 256.0f);
    // Whole exponents in [1, 256] square and multiply (the scalar powf's rule).
    const auto whole = hn::And(hn::And(hn::Ge(y, one), hn::Le(y, lim)), hn::Eq(y, hn::Round(y)));
    hn::Vec<D> r;
    if (hn::AllTrue(d, whole)) {
        r = detail::PowWholeF(d, x, y, whole);
    } else {
        const auto ok = hn::And(hn::Gt(x, zero), hn::Lt(x, inf));
        const auto xs = hn::IfThenElse(ok, x, one);
        hn::Vec<D> l_hi, l_lo;
        detail::Log2FF(d, xs, l_hi, l_lo);
        const auto ph = hn::Mul(y, l_hi);
        const auto in_range = hn::And(hn::Le(ph, lim), hn::Ge(ph, hn::Neg(lim)));
        // Lanes out of range (or NaN) go through the product with y = 0.
        const auto ys = hn::IfThenElseZero(in_range, y);
        hn::Vec<D> p_hi, p_lo;
        detail::TwoProdF(d, ys, l_hi, p_hi, p_lo);
        const auto lo = hn::Add(p_lo, hn::Mul(ys, l_lo));
        r = detail::Exp2FF(d, p_hi, lo);
        r = hn::IfThenElse(hn::Lt(ph, hn::Neg(lim)), zero, r);
        r = hn::IfThenElse(hn::Gt(ph, lim), inf, r);
        if (!hn::AllFalse(d, whole)) r = hn::IfThenElse(whole, detail::PowWholeF(d, x, y, whole), r);
    }
    const auto ypos = hn::Gt(y, zero);
    r = hn::IfThenElse(hn::Eq(x, inf), hn::IfThenElse(ypos, inf, zero), r);
    r = hn::IfThenElse(hn::Eq(x, zero), hn::IfThenElse(ypos, zero, inf), r);
    r = hn::IfThenElse(hn::Or(hn::Eq(y, zero), hn::Eq(x, one)), one, r);
    const auto bad = hn::Or(hn::Or(hn::IsNaN(x), hn::IsNaN(y)), hn::Lt(x, zero));
    return hn::IfThenElse(bad, detail::NaNF(d), r);
}

} // namespace canopy::dmath::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif // CANOPY_DMATH_INL_H_
