// The SIMD twins of light_row_scalar and gather_row: pixels in lanes, the same operations in
// the same order, so every target gives the reference's bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/shade_phong_simd.cpp"
#include <bit>
#include <type_traits>

#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "raster/dmath-inl.h"
#include "raster/shade_phong.hpp"
#include "raster/texture.hpp"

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

// The diffuse colour of a vector of pixels: sample_bilinear's operations
// (the non-finite guard, the clamp, the scaled corner and its fractions, the
// weights) in lanes; the four texels of each textured lane fetched by
// bilinear_texels, which wraps by the texture's integer rule.
void MaterialSimd(const InterpTable& t, const Mesh& mesh, ShadeRow& row, int n) {
    static_assert(std::endian::native == std::endian::little, "texels are read as little-endian words");
    const hn::ScalableTag<float> d;
    const hn::RebindToSigned<decltype(d)> di;
    const int lanes = int(hn::Lanes(d));
    constexpr int kMax = 16; // prepare_phong keeps wider targets on the scalar reference
    const auto one = hn::Set(d, 1.0f), zero = hn::Zero(d), half = hn::Set(d, 0.5f);
    const auto lim = hn::Set(d, float(1 << 20));
    const auto byte = hn::Set(di, 0xFF);
    alignas(64) float x0s[kMax], y0s[kMax], ws[kMax], hs[kMax];
    alignas(64) int32_t on[kMax];
    alignas(64) uint32_t q[4][kMax];
    using T = InterpTable;
    for (int g = 0; g < n && lanes <= kMax; g += lanes) {
        const auto ix = hn::IndicesFromVec(d, hn::Load(di, t.tix + g));
        const auto f = [&](int field) { return hn::TableLookupLanes(hn::Load(d, t.f[field] + g), ix); };
        auto kr = f(T::Kr), kg = f(T::Kg), kb = f(T::Kb);
        hn::Store(f(T::Sr), d, row.sr + g);
        hn::Store(f(T::Sg), d, row.sg + g);
        hn::Store(f(T::Sb), d, row.sb + g);
        hn::Store(f(T::Shin), d, row.shin + g);
        bool any = false;
        for (int j = 0; j < lanes; ++j) {
            const int32_t tex = t.tex[g + t.tix[g + j]];
            on[j] = tex >= 0 ? -1 : 0;
            any |= tex >= 0;
            const Texture* tx = tex >= 0 ? &mesh.textures[size_t(tex)] : nullptr;
            ws[j] = tx ? float(tx->width) : 1.0f;
            hs[j] = tx ? float(tx->height) : 1.0f;
        }
        if (any) {
            const auto b1 = hn::Load(d, t.b1 + g), b2 = hn::Load(d, t.b2 + g);
            const auto b0 = hn::Sub(hn::Sub(one, b1), b2);
            const auto lerp = [&](int f0, int f1, int f2) {
                return hn::Add(hn::Add(hn::Mul(f(f0), b0), hn::Mul(f(f1), b1)), hn::Mul(f(f2), b2));
            };
            auto u = lerp(T::U0, T::U1, T::U2), v = lerp(T::V0, T::V1, T::V2);
            // Non-finite: x - x is NaN, never equal to 0.
            const auto finite = hn::And(hn::Eq(hn::Sub(u, u), zero), hn::Eq(hn::Sub(v, v), zero));
            u = hn::Max(hn::Min(hn::IfThenElseZero(finite, u), lim), hn::Neg(lim));
            v = hn::Max(hn::Min(hn::IfThenElseZero(finite, v), lim), hn::Neg(lim));
            const auto fu = hn::Sub(hn::Mul(u, hn::Load(d, ws)), half);
            const auto fv = hn::Sub(hn::Mul(hn::Sub(one, v), hn::Load(d, hs)), half);
            const auto x0f = hn::Floor(fu), y0f = hn::Floor(fv);
            const auto fx = hn::Sub(fu, x0f), fy = hn::Sub(fv, y0f);
            hn::Store(x0f, d, x0s);
            hn::Store(y0f, d, y0s);
            for (int j = 0; j < lanes; ++j) {
                const int32_t tex = t.tex[g + t.tix[g + j]];
                uint32_t c[4] = {0, 0, 0, 0};
                if (tex >= 0)
                    bilinear_texels(mesh.textures[size_t(tex)], int64_t(x0s[j]), int64_t(y0s[j]), c);
                for (int k = 0; k < 4; ++k) q[k][j] = c[k];
            }
            const auto c00 = hn::BitCast(di, hn::Load(hn::RebindToUnsigned<decltype(d)>(), q[0]));
            const auto c10 = hn::BitCast(di, hn::Load(hn::RebindToUnsigned<decltype(d)>(), q[1]));
            const auto c01 = hn::BitCast(di, hn::Load(hn::RebindToUnsigned<decltype(d)>(), q[2]));
            const auto c11 = hn::BitCast(di, hn::Load(hn::RebindToUnsigned<decltype(d)>(), q[3]));
            const auto mx = hn::Sub(one, fx), my = hn::Sub(one, fy);
            const auto textured = hn::RebindMask(d, hn::Ne(hn::Load(di, on), hn::Zero(di)));
            const auto channel = [&](auto shift, hn::Vec<decltype(d)>& k) {
                const auto at = [&](auto c) {
                    return hn::ConvertTo(d, hn::And(hn::ShiftRight<decltype(shift)::value>(c), byte));
                };
                const auto top = hn::Add(hn::Mul(at(c00), mx), hn::Mul(at(c10), fx));
                const auto bottom = hn::Add(hn::Mul(at(c01), mx), hn::Mul(at(c11), fx));
                const auto c =
                    hn::Mul(hn::Add(hn::Mul(top, my), hn::Mul(bottom, fy)), hn::Set(d, 1.0f / 255.0f));
                k = hn::IfThenElse(textured, hn::Mul(k, c), k);
            };
            channel(std::integral_constant<int, 0>(), kr);
            channel(std::integral_constant<int, 8>(), kg);
            channel(std::integral_constant<int, 16>(), kb);
        }
        hn::Store(kr, d, row.kr + g);
        hn::Store(kg, d, row.kg + g);
        hn::Store(kb, d, row.kb + g);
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
HWY_EXPORT(MaterialSimd);
void material_simd(const InterpTable& t, const Mesh& mesh, ShadeRow& row, int n) {
    HWY_DYNAMIC_DISPATCH(MaterialSimd)(t, mesh, row, n);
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
