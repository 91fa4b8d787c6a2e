// gallery::side_by_side (gallery/figure.hpp).
#include "gallery/figure.hpp"

#include <algorithm>
#include <cstring>

namespace canopy::gallery {

raster::ImageRGBA8 side_by_side(const std::vector<raster::ImageRGBA8>& panels, int gutter) {
    gutter = std::max(gutter, 0);
    int width = gutter, height = 0;
    for (const raster::ImageRGBA8& p : panels) {
        width += p.width + gutter;
        height = std::max(height, p.height);
    }
    raster::ImageRGBA8 out(width, height + 2 * gutter);
    std::fill(out.pixels.begin(), out.pixels.end(), uint8_t(255));
    int x = gutter;
    for (const raster::ImageRGBA8& p : panels) {
        for (int y = 0; y < p.height; ++y)
            std::memcpy(out.at(x, gutter + y), p.at(0, y), size_t(p.width) * 4);
        x += p.width + gutter;
    }
    return out;
}

} // namespace canopy::gallery
