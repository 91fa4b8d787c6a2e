// npr/blobs/bspline: the smooth closed outline through the control points
// (Dudley & Grimm §4.2.1: "a B-spline connects the points into a smooth
// curve and is also used to draw the blob's outline").
//
// A closed uniform cubic B-spline: span i (i = 0..N-1) blends control points
// P[i-1], P[i], P[i+1], P[i+2] (indices mod N) with the uniform basis
//   b0 = (1-t)^3/6, b1 = (3t^3 - 6t^2 + 4)/6, b2 = (-3t^3 + 3t^2 + 3t + 1)/6,
//   b3 = t^3/6,
// sampled at t = j/S for j = 0..S-1, so the polygon has N*S points and its
// point i*S is (P[i-1] + 4 P[i] + P[i+1]) / 6. The curve lies in the convex
// hull of the control points and approximates (does not interpolate) them.
// x = ((b0*x0 + b1*x1) + b2*x2) + b3*x3 with the weights from one table, so
// the SIMD kernel (spans in lanes) gives the same bits.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace canopy::npr::blobs {

// The basis weights at t (exact in the order above).
void bspline_weights(float t, float w[4]);

// The outline's curve. BSpline is the paper's (above): smooth, but inside
// the control points, so the leaf tips they landed on fall outside it.
// ThroughPoints is the closed Catmull-Rom spline over the same spans, which
// passes through every control point: b0 = (-t^3 + 2t^2 - t)/2, b1 = (3t^3
// - 5t^2 + 2)/2, b2 = (-3t^3 + 4t^2 + t)/2, b3 = (t^3 - t^2)/2 (point i*S
// is P[i]); the same kernels blend it.
enum class OutlineCurve : uint8_t { BSpline, ThroughPoints };
void catmull_rom_weights(float t, float w[4]);

std::vector<glm::vec2> bspline_closed(std::span<const glm::vec2> control, int samples_per_span,
                                      bool scalar_reference = false,
                                      OutlineCurve curve = OutlineCurve::BSpline);

// The same into `out` (which must not be `control`), with the weights and
// coordinates in `scratch`: a caller drawing outline after outline keeps
// both and allocates nothing once they have grown.
struct BsplineScratch {
    std::vector<float> weights, xs, ys, ox, oy;
};
void bspline_closed(std::span<const glm::vec2> control, int samples_per_span, bool scalar_reference,
                    OutlineCurve curve, std::vector<glm::vec2>& out, BsplineScratch& scratch);

namespace detail {
// out: n*samples points. xs/ys: control points. weights: 4 per sample.
void bspline_scalar(const float* xs, const float* ys, int n, const float* weights, int samples, float* ox,
                    float* oy);
void bspline_simd(const float* xs, const float* ys, int n, const float* weights, int samples, float* ox,
                  float* oy);
} // namespace detail

} // namespace canopy::npr::blobs
