// The SIMD twin of light_row_scalar: pixels in lanes, the same operations in
// the same order, so every target gives the reference's bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/shade_phong_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "raster/dmath-inl.h"
#include "raster/shade_phong.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D, class V>
V Dot3(D, V ax, V ay, V az, V bx, V by, V bz) {
    return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
}

template <class D, class V>
void Normalize(D d, V& x, V& y, V& z) {
    const V len = hn::Sqrt(Dot3(d, x, y, z, x, y, z));
    const V inv =
        hn::Div(hn::Set(d, 1.0f), hn::IfThenElse(hn::Gt(len, hn::Set(d, 1e-20f)), len, hn::Set(d, 1e-20f)));
    x = hn::Mul(x, inv);
    y = hn::Mul(y, inv);
    z = hn::Mul(z, inv);
}

// The lighting of one vector of pixels: light_row_scalar's operations.
template <class D, class V>
HWY_INLINE void LightVector(D d, const LightingSetup& ls, V nx, V ny, V nz, V px, V py, V pz, V kr, V kg,
                            V kb, V sr, V sg, V sb, V shin, V& r, V& g, V& b) {
    const auto zero = hn::Zero(d);
    Normalize(d, nx, ny, nz);
    auto vx = hn::Set(d, ls.ex), vy = hn::Set(d, ls.ey), vz = hn::Set(d, ls.ez);
    if (!ls.orthographic) {
        vx = hn::Sub(vx, px);
        vy = hn::Sub(vy, py);
        vz = hn::Sub(vz, pz);
        Normalize(d, vx, vy, vz);
    }
    r = hn::Mul(hn::Set(d, ls.ambient_r), kr);
    g = hn::Mul(hn::Set(d, ls.ambient_g), kg);
    b = hn::Mul(hn::Set(d, ls.ambient_b), kb);
    for (int k = 0; k < ls.count; ++k) {
        const PreparedLight& L = ls.lights[k];
        auto lx = hn::Set(d, L.x), ly = hn::Set(d, L.y), lz = hn::Set(d, L.z);
        if (L.point) {
            lx = hn::Sub(lx, px);
            ly = hn::Sub(ly, py);
            lz = hn::Sub(lz, pz);
            Normalize(d, lx, ly, lz);
        }
        const auto ndl = Dot3(d, nx, ny, nz, lx, ly, lz);
        const auto lit = hn::Gt(ndl, zero);
        const auto dif = hn::IfThenElseZero(lit, ndl);
        const auto two = hn::Add(ndl, ndl);
        const auto rx = hn::Sub(hn::Mul(two, nx), lx);
        const auto ry = hn::Sub(hn::Mul(two, ny), ly);
        const auto rz = hn::Sub(hn::Mul(two, nz), lz);
        auto rdv = Dot3(d, rx, ry, rz, vx, vy, vz);
        const auto pos = hn::Gt(rdv, zero);
        rdv = hn::IfThenElseZero(pos, rdv);
        // A vector needs powf only if a lit lane has rdv > 0 or an exponent
        // that is not > 0: powf(0, y > 0) is 0, and unlit lanes are 0 anyway.
        const auto need = hn::And(lit, hn::Or(pos, hn::Not(hn::Gt(shin, zero))));
        const auto s = hn::AllFalse(d, need)
                           ? zero
                           : hn::IfThenElseZero(lit, canopy::dmath::HWY_NAMESPACE::PowF(d, rdv, shin));
        const auto dd = hn::Mul(hn::Set(d, L.diffuse), dif);
        const auto ss = hn::Mul(hn::Set(d, L.specular), s);
        r = hn::Add(r, hn::Mul(hn::Set(d, L.cr), hn::Add(hn::Mul(dd, kr), hn::Mul(ss, sr))));
        g = hn::Add(g, hn::Mul(hn::Set(d, L.cg), hn::Add(hn::Mul(dd, kg), hn::Mul(ss, sg))));
        b = hn::Add(b, hn::Mul(hn::Set(d, L.cb), hn::Add(hn::Mul(dd, kb), hn::Mul(ss, sb))));
    }
}

// to_u8 of r, g, b and alpha 255, packed as the bytes of one RGBA pixel.
template <class D, class V>
HWY_INLINE void StoreRgba(D d, V r, V g, V b, uint32_t* out) {
    const hn::RebindToSigned<D> di;
    const hn::RebindToUnsigned<D> du;
    const auto zero = hn::Zero(d);
    const auto u = [&](V c) {
        // to_u8: 0 unless c > 0 (NaN too), 255 from 1 on, else c * 255 + 0.5 truncated.
        // The lanes are clamped to [0, 1] before the conversion (the masks
        // below pick the same results), so no lane converts NaN or a value
        // out of int range: undefined in C++, hence in Highway's EMU128 target.
        const auto cc = hn::Min(hn::IfThenElseZero(hn::Gt(c, zero), c), hn::Set(d, 1.0f));
        const auto t = hn::ConvertTo(di, hn::Add(hn::Mul(cc, hn::Set(d, 255.0f)), hn::Set(d, 0.5f)));
        const auto v = hn::IfThenElse(hn::RebindMask(di, hn::Ge(c, hn::Set(d, 1.0f))), hn::Set(di, 255), t);
        return hn::IfThenElseZero(hn::RebindMask(di, hn::Gt(c, zero)), v);
    };
    const auto px = hn::Or(hn::Or(u(r), hn::ShiftLeft<8>(u(g))),
                           hn::Or(hn::ShiftLeft<16>(u(b)), hn::Set(di, int32_t(0xFF000000u))));
    hn::Store(hn::BitCast(du, px), du, out);
}

