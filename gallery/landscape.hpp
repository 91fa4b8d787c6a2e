// gallery/landscape: simple landscape paintings for the gallery's trees to
// stand in (Akagi et al. lay their trees over artworks; no artwork may be
// copied, so Canopy paints its own): flat washes of sky, two ranges of hills
// and a meadow with seeded dabs. It is a picture generator, not a style (no
// tree goes in), so it lives with the figures that use it rather than in npr/.
//
// Promises: the same bytes for the same arguments on every machine (dmath, a
// seeded Rng); the function is pure (no global state), so any thread may call
// it. Nothing is thrown but std::bad_alloc for a picture too large to hold.
#pragma once

#include <cstddef> // raster/image.hpp uses size_t without including it

#include "raster/image.hpp"

namespace canopy::gallery {

enum class Landscape { Day, Evening, Mist };

raster::ImageRGBA8 paint_landscape(int width, int height, Landscape light);

} // namespace canopy::gallery
