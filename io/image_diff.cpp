#include "io/image_diff.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "raster/dmath.hpp"

namespace canopy::io {
namespace {

// Largest channel difference of pixel i.
inline int channel_diffs(const uint8_t* pa, const uint8_t* pb, int* d) {
    int m = 0;
    for (int c = 0; c < 4; ++c) {
        d[c] = std::abs(int(pa[c]) - int(pb[c]));
        m = std::max(m, d[c]);
    }
    return m;
}

} // namespace

ImageDiff compare_images(const raster::ImageRGBA8& a, const raster::ImageRGBA8& b,
                         const DiffOptions& options) {
    ImageDiff r;
    r.same_size = a.width == b.width && a.height == b.height;
    if (!r.same_size) return r;
    r.pixels = (long long)a.width * a.height;
    int x0 = a.width, y0 = a.height, x1 = -1, y1 = -1;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            int d[4];
            const int m = channel_diffs(a.at(x, y), b.at(x, y), d);
            if (m == 0) continue;
            ++r.changed;
            for (int c = 0; c < 4; ++c) {
                r.max_diff[size_t(c)] = std::max(r.max_diff[size_t(c)], d[c]);
                r.squared_error += uint64_t(d[c] * d[c]);
            }
            if (m <= options.tolerance) continue;
            ++r.differing;
            x0 = std::min(x0, x);
            y0 = std::min(y0, y);
            x1 = std::max(x1, x);
            y1 = std::max(y1, y);
        }
    if (r.differing > 0) r.box = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
    r.equal = r.differing <= options.max_pixels;
    return r;
}

double psnr_db(const ImageDiff& d) {
    if (d.squared_error == 0 || d.pixels == 0) return std::numeric_limits<double>::infinity();
    const double mse = double(d.squared_error) / (4.0 * double(d.pixels));
    const double db = 10.0 * dmath::log(255.0 * 255.0 / mse) / dmath::log(10.0);
    return std::round(db * 1e4) / 1e4;
}

std::array<uint8_t, 3> heat_colour(int m) {
    m = std::clamp(m, 1, 255);
    if (m <= 64) return {uint8_t((m - 1) * 255 / 63), 0, 255};
    return {255, 0, uint8_t(255 - (m - 64) * 255 / 191)};
}

uint8_t faded_grey(uint8_t r, uint8_t g, uint8_t b, uint8_t alpha) {
    const int luma = (77 * r + 150 * g + 29 * b) >> 8;                 // 0..254
    const int over_white = (luma * alpha + 255 * (255 - alpha)) / 255; // 0..255
    return uint8_t(191 + over_white / 4);
}

raster::ImageRGBA8 diff_heatmap(const raster::ImageRGBA8& a, const raster::ImageRGBA8& b,
                                const DiffOptions& options) {
    if (a.width != b.width || a.height != b.height) return {};
    raster::ImageRGBA8 out(a.width, a.height);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const uint8_t* pa = a.at(x, y);
            int d[4];
            const int m = channel_diffs(pa, b.at(x, y), d);
            uint8_t* o = out.at(x, y);
            if (m > options.tolerance) {
                const auto c = heat_colour(m);
                o[0] = c[0], o[1] = c[1], o[2] = c[2];
            } else {
                o[0] = o[1] = o[2] = faded_grey(pa[0], pa[1], pa[2], pa[3]);
            }
            o[3] = 255;
        }
    return out;
}

} // namespace canopy::io