HWY_INLINE void LightRow(const LightingSetup& ls, ShadeRow& row, int n, bool rgba) {
    const hn::ScalableTag<float> d;
    const int lanes = int(hn::Lanes(d));
    for (int i = 0; i < n; i += lanes) {
        hn::Vec<decltype(d)> r, g, b;
        LightVector(d, ls, hn::Load(d, row.nx + i), hn::Load(d, row.ny + i), hn::Load(d, row.nz + i),
                    hn::Load(d, row.px + i), hn::Load(d, row.py + i), hn::Load(d, row.pz + i),
                    hn::Load(d, row.kr + i), hn::Load(d, row.kg + i), hn::Load(d, row.kb + i),
                    hn::Load(d, row.sr + i), hn::Load(d, row.sg + i), hn::Load(d, row.sb + i),
                    hn::Load(d, row.shin + i), r, g, b);
        if (rgba) {
            StoreRgba(d, r, g, b, row.rgba + i);
        } else {
            hn::Store(r, d, row.r + i);
            hn::Store(g, d, row.g + i);
            hn::Store(b, d, row.b + i);
        }
    }
}

int InterpolateLanes() {
    return int(hn::Lanes(hn::ScalableTag<float>()));
}

void InterpolateSimd(const InterpTable& t, ShadeRow& row, int n) {
    const hn::ScalableTag<float> d;
    const hn::RebindToSigned<decltype(d)> di;
    const int lanes = int(hn::Lanes(d));
    const auto one = hn::Set(d, 1.0f);
    for (int g = 0; g < n; g += lanes) {
        const auto ix = hn::IndicesFromVec(d, hn::Load(di, t.tix + g));
        const auto f = [&](int field) { return hn::TableLookupLanes(hn::Load(d, t.f[field] + g), ix); };
        const auto b1 = hn::Load(d, t.b1 + g), b2 = hn::Load(d, t.b2 + g);
        const auto b0 = hn::Sub(hn::Sub(one, b1), b2);
        const auto lerp = [&](int f0, int f1, int f2) {
            return hn::Add(hn::Add(hn::Mul(f(f0), b0), hn::Mul(f(f1), b1)), hn::Mul(f(f2), b2));
        };
        const auto flip = hn::Gt(f(InterpTable::Flip), hn::Zero(d));
        using T = InterpTable;
        const auto nx = lerp(T::N0x, T::N1x, T::N2x);
        const auto ny = lerp(T::N0y, T::N1y, T::N2y);
        const auto nz = lerp(T::N0z, T::N1z, T::N2z);
        hn::Store(hn::IfThenElse(flip, hn::Neg(nx), nx), d, row.nx + g);
        hn::Store(hn::IfThenElse(flip, hn::Neg(ny), ny), d, row.ny + g);
        hn::Store(hn::IfThenElse(flip, hn::Neg(nz), nz), d, row.nz + g);
        hn::Store(lerp(T::P0x, T::P1x, T::P2x), d, row.px + g);
        hn::Store(lerp(T::P0y, T::P1y, T::P2y), d, row.py + g);
        hn::Store(lerp(T::P0z, T::P1z, T::P2z), d, row.pz + g);
    }
}

void LightRowSimd(const LightingSetup& ls, ShadeRow& row, int n) {
    LightRow(ls, row, n, false);
}

void LightRowSimdRgba(const LightingSetup& ls, ShadeRow& row, int n) {
    LightRow(ls, row, n, true);
}

} // namespace HWY_NAMESPACE
} // namespace canopy::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::raster::detail {
HWY_EXPORT(InterpolateLanes);
int interpolate_lanes() {
    return HWY_DYNAMIC_DISPATCH(InterpolateLanes)();
}
HWY_EXPORT(InterpolateSimd);
void interpolate_simd(const InterpTable& t, ShadeRow& row, int n) {
    HWY_DYNAMIC_DISPATCH(InterpolateSimd)(t, row, n);
}
HWY_EXPORT(LightRowSimd);
void light_row_simd(const LightingSetup& ls, ShadeRow& row, int n) {
    HWY_DYNAMIC_DISPATCH(LightRowSimd)(ls, row, n);
}
HWY_EXPORT(LightRowSimdRgba);
void light_row_simd_rgba(const LightingSetup& ls, ShadeRow& row, int n) {
    HWY_DYNAMIC_DISPATCH(LightRowSimdRgba)(ls, row, n);
}
} // namespace canopy::raster::detail
#endif
