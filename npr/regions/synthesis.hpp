// npr/regions/synthesis: layer masks and their composite (Akagi et al. §3.4).
//
// Every layer is a plane of one flat colour whose alpha is its mask; the
// planes are alpha-blended over the base colour in the user's order
// (c = c * (1 - a) + colour * a, in float, colours / 255), then turned to
// bytes by raster::to_u8. Since every SLF is per leaf, so is every mask and
// so is the composite: a frame resolves the per-leaf colour table through
// the id buffer (lookup.hpp).
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.hpp"
#include "npr/regions/region_options.hpp"
#include "npr/regions/slf.hpp"

namespace canopy::npr::regions {

// Weighted mean of the SLFs for one leaf (region_options.hpp).
float layer_value(const RegionLayer& layer, const SlfTable& slfs, size_t leaf);

// contrast(value) * opacity, in [0, 1].
float layer_mask(const RegionLayer& layer, const SlfTable& slfs, size_t leaf);

// Base colour with the layers over it; masks[k] is layer k's alpha.
glm::vec3 composite(Rgb8 base, std::span<const RegionLayer> layers, std::span<const float> masks);

// Packs an opaque colour as the 4 bytes R, G, B, 255 in memory order.
uint32_t pack_rgba(glm::vec3 rgb, float alpha = 1.0f);
uint32_t pack_grey(float v); // (v, v, v, 255)

// Per leaf the packed composite colour; masks_out (when given) gets every
// layer's mask per leaf: (*masks_out)[k][leaf].
std::vector<uint32_t> leaf_colours(const RegionOptions& options, const SlfTable& slfs,
                                   std::vector<std::vector<float>>* masks_out = nullptr);
// The same into `out`, reusing its memory.
void leaf_colours(const RegionOptions& options, const SlfTable& slfs, std::vector<uint32_t>& out,
                  std::vector<std::vector<float>>* masks_out = nullptr);

// Per leaf the paint that shows most in its composite: 0 = the base colour,
// k = layer k (1-based), by each one's share of the result (layer k's
// a_k * prod_{j>k} (1 - a_j), the base's prod (1 - a_j); ties go to the
// lower). What "a leaf changes layer" means in the wind's stability figures.
std::vector<uint8_t> dominant_layers(const std::vector<std::vector<float>>& masks, size_t leaves);

// How much of the foliage each paint takes (index 0 = the base colour, k =
// layer k), weighting each leaf by its pixels: `covers` sums the paint's
// share of the leaf's composite (as dominant_layers weighs it), `dominant`
// counts the pixels of leaves it dominates. Both sum to 1 over the paints
// (0 everywhere without foliage). A report, not part of the image.
struct PaintShares {
    std::vector<double> covers, dominant;
};
PaintShares paint_shares(const std::vector<std::vector<float>>& masks,
                         const std::vector<uint32_t>& leaf_pixels);

// Checks ranges: weights >= 0 and finite, contrast points and opacity
// finite, opacity in [0, 1], at most limits::kMaxLayers layers. Messages
// name the layer and field.
Status validate_layers(std::span<const RegionLayer> layers);

} // namespace canopy::npr::regions
