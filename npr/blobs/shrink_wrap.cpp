#include "npr/blobs/shrink_wrap.hpp"

#include <algorithm>
#include <cmath>

#include "npr/blobs/limits.hpp"
#include "raster/dmath.hpp"

namespace canopy::npr::blobs {

glm::vec2 coverage_centroid(const CoverageMask& mask) {
    // Sums of pixel indices are integers, so per-row sums in int64 and the
    // half-pixel offsets added after give the same doubles as summing
    // x + 0.5 pixel by pixel (every partial sum is exact either way).
    int64_t sum_x = 0, sum_y = 0, n = 0;
    for (int y = 0; y < mask.height; ++y) {
        const uint8_t* row = mask.covered.data() + size_t(y) * size_t(mask.width);
        int64_t rx = 0, rn = 0;
        for (int x = 0; x < mask.width; ++x) {
            const int64_t on = row[x] != 0;
            rn += on;
            rx += on * x;
        }
        sum_x += rx;
        sum_y += rn * y;
        n += rn;
    }
    if (n == 0) return {float(mask.width) * 0.5f, float(mask.height) * 0.5f};
    const double sx = double(sum_x) + 0.5 * double(n), sy = double(sum_y) + 0.5 * double(n);
    return {float(sx / double(n)), float(sy / double(n))};
}

float enclosing_radius(const CoverageMask& mask, glm::vec2 centre) {
    // In a row the farthest corner belongs to its first or last covered pixel
    // (the squared distance grows with |x - centre.x|), so only those two are
    // measured; max is exact, so this is the all-pixel maximum.
    double r2 = 0.0;
    auto corners = [&](int x, int y) {
        for (int c = 0; c < 4; ++c) {
            const double dx = double(x + (c & 1)) - centre.x, dy = double(y + (c >> 1)) - centre.y;
            r2 = std::max(r2, dx * dx + dy * dy);
        }
    };
    for (int y = 0; y < mask.height; ++y) {
        const uint8_t* row = mask.covered.data() + size_t(y) * size_t(mask.width);
        int first = 0, last = mask.width - 1;
        while (first < mask.width && !row[first]) ++first;
        if (first == mask.width) continue;
        while (!row[last]) --last;
        corners(first, y);
        corners(last, y);
    }
    return float(std::sqrt(r2)) + 1.0f;
}

glm::vec2 start_point(glm::vec2 centre, float radius, int k, int n) {
    double s = 0.0, c = 1.0;
    dmath::sincos(2.0 * dmath::kPi * double(k) / double(n), &s, &c);
    return {centre.x + radius * float(c), centre.y - radius * float(s)};
}

namespace detail {

void shrink_points_scalar(const CoverageMask& mask, float cx, float cy, float step, float* xs, float* ys,
                          int* steps, uint8_t* landed, int n) {
    const float w = float(mask.width), h = float(mask.height);
    for (int i = 0; i < n; ++i) {
        float x = xs[i], y = ys[i];
        int s = 0;
        bool hit = false;
        for (;;) {
            if (x >= 0.0f && y >= 0.0f && x < w && y < h &&
                mask.covered[size_t(int(y)) * size_t(mask.width) + size_t(int(x))]) {
                hit = true;
                break;
            }
            if (s == limits::kMaxShrinkSteps) break;
            x = x + step * (cx - x);
            y = y + step * (cy - y);
            ++s;
        }
        xs[i] = hit ? x : cx;
        ys[i] = hit ? y : cy;
        steps[i] = s;
        landed[i] = hit ? 1 : 0;
    }
}

} // namespace detail

ShrinkWrap shrink_wrap(const CoverageMask& mask, glm::vec2 centre, float radius, int points, float step,
                       bool scalar_reference) {
    ShrinkWrap sw;
    std::vector<float> scratch;
    shrink_wrap(mask, centre, radius, points, step, scalar_reference, sw, scratch);
    return sw;
}

void shrink_wrap(const CoverageMask& mask, glm::vec2 centre, float radius, int points, float step,
                 bool scalar_reference, ShrinkWrap& sw, std::vector<float>& scratch) {
    sw.centre = centre;
    sw.radius = radius;
    points = std::clamp(points, 0, limits::kMaxControlPoints);
    const size_t room = size_t(points) + 16;
    scratch.assign(2 * room, 0.0f);
    float* xs = scratch.data();
    float* ys = xs + room;
    sw.steps.assign(room, 0);
    sw.landed.assign(room, 0);
    for (int k = 0; k < points; ++k) {
        glm::vec2 p = start_point(centre, radius, k, points);
        xs[size_t(k)] = p.x;
        ys[size_t(k)] = p.y;
    }
    if (scalar_reference)
        detail::shrink_points_scalar(mask, centre.x, centre.y, step, xs, ys, sw.steps.data(),
                                     sw.landed.data(), points);
    else
        detail::shrink_points_simd(mask, centre.x, centre.y, step, xs, ys, sw.steps.data(), sw.landed.data(),
                                   points);
    sw.steps.resize(size_t(points));
    sw.landed.resize(size_t(points));
    sw.points.resize(size_t(points));
    for (int k = 0; k < points; ++k) sw.points[size_t(k)] = {xs[size_t(k)], ys[size_t(k)]};
}

} // namespace canopy::npr::blobs
