#include "npr/blobs/bspline.hpp"

#include <algorithm>

#include "npr/blobs/limits.hpp"

namespace canopy::npr::blobs {

void bspline_weights(float t, float w[4]) {
    const float t2 = t * t, t3 = t2 * t, u = 1.0f - t;
    w[0] = u * u * u / 6.0f;
    w[1] = (3.0f * t3 - 6.0f * t2 + 4.0f) / 6.0f;
    w[2] = (-3.0f * t3 + 3.0f * t2 + 3.0f * t + 1.0f) / 6.0f;
    w[3] = t3 / 6.0f;
}

void catmull_rom_weights(float t, float w[4]) {
    const float t2 = t * t, t3 = t2 * t;
    w[0] = (-t3 + 2.0f * t2 - t) / 2.0f;
    w[1] = (3.0f * t3 - 5.0f * t2 + 2.0f) / 2.0f;
    w[2] = (-3.0f * t3 + 4.0f * t2 + t) / 2.0f;
    w[3] = (t3 - t2) / 2.0f;
}

namespace detail {

void bspline_scalar(const float* xs, const float* ys, int n, const float* weights, int samples, float* ox,
                    float* oy) {
    for (int i = 0; i < n; ++i) {
        const int i0 = (i + n - 1) % n, i1 = i, i2 = (i + 1) % n, i3 = (i + 2) % n;
        for (int j = 0; j < samples; ++j) {
            const float* w = weights + 4 * j;
            ox[i * samples + j] = ((w[0] * xs[i0] + w[1] * xs[i1]) + w[2] * xs[i2]) + w[3] * xs[i3];
            oy[i * samples + j] = ((w[0] * ys[i0] + w[1] * ys[i1]) + w[2] * ys[i2]) + w[3] * ys[i3];
        }
    }
}

} // namespace detail

std::vector<glm::vec2> bspline_closed(std::span<const glm::vec2> control, int samples_per_span,
                                      bool scalar_reference, OutlineCurve curve) {
    std::vector<glm::vec2> out;
    BsplineScratch scratch;
    bspline_closed(control, samples_per_span, scalar_reference, curve, out, scratch);
    return out;
}

void bspline_closed(std::span<const glm::vec2> control, int samples_per_span, bool scalar_reference,
                    OutlineCurve curve, std::vector<glm::vec2>& out, BsplineScratch& scratch) {
    const int n = int(control.size());
    const int s = std::clamp(samples_per_span, 1, limits::kMaxSplineSamples);
    if (n < 3) {
        out.assign(control.begin(), control.end());
        return;
    }
    std::vector<float>& w = scratch.weights;
    w.resize(size_t(4 * s));
    for (int j = 0; j < s; ++j) {
        if (curve == OutlineCurve::ThroughPoints)
            catmull_rom_weights(float(j) / float(s), &w[size_t(4 * j)]);
        else
            bspline_weights(float(j) / float(s), &w[size_t(4 * j)]);
    }
    std::vector<float>&xs = scratch.xs, &ys = scratch.ys;
    xs.resize(size_t(n));
    ys.resize(size_t(n));
    for (int i = 0; i < n; ++i) {
        xs[size_t(i)] = control[size_t(i)].x;
        ys[size_t(i)] = control[size_t(i)].y;
    }
    std::vector<float>&ox = scratch.ox, &oy = scratch.oy;
    ox.resize(size_t(n * s));
    oy.resize(size_t(n * s));
    if (scalar_reference)
        detail::bspline_scalar(xs.data(), ys.data(), n, w.data(), s, ox.data(), oy.data());
    else
        detail::bspline_simd(xs.data(), ys.data(), n, w.data(), s, ox.data(), oy.data());
    out.resize(size_t(n * s));
    for (size_t i = 0; i < out.size(); ++i) out[i] = {ox[i], oy[i]};
}

} // namespace canopy::npr::blobs
