// raster/dmath: deterministic transcendental functions for the image path.
//
// libm's exp, pow, sin and cos differ in their last bits between glibc,
// musl, Apple's libm and MSVC, and between versions; one ulp is enough to
// move a pixel. These are built only from + - * / sqrt and exact bit
// operations, in a fixed order, so they give the same bits on every IEEE-754
// machine and compiler (with -ffp-contract=off). Errors are bounded against
// libm in tests/raster_dmath/: the double functions within 1 ulp (acos 2,
// atan2 1.5), every finite argument of sin/cos/tan reduced exactly; expf and
// exp2f within 1.5 ulp, log2f within 1 ulp, powf relative error < 1e-6 on
// (0,1] x [1,256], and for whole exponents 1..256 (square and multiply in
// double, rounded once) within half an ulp. NaN in gives NaN out (the float ones return the canonical
// quiet NaN). They are not for speed records; the Highway twins in
// raster/dmath-inl.h (ExpF, Exp2F, Log2F, PowF) give the same bits lane by
// lane on every target.
#pragma once

namespace canopy::dmath {

inline constexpr double kPi = 3.14159265358979323846;

double sin(double x);
double cos(double x);
void sincos(double x, double* s, double* c);
double tan(double x);
double atan(double x);
double atan2(double y, double x);
double acos(double x);
double exp(double x);
double log(double x);
double pow(double x, double y);

// Float versions, for per-pixel code: same definitions as their SIMD twins.
float expf(float x);
float log2f(float x);
float exp2f(float x);
float powf(float x, float y); // x >= 0 (NaN for x < 0); powf(0, y > 0) == 0, powf(x, 0) == powf(1, y) == 1

inline double radians(double deg) {
    return deg * (kPi / 180.0);
}

} // namespace canopy::dmath
