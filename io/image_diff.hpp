// io/image_diff: comparing two RGBA8 images pixel by pixel, for `canopy diff`
// and for anyone who checks renders against references (docs/ci.md).
//
// A pixel "differs" when one of its four channels (R, G, B, A) differs by more
// than the tolerance; the images are equal when they have the same size and at
// most `max_pixels` pixels differ. Everything here is integer arithmetic
// except the PSNR, which uses the project's deterministic log (raster/dmath),
// so a report is the same on every machine. Thread-safety: pure functions.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "raster/image.hpp"

namespace canopy::io {

struct DiffOptions {
    int tolerance = 0;        // per channel, 0..255: a channel off by at most this is the same
    long long max_pixels = 0; // up to this many differing pixels still count as equal
};

struct DiffBox { // the smallest rectangle holding every differing pixel; empty when none
    int x = 0, y = 0, width = 0, height = 0;
};

struct ImageDiff {
    bool same_size = false;
    bool equal = false;            // same size and differing <= max_pixels
    long long pixels = 0;          // pixels compared (width * height; 0 when the sizes differ)
    long long differing = 0;       // pixels with a channel off by more than the tolerance
    long long changed = 0;         // pixels with any channel off at all (>= differing)
    std::array<int, 4> max_diff{}; // largest difference per channel, R G B A
    uint64_t squared_error = 0;    // sum over every channel of every pixel of (a - b)^2
    DiffBox box;                   // of the differing pixels
};

ImageDiff compare_images(const raster::ImageRGBA8& a, const raster::ImageRGBA8& b,
                         const DiffOptions& options);

// Peak signal-to-noise ratio in dB over all four channels:
// 10 log10(255^2 / MSE), MSE = squared_error / (4 * pixels), rounded to
// 1e-4 dB; +infinity when nothing changed (or nothing was compared).
double psnr_db(const ImageDiff& d);

// A picture of where two images of the same size differ, the size of `a`:
// a pixel that does not differ (every channel within the tolerance) is a
// faded grey of `a` (its luma over white, 191 + Y/4, so 191..254); a
// differing pixel is coloured by its largest channel difference m (1..255):
// blue (0,0,255) at 1, through magenta (255,0,255) at 64, to red (255,0,0) at
// 255, linearly in integers. Opaque. Undefined (an empty image) when the
// sizes differ.
raster::ImageRGBA8 diff_heatmap(const raster::ImageRGBA8& a, const raster::ImageRGBA8& b,
                                const DiffOptions& options);

// The heat map's colour for a largest channel difference m in 1..255, and
// its grey for an unchanged pixel of colour (r, g, b, alpha): exposed for the
// tests and for documentation.
std::array<uint8_t, 3> heat_colour(int m);
uint8_t faded_grey(uint8_t r, uint8_t g, uint8_t b, uint8_t alpha);

} // namespace canopy::io
