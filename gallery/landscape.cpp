#include "gallery/landscape.hpp"

#include <algorithm>

#include "core/rng.hpp"
#include "raster/dmath.hpp"

namespace canopy::gallery {
namespace {

struct Rgb {
    int r, g, b;
};

struct Palette {
    Rgb sky_top, sky_low, far, near, meadow_far, meadow_near;
};

Palette palette(Landscape l) {
    switch (l) {
    case Landscape::Evening:
        return {{118, 122, 168}, {242, 196, 150}, {150, 128, 140},
                {104, 112, 92},  {150, 142, 88},  {190, 170, 104}};
    case Landscape::Mist:
        return {{196, 206, 210}, {232, 232, 222}, {186, 194, 196},
                {160, 174, 164}, {172, 184, 150}, {204, 206, 176}};
    case Landscape::Day:
    default:
        return {{150, 188, 222}, {236, 226, 200}, {146, 164, 170},
                {118, 146, 118}, {150, 170, 104}, {196, 200, 120}};
    }
}

uint8_t mix(int a, int b, double t) {
    return uint8_t(a + (b - a) * t + 0.5);
}

} // namespace

raster::ImageRGBA8 paint_landscape(int width, int height, Landscape light) {
    raster::ImageRGBA8 img(width, height);
    const Palette pal = palette(light);
    Rng rng(20261217 + uint64_t(light));
    const double horizon = 0.58 * height;
    const double hill = height / 256.0; // hills scale with the picture
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            uint8_t* p = img.at(x, y);
            const double fx = double(x) / width;
            const double far =
                horizon - hill * (34.0 + 16.0 * dmath::sin(fx * 7.0 + 0.6) + 8.0 * dmath::sin(fx * 17.0));
            const double near = horizon - hill * (10.0 + 12.0 * dmath::sin(fx * 4.0 + 2.1));
            Rgb c;
            if (y >= horizon) { // the meadow, lighter toward the viewer
                const double t = (y - horizon) / (height - horizon);
                c = {mix(pal.meadow_far.r, pal.meadow_near.r, t), mix(pal.meadow_far.g, pal.meadow_near.g, t),
                     mix(pal.meadow_far.b, pal.meadow_near.b, t)};
            } else if (y >= near) {
                c = pal.near;
            } else if (y >= far) {
                c = pal.far;
            } else { // the sky, toward the horizon's colour
                const double t = double(y) / horizon;
                c = {mix(pal.sky_top.r, pal.sky_low.r, t), mix(pal.sky_top.g, pal.sky_low.g, t),
                     mix(pal.sky_top.b, pal.sky_low.b, t)};
            }
            p[0] = uint8_t(c.r), p[1] = uint8_t(c.g), p[2] = uint8_t(c.b), p[3] = 255;
        }
    // Dabs on the meadow: short horizontal strokes a shade darker.
    const int strokes = width * height / 330;
    for (int k = 0; k < strokes; ++k) {
        const int y = int(horizon) + 4 + int(rng.below(uint32_t(std::max(1, height - int(horizon) - 6))));
        const int x0 = int(rng.below(uint32_t(width))), len = 6 + int(rng.below(18));
        for (int x = x0; x < std::min(width, x0 + len); ++x) {
            uint8_t* p = img.at(x, y);
            for (int c = 0; c < 3; ++c) p[c] = uint8_t(p[c] * 0.9);
        }
    }
    return img;
}

} // namespace canopy::gallery
