// Which pixels of a multisampled tile row hold more than one triangle (or a
// triangle and nothing) among their samples: the only pixels a resolve must
// gather, found a vector of pixels at a time instead of by a branch per
// pixel. A plain compare of integers, so every target gives the same bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/sample_differ.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep
#include "hwy/highway.h"

#include "raster/pipeline.hpp"

HWY_BEFORE_NAMESPACE();
namespace canopy::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

uint64_t DifferingSamples(const TileBuffer* const* t, int samples, size_t row, int w) {
    static_assert(limits::kTileSize <= 64, "one bit per pixel of a tile row");
    const hn::ScalableTag<uint32_t> du;
    const size_t n = hn::Lanes(du);
    uint64_t bits = 0;
    // Whole vectors over the row (kTileStride pads it); lanes past w are
    // cleared below.
    if (n >= 4 && n <= 64 && 64 % n == 0) {
        const uint32_t* p0 = t[0]->prim + row;
        for (size_t x = 0; x < size_t(w); x += n) {
            const auto v0 = hn::LoadU(du, p0 + x);
            auto differ = hn::Zero(du);
            for (int k = 1; k < samples; ++k)
                differ = hn::Or(differ, hn::Xor(v0, hn::LoadU(du, t[k]->prim + row + x)));
            uint8_t b[8] = {};
            hn::StoreMaskBits(du, hn::Ne(differ, hn::Zero(du)), b);
            uint64_t chunk = 0;
            for (size_t j = 0; j < (n + 7) / 8; ++j) chunk |= uint64_t(b[j]) << (8 * j);
            bits |= chunk << x;
        }
    } else {
        const uint32_t* p0 = t[0]->prim + row;
        for (int x = 0; x < w; ++x) {
            uint32_t differ = 0;
            for (int k = 1; k < samples; ++k) differ |= t[k]->prim[row + size_t(x)] ^ p0[x];
            bits |= uint64_t(differ != 0) << x;
        }
    }
    return w >= 64 ? bits : bits & ((uint64_t(1) << w) - 1);
}

} // namespace HWY_NAMESPACE
} // namespace canopy::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace canopy::raster::detail {
HWY_EXPORT(DifferingSamples);
uint64_t differing_samples(const TileBuffer* const* t, int samples, size_t row, int w) {
    return HWY_DYNAMIC_DISPATCH(DifferingSamples)(t, samples, row, w);
}
} // namespace canopy::raster::detail
#endif
