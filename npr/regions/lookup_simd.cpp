// The SIMD twin of resolve_ids_scalar: gather by id, masked store.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "npr/regions/lookup_simd.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "npr/regions/lookup.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::npr::regions {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void ResolveIds(const uint32_t* id, size_t n, const uint32_t* table, uint32_t table_size, uint8_t* out_rgba) {
    const hn::ScalableTag<uint32_t> du;
    const hn::RebindToSigned<decltype(du)> di;
    const size_t lanes = hn::Lanes(du);
    const auto limit = hn::Set(du, table_size);
    uint32_t* out = reinterpret_cast<uint32_t*>(out_rgba);
    size_t i = 0;
    if (table_size > 0 && table_size <= 0x7fffffffu) {
        for (; i + lanes <= n; i += lanes) {
            const auto v = hn::LoadU(du, id + i);
            const auto inside = hn::Lt(v, limit);
            if (hn::AllFalse(du, inside)) continue;
            const auto index = hn::BitCast(di, hn::IfThenElseZero(inside, v));
            const auto c = hn::GatherIndex(du, table, index);
            hn::BlendedStore(c, inside, du, out + i);
        }
    }
    resolve_ids_scalar(id + i, n - i, table, table_size, out_rgba + 4 * i);
}

bool ResolveTileRow(const uint32_t* id, const uint32_t* prim, size_t n, const uint32_t* table,
                    uint32_t table_size, uint8_t* out_rgba, uint32_t* ids_out, uint32_t watch) {
    const hn::ScalableTag<uint32_t> du;
    const hn::RebindToSigned<decltype(du)> di;
    const size_t lanes = hn::Lanes(du);
    const auto limit = hn::Set(du, table_size);
    const auto watched = hn::Set(du, watch);
    uint32_t* out = reinterpret_cast<uint32_t*>(out_rgba);
    bool seen = false;
    size_t i = 0;
    if (table_size > 0 && table_size <= 0x7fffffffu) {
        for (; i + lanes <= n; i += lanes) {
            const auto drawn = hn::Ne(hn::LoadU(du, prim + i), hn::Zero(du));
            const auto v = hn::IfThenElseZero(drawn, hn::LoadU(du, id + i));
            hn::StoreU(v, du, ids_out + i);
            seen |= !hn::AllFalse(du, hn::Eq(v, watched));
            const auto inside = hn::And(drawn, hn::Lt(v, limit));
            if (hn::AllFalse(du, inside)) continue;
            const auto index = hn::BitCast(di, hn::IfThenElseZero(inside, v));
            hn::BlendedStore(hn::GatherIndex(du, table, index), inside, du, out + i);
        }
    }
    return resolve_tile_row_scalar(id + i, prim + i, n - i, table, table_size, out_rgba + 4 * i, ids_out + i,
                                   watch) ||
           seen;
}

} // namespace HWY_NAMESPACE
} // namespace canopy::npr::regions
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::npr::regions {
HWY_EXPORT(ResolveIds);
void resolve_ids(const uint32_t* id, size_t n, const uint32_t* table, uint32_t table_size, uint8_t* out_rgba,
                 bool scalar_reference) {
    if (scalar_reference) {
        resolve_ids_scalar(id, n, table, table_size, out_rgba);
        return;
    }
    HWY_DYNAMIC_DISPATCH(ResolveIds)(id, n, table, table_size, out_rgba);
}
HWY_EXPORT(ResolveTileRow);
bool resolve_tile_row(const uint32_t* id, const uint32_t* prim, size_t n, const uint32_t* table,
                      uint32_t table_size, uint8_t* out_rgba, uint32_t* ids_out, uint32_t watch,
                      bool scalar_reference) {
    if (scalar_reference)
        return resolve_tile_row_scalar(id, prim, n, table, table_size, out_rgba, ids_out, watch);
    return HWY_DYNAMIC_DISPATCH(ResolveTileRow)(id, prim, n, table, table_size, out_rgba, ids_out, watch);
}
} // namespace canopy::npr::regions
#endif
