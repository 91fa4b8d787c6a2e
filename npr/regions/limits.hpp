// npr/regions/limits: the colour-region style's fixed bounds, with reasons.
#pragma once

#include <cstddef>
#include <cstdint>

namespace canopy::npr::regions::limits {

// Layers composited over the base colour. The paper's richest style uses
// nine colours (Table 2); 32 leaves room while bounding per-leaf work.
inline constexpr size_t kMaxLayers = 32;

// Clusters farther than this many radii from a leaf add nothing to its
// spherical normal: the normal-distribution weight exp(-x^2/2) is below
// 1.3e-4 at x = 4.2, under what an 8-bit mask can show. Skipping them keeps
// the spherical function near-linear in the leaf count.
inline constexpr double kSphericalCutoffRadii = 4.2;

// Leaf-cluster pairs the spherical SLF compares (leaves x clusters, summed
// over the generations), past which a frame is refused (LimitExceeded): the
// comparison has no spatial index, so a hostile L-system of a million leaves
// on thousands of branches would take hours. A pair is a subtraction, a dot
// product and a compare, so 1e9 is a few seconds; the presets and the meshes
// of ../shared/data stay below 1e7 (docs/security.md).
inline constexpr uint64_t kMaxSphericalPairs = 1'000'000'000;

} // namespace canopy::npr::regions::limits
