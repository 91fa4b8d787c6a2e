#include <cstring>

#include "npr/regions/lookup.hpp"

namespace canopy::npr::regions {

void resolve_ids_scalar(const uint32_t* id, size_t n, const uint32_t* table, uint32_t table_size,
                        uint8_t* out_rgba) {
    for (size_t i = 0; i < n; ++i)
        if (id[i] < table_size) std::memcpy(out_rgba + 4 * i, &table[id[i]], 4);
}

bool resolve_tile_row_scalar(const uint32_t* id, const uint32_t* prim, size_t n, const uint32_t* table,
                             uint32_t table_size, uint8_t* out_rgba, uint32_t* ids_out, uint32_t watch) {
    bool seen = false;
    for (size_t i = 0; i < n; ++i) {
        const uint32_t v = prim[i] != 0 ? id[i] : 0u;
        ids_out[i] = v;
        seen |= v == watch;
        if (prim[i] != 0 && v < table_size) std::memcpy(out_rgba + 4 * i, &table[v], 4);
    }
    return seen;
}

} // namespace canopy::npr::regions
