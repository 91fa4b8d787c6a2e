// raster/dmath: implementation. Every function is built from + - * / sqrt,
// floor/trunc and exact bit operations, evaluated in the order written (the
// build uses -ffp-contract=off, so nothing is fused). Where a result needs more
// than double precision on the way (log for pow, the reduced argument of sin
// and cos) the code carries double-double pairs (hi + lo) made with the
// classic error-free transformations (two_sum, Dekker's two_prod).
//
// Choices, written down once:
// - sin/cos/tan reduce every |x| > pi/4 exactly with Payne-Hanek (the bits of
//   2/pi below), so sin(1e300) is as accurate as sin(1) and costs the same.
// - Polynomials are truncated Taylor series, long enough that the truncation
//   is far below half an ulp on the reduced range; no coefficient is a
//   remembered minimax constant.
// - NaN results of the float functions are the canonical quiet NaN, so the
//   SIMD twins (raster/dmath-inl.h) match them bit for bit.
#include "raster/dmath.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace canopy::dmath {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct DD {
    double hi, lo;
};

inline DD two_sum(double a, double b) {
    double s = a + b;
    double bb = s - a;
    double err = (a - (s - bb)) + (b - bb);
    return {s, err};
}

inline DD fast_two_sum(double a, double b) { // |a| >= |b|
    double s = a + b;
    return {s, b - (s - a)};
}

inline DD split(double a) {
    double c = 134217729.0 * a; // 2^27 + 1
    double hi = c - (c - a);
    return {hi, a - hi};
}

inline DD two_prod(double a, double b) {
    double p = a * b;
    DD as = split(a), bs = split(b);
    double err = ((as.hi * bs.hi - p) + as.hi * bs.lo + as.lo * bs.hi) + as.lo * bs.lo;
    return {p, err};
}

inline DD dd_mul(DD a, DD b) {
    DD p = two_prod(a.hi, b.hi);
    double e = p.lo + (a.hi * b.lo + a.lo * b.hi);
    return fast_two_sum(p.hi, e);
}

inline DD dd_add(DD a, DD b) {
    DD s = two_sum(a.hi, b.hi);
    double e = s.lo + (a.lo + b.lo);
    return fast_two_sum(s.hi, e);
}

inline DD dd_div(DD a, DD b) {
    double q1 = a.hi / b.hi;
    DD p = two_prod(q1, b.hi);
    double r = (((a.hi - p.hi) - p.lo) - q1 * b.lo) + a.lo;
    double q2 = r / b.hi;
    return fast_two_sum(q1, q2);
}

inline uint64_t bits(double x) {
    return std::bit_cast<uint64_t>(x);
}
inline double from_bits(uint64_t b) {
    return std::bit_cast<double>(b);
}
inline double pow2i(int k) {
    return from_bits(uint64_t(k + 1023) << 52);
} // -1022 <= k <= 1023

constexpr DD kPio2{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54};
constexpr DD kPio4{0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55};
constexpr DD kPiDD{0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53};
constexpr DD kLn2{0x1.62e42fefa39efp-1, 0x1.abc9e3b39803fp-56};

// ---------------------------------------------------------------- log, exp

// log(x) as a double-double, for finite x > 0; relative error about 2^-100.
DD log_dd(double x) {
    int e = 0;
    if (x < 0x1p-1022) { // denormal: scale into the normal range (exact)
        x *= 0x1p54;
        e = -54;
    }
    uint64_t b = bits(x);
    e += int(b >> 52) - 1023;
    uint64_t mant = b & ((uint64_t(1) << 52) - 1);
    double m;
    if (mant > 0x6a09e667f3bcdull) { // m > sqrt(2): use m/2 in [0.707, 1)
        m = from_bits(mant | (uint64_t(1022) << 52));
        e += 1;
    } else {
        m = from_bits(mant | (uint64_t(1023) << 52));
    }
    // log(m) = 2 atanh(s), s = (m-1)/(m+1), |s| <= 0.1716.
    double f = m - 1.0; // exact
    DD d = fast_two_sum(2.0, f);
    double s_hi = f / d.hi;
    DD p = two_prod(s_hi, d.hi);
    double r = ((f - p.hi) - p.lo) - s_hi * d.lo;
    DD s{s_hi, r / d.hi};
    s = fast_two_sum(s.hi, s.lo);
    // 2 atanh(s)/s = 2 + 2/3 z + 2/5 z^2 + ...; terms from z^3 on in double.
    double z = s.hi * s.hi;
    double t = 2.0 / 27.0;
    for (int k = 12; k >= 3; --k) t = 2.0 / double(2 * k + 1) + z * t;
    DD Z = dd_mul(s, s);
    DD acc{t, 0.0};
    acc = dd_add(DD{0x1.999999999999ap-2, -0x1.999999999999ap-56}, dd_mul(Z, acc)); // 2/5
    acc = dd_add(DD{0x1.5555555555555p-1, 0x1.5555555555555p-55}, dd_mul(Z, acc));  // 2/3
    acc = dd_add(DD{2.0, 0.0}, dd_mul(Z, acc));
    DD lm = dd_mul(s, acc);
    DD ke = two_prod(double(e), kLn2.hi);
    ke.lo += double(e) * kLn2.lo;
    ke = fast_two_sum(ke.hi, ke.lo);
    return dd_add(ke, lm);
}

// exp(xh + xl) with |xl| <= ulp(xh); fdlibm's rational scheme on r.
double exp_dd(double xh, double xl) {
    if (xh != xh) return xh;
    if (xh > 709.782712893383973096) return kInf;
    if (xh < -745.13321910194110842) return 0.0;
    constexpr double ln2_hi = 6.93147180369123816490e-01; // 32 bits: k*ln2_hi is exact
    constexpr double ln2_lo = 1.90821492927058770002e-10;
    constexpr double inv_ln2 = 1.44269504088896338700e+00;
    double kd = std::floor(xh * inv_ln2 + 0.5);
    int k = int(kd);
    double hi = xh - kd * ln2_hi;
    double lo = kd * ln2_lo - xl;
    double r = hi - lo;
    double t = r * r;
    constexpr double P1 = 1.66666666666666019037e-01;
    constexpr double P2 = -2.77777777770155933842e-03;
    constexpr double P3 = 6.61375632143793436117e-05;
    constexpr double P4 = -1.65339022054652515390e-06;
    constexpr double P5 = 4.13813679705723846039e-08;
    double c = r - t * (P1 + t * (P2 + t * (P3 + t * (P4 + t * P5))));
    double y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
    if (k >= -1021) {
        if (k == 1024) return y * 2.0 * 0x1p1023;
        return y * pow2i(k);
    }
    return y * pow2i(k + 1000) * 0x1p-1000;
}

// ---------------------------------------------------------------- sin, cos

// 2/pi in 64-bit words, after 64 leading zero bits so that the window
// below may start "before" the binary point for small arguments.
constexpr uint64_t kTwoOverPi[21] = {0x0000000000000000ULL, 0xa2f9836e4e441529ULL, 0xfc2757d1f534ddc0ULL,
                                     0xdb6295993c439041ULL, 0xfe5163abdebbc561ULL, 0xb7246e3a424dd2e0ULL,
                                     0x06492eea09d1921cULL, 0xfe1deb1cb129a73eULL, 0xe88235f52ebb4484ULL,
                                     0xe99c7026b45f7e41ULL, 0x3991d639835339f4ULL, 0x9c845f8bbdf9283bULL,
                                     0x1ff897ffde05980fULL, 0xef2f118b5a0a6d1fULL, 0x6d367ecf27cb09b7ULL,
                                     0x4f463f669e5fea2dULL, 0x7527bac7ebe5f17bULL, 0x3d0739f78a5292eaULL,
                                     0x6bfb5fb11f8d5d08ULL, 0x56033046fc7b6babULL, 0xf0cfbc209af4361dULL};

inline uint64_t table_word(int i) {
    return i < 21 ? kTwoOverPi[i] : 0;
}

struct Reduced {
    int quadrant; // x = quadrant * pi/2 + r (mod 2 pi)
    DD r;         // |r| <= pi/4
};

// Payne-Hanek: for finite |x| > pi/4. Exact integer arithmetic on the bits of
// x and of 2/pi keeps 128 bits of the fraction of x * 2/pi.
Reduced reduce(double x) {
    uint64_t b = bits(x);
    bool neg = (b >> 63) != 0;
    int ex = int((b >> 52) & 0x7ff);
    uint64_t M = (b & ((uint64_t(1) << 52) - 1)) | (uint64_t(1) << 52);
    int E = ex - 1075; // |x| = M * 2^E, E >= -53 here
    // Window of 192 bits of 2/pi starting at bit (E - 2) after the point:
    // M * W / 2^190 = |x| * 2/pi mod 4 (bits before the window only add
    // multiples of 4).
    int o = E - 2 + 64; // offset into the table (its 64 leading zeros)
    int w = o / 64, sh = o % 64;
    uint64_t W[3];
    for (int i = 0; i < 3; ++i) {
        uint64_t a = table_word(w + i), c = table_word(w + i + 1);
        W[i] = sh == 0 ? a : (a << sh) | (c >> (64 - sh));
    }
    using u128 = unsigned __int128;
    u128 p2 = u128(M) * W[2];
    u128 p1 = u128(M) * W[1] + (p2 >> 64);
    u128 p0 = u128(M) * W[0] + (p1 >> 64);
    uint64_t l0 = uint64_t(p2), l1 = uint64_t(p1), l2 = uint64_t(p0);
    int q = int((l2 >> 62) & 3);
    uint64_t fh = (l2 << 2) | (l1 >> 62);
    uint64_t fl = (l1 << 2) | (l0 >> 62);
    bool fneg = false;
    if (fh >> 63) { // fraction >= 1/2: round the quadrant up, fraction - 1
        q = (q + 1) & 3;
        fneg = true;
        fl = ~fl + 1;
        fh = ~fh + (fl == 0 ? 1 : 0);
    }
    // 128-bit fraction -> double-double.
    int lz = 0;
    if (fh == 0) {
        fh = fl;
        fl = 0;
        lz = 64;
    }
    int z = std::countl_zero(fh);
    if (z == 64) return {q, {0.0, 0.0}};
    if (z > 0) {
        fh = (fh << z) | (fl >> (64 - z));
        fl <<= z;
    }
    lz += z;
    // fraction = (fh * 2^64 + fl) * 2^-128 * 2^-lz, fh's top bit set.
    double a = double(fh >> 11) * 0x1p-53;                           // 53 bits, exact
    double c = double(((fh & 0x7ff) << 53) | (fl >> 11)) * 0x1p-117; // next 64 bits, rounded
    DD v = fast_two_sum(a, c);
    double scale = pow2i(-lz); // lz < 128
    v.hi *= scale;
    v.lo *= scale;
    DD r = dd_mul(v, kPio2);
    if (fneg) r = {-r.hi, -r.lo};
    if (neg) {
        r = {-r.hi, -r.lo};
        q = (4 - q) & 3;
    }
    return {q, r};
}

Reduced reduce_any(double x) {
    if (std::fabs(x) <= kPio4.hi) return {0, {x, 0.0}};
    return reduce(x);
}

// sin(x + y) on |x + y| <= pi/4, as hi + lo (fdlibm's summation, Taylor to x^17).
DD kernel_sin(double x, double y) {
    double z = x * x;
    double v = z * x;
    constexpr double S1 = -1.0 / 6.0;
    double r =
        1.0 / 120.0 +
        z * (-1.0 / 5040.0 +
             z * (1.0 / 362880.0 +
                  z * (-1.0 / 39916800.0 + z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0 +
                                                                          z * (1.0 / 355687428096000.0))))));
    double corr = -((z * (0.5 * y - v * r) - y) - v * S1);
    double hi = x + corr;
    return {hi, corr - (hi - x)};
}

// cos(x + y) on |x + y| <= pi/4, as hi + lo (Taylor to x^18).
DD kernel_cos(double x, double y) {
    double z = x * x;
    double r =
        z * (1.0 / 24.0 +
             z * (-1.0 / 720.0 +
                  z * (1.0 / 40320.0 +
                       z * (-1.0 / 3628800.0 +
                            z * (1.0 / 479001600.0 +
                                 z * (-1.0 / 87178291200.0 +
                                      z * (1.0 / 20922789888000.0 + z * (-1.0 / 6402373705728000.0))))))));
    double hz = 0.5 * z;
    double w = 1.0 - hz;
    double corr = ((1.0 - w) - hz) + (z * r - x * y);
    double hi = w + corr;
    return {hi, corr - (hi - w)};
}

// ---------------------------------------------------------------- atan

// atan(x) for x >= 0 (fdlibm's breakpoints, Taylor series on |t| < 0.44).
double atan_pos(double x) {
    constexpr double atan_hi[4] = {0x1.dac670561bb4fp-2, 0x1.921fb54442d18p-1, 0x1.f730bd281f69bp-1,
                                   0x1.921fb54442d18p+0};
    constexpr double atan_lo[4] = {0x1.a2b7f222f65e2p-56, 0x1.1a62633145c07p-55, 0x1.007887af0cbbdp-56,
                                   0x1.1a62633145c07p-54};
    if (x >= 0x1p66) return atan_hi[3] + atan_lo[3];
    if (x < 0x1p-27) return x;
    int id;
    double t;
    if (x < 0.4375) {
        id = -1;
        t = x;
    } else if (x < 0.6875) {
        id = 0;
        t = (2.0 * x - 1.0) / (2.0 + x);
    } else if (x < 1.1875) {
        id = 1;
        t = (x - 1.0) / (x + 1.0);
    } else if (x < 2.4375) {
        id = 2;
        t = (x - 1.5) / (1.0 + 1.5 * x);
    } else {
        id = 3;
        t = -1.0 / x;
    }
    double z = t * t;
    // s = z/3 - z^2/5 + z^3/7 - ... (21 terms): atan(t) = t - t*s.
    double s = 1.0 / 43.0;
    for (int k = 20; k >= 1; --k) s = 1.0 / double(2 * k + 1) - z * s;
    s = z * s;
    if (id < 0) return t - t * s;
    return atan_hi[id] - ((t * s - atan_lo[id]) - t);
}

inline int exponent_of(double x) {
    return int((bits(x) >> 52) & 0x7ff) - 1023;
}

inline bool is_integer(double y) {
    return std::trunc(y) == y;
}
inline bool is_odd_integer(double y) {
    if (std::fabs(y) >= 0x1p53 || !is_integer(y)) return false;
    return std::trunc(y * 0.5) * 2.0 != y;
}

} // namespace

// ---------------------------------------------------------------- public

double sin(double x) {
    if (!std::isfinite(x)) return kNaN;
    Reduced rd = reduce_any(x);
    switch (rd.quadrant) {
    case 0: {
        DD s = kernel_sin(rd.r.hi, rd.r.lo);
        return s.hi + s.lo;
    }
    case 1: {
        DD c = kernel_cos(rd.r.hi, rd.r.lo);
        return c.hi + c.lo;
    }
    case 2: {
        DD s = kernel_sin(rd.r.hi, rd.r.lo);
        return -(s.hi + s.lo);
    }
    default: {
        DD c = kernel_cos(rd.r.hi, rd.r.lo);
        return -(c.hi + c.lo);
    }
    }
}

double cos(double x) {
    if (!std::isfinite(x)) return kNaN;
    Reduced rd = reduce_any(x);
    switch (rd.quadrant) {
    case 0: {
        DD c = kernel_cos(rd.r.hi, rd.r.lo);
        return c.hi + c.lo;
    }
    case 1: {
        DD s = kernel_sin(rd.r.hi, rd.r.lo);
        return -(s.hi + s.lo);
    }
    case 2: {
        DD c = kernel_cos(rd.r.hi, rd.r.lo);
        return -(c.hi + c.lo);
    }
    default: {
        DD s = kernel_sin(rd.r.hi, rd.r.lo);
        return s.hi + s.lo;
    }
    }
}

void sincos(double x, double* s, double* c) {
    if (!std::isfinite(x)) {
        *s = kNaN;
        *c = kNaN;
        return;
    }
    Reduced rd = reduce_any(x);
    DD ks = kernel_sin(rd.r.hi, rd.r.lo);
    DD kc = kernel_cos(rd.r.hi, rd.r.lo);
    double sv = ks.hi + ks.lo, cv = kc.hi + kc.lo;
    switch (rd.quadrant) {
    case 0:
        *s = sv, *c = cv;
        break;
    case 1:
        *s = cv, *c = -sv;
        break;
    case 2:
        *s = -sv, *c = -cv;
        break;
    default:
        *s = -cv, *c = sv;
        break;
    }
}

double tan(double x) {
    if (!std::isfinite(x)) return kNaN;
    Reduced rd = reduce_any(x);
    if (rd.r.hi == 0.0 && rd.quadrant == 0) return x; // keeps the sign of 0
    DD ks = kernel_sin(rd.r.hi, rd.r.lo);
    DD kc = kernel_cos(rd.r.hi, rd.r.lo);
    if ((rd.quadrant & 1) == 0) {
        DD t = dd_div(ks, kc);
        return t.hi + t.lo;
    }
    DD t = dd_div(kc, ks);
    return -(t.hi + t.lo);
}

double atan(double x) {
    if (x != x) return x;
    return std::signbit(x) ? -atan_pos(-x) : atan_pos(x);
}

double atan2(double y, double x) {
    if (x != x || y != y) return x + y;
    if (x == 1.0) return atan(y);
    int m = (std::signbit(y) ? 1 : 0) | (std::signbit(x) ? 2 : 0);
    if (y == 0.0) {
        if (m < 2) return y;
        return m == 2 ? kPiDD.hi + kPiDD.lo : -kPiDD.hi - kPiDD.lo;
    }
    if (x == 0.0) return y > 0 ? kPio2.hi + kPio2.lo : -kPio2.hi - kPio2.lo;
    if (std::isinf(x)) {
        if (std::isinf(y)) {
            switch (m) {
            case 0:
                return kPio4.hi + kPio4.lo;
            case 1:
                return -kPio4.hi - kPio4.lo;
            case 2:
                return 3.0 * kPio4.hi + 3.0 * kPio4.lo;
            default:
                return -3.0 * kPio4.hi - 3.0 * kPio4.lo;
            }
        }
        switch (m) {
        case 0:
            return 0.0;
        case 1:
            return -0.0;
        case 2:
            return kPiDD.hi + kPiDD.lo;
        default:
            return -kPiDD.hi - kPiDD.lo;
        }
    }
    if (std::isinf(y)) return y > 0 ? kPio2.hi + kPio2.lo : -kPio2.hi - kPio2.lo;
    int k = exponent_of(y) - exponent_of(x);
    double z;
    if (k > 60) {
        z = kPio2.hi + 0.5 * kPio2.lo;
    } else if (x < 0 && k < -60) {
        z = 0.0;
    } else {
        z = atan_pos(std::fabs(y / x));
    }
    switch (m) {
    case 0:
        return z;
    case 1:
        return -z;
    case 2:
        return kPiDD.hi - (z - kPiDD.lo);
    default:
        return (z - kPiDD.lo) - kPiDD.hi;
    }
}

double acos(double x) {
    if (x != x) return x;
    if (x > 1.0 || x < -1.0) return kNaN;
    return atan2(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

double exp(double x) {
    return exp_dd(x, 0.0);
}

double log(double x) {
    if (x != x) return x;
    if (x < 0.0) return kNaN;
    if (x == 0.0) return -kInf;
    if (std::isinf(x)) return x;
    DD l = log_dd(x);
    return l.hi + l.lo;
}

double pow(double x, double y) {
    if (y == 0.0 || x == 1.0) return 1.0;
    if (x != x || y != y) return x + y;
    bool odd = is_odd_integer(y);
    if (std::isinf(y)) {
        double ax = std::fabs(x);
        if (ax == 1.0) return 1.0;
        return (ax < 1.0) == (y < 0) ? kInf : 0.0;
    }
    if (x == 0.0) {
        if (y < 0) return odd ? 1.0 / x : kInf;
        return odd ? x : 0.0;
    }
    if (std::isinf(x)) {
        if (x < 0) {
            if (y < 0) return odd ? -0.0 : 0.0;
            return odd ? -kInf : kInf;
        }
        return y < 0 ? 0.0 : kInf;
    }
    double sign = 1.0;
    if (x < 0) {
        if (!is_integer(y)) return kNaN;
        if (odd) sign = -1.0;
        x = -x;
    }
    DD l = log_dd(x);
    double ph = y * l.hi;
    if (ph > 800.0) return sign * kInf;
    if (ph < -800.0) return sign * 0.0;
    DD p = two_prod(y, l.hi);
    p.lo += y * l.lo;
    p = fast_two_sum(p.hi, p.lo);
    return sign * exp_dd(p.hi, p.lo);
}

// ---------------------------------------------------------------- float
// Written as straight-line steps so that raster/dmath-inl.h can repeat them
// lane by lane; keep the two in step (tests/raster_dmath compares the bits).

namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr float kNaNF = std::numeric_limits<float>::quiet_NaN();

struct FF {
    float hi, lo;
};

inline FF two_prod_f(float a, float b) {
    float p = a * b;
    float ca = 4097.0f * a;
    float ah = ca - (ca - a);
    float al = a - ah;
    float cb = 4097.0f * b;
    float bh = cb - (cb - b);
    float bl = b - bh;
    float err = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    return {p, err};
}

// 2^(hi + lo), |lo| small; the caller has sent NaN elsewhere.
float exp2_ff(float hi, float lo) {
    if (hi > 128.0f) return kInfF;
    if (hi < -151.0f) return 0.0f;
    float k = (hi + 12582912.0f) - 12582912.0f; // round to nearest (1.5 * 2^23)
    float f = (hi - k) + lo;                    // |f| <= 0.5 + tiny
    float p = 0x1.ffcbfcp-17f;
    p = 0x1.430912p-13f + f * p;
    p = 0x1.5d87fep-10f + f * p;
    p = 0x1.3b2ab6p-7f + f * p;
    p = 0x1.c6b08ep-5f + f * p;
    p = 0x1.ebfbe0p-3f + f * p;
    p = 0x1.62e430p-1f + f * p;
    p = 1.0f + f * p;
    int ki = int(k);
    int k1 = ki >> 1; // floor(k / 2)
    int k2 = ki - k1;
    float s1 = std::bit_cast<float>(uint32_t(k1 + 127) << 23);
    float s2 = std::bit_cast<float>(uint32_t(k2 + 127) << 23);
    return (p * s1) * s2;
}

// log2(x) as hi + lo for finite x > 0.
FF log2_ff(float x) {
    float e = 0.0f;
    if (x < 0x1p-126f) { // denormal: scale by 2^23 (exact)
        x = x * 0x1p23f;
        e = -23.0f;
    }
    uint32_t b = std::bit_cast<uint32_t>(x);
    uint32_t mant = b & 0x7fffffu;
    int ex = int(b >> 23) - 127;
    float m;
    if (mant > 0x3504f3u) { // m > sqrt(2): m/2 in [0.707, 1)
        m = std::bit_cast<float>(mant | 0x3f000000u);
        ex += 1;
    } else {
        m = std::bit_cast<float>(mant | 0x3f800000u);
    }
    e = e + float(ex);
    float f = m - 1.0f; // exact
    float dh = 2.0f + f;
    float dl = f - (dh - 2.0f);
    float sh = f / dh;
    FF p = two_prod_f(sh, dh);
    float sl = (((f - p.hi) - p.lo) - sh * dl) / dh;
    float z = sh * sh;
    float t = 2.0f / 11.0f;
    t = 2.0f / 9.0f + z * t;
    t = 2.0f / 7.0f + z * t;
    t = 2.0f / 5.0f + z * t;
    t = 2.0f / 3.0f + z * t;
    t = (sh * z) * t;
    // ln(m) = 2 sh + (2 sl + t); times log2(e) = Lh + Ll.
    float A = 2.0f * sh;
    float B = 2.0f * sl + t;
    constexpr float Lh = 0x1.715476p+0f;
    constexpr float Ll = 0x1.4ae0c0p-26f;
    FF q = two_prod_f(A, Lh);
    float ql = q.lo + (A * Ll + B * Lh);
    float S = e + q.hi; // |e| >= 1 > |q.hi|, or e == 0 (exact)
    float err = q.hi - (S - e);
    float lo = err + ql;
    // Renormalise (two_sum): with e == 0, ql holds the series tail and may
    // be far above ulp(S).
    float H = S + lo;
    float bb = H - S;
    float L = (S - (H - bb)) + (lo - bb);
    return {H, L};
}

} // namespace

float exp2f(float x) {
    if (x != x) return kNaNF;
    return exp2_ff(x, 0.0f);
}

float expf(float x) {
    if (x != x) return kNaNF;
    if (x > 100.0f) return kInfF;
    if (x < -110.0f) return 0.0f;
    constexpr float Lh = 0x1.715476p+0f;
    constexpr float Ll = 0x1.4ae0c0p-26f;
    FF t = two_prod_f(x, Lh);
    float lo = t.lo + x * Ll;
    return exp2_ff(t.hi, lo);
}

float log2f(float x) {
    if (x != x || x < 0.0f) return kNaNF;
    if (x == 0.0f) return -kInfF;
    if (x == kInfF) return kInfF;
    FF l = log2_ff(x);
    return l.hi + l.lo;
}

float powf(float x, float y) {
    if (x != x || y != y || x < 0.0f) return kNaNF;
    if (y == 0.0f || x == 1.0f) return 1.0f;
    if (x == 0.0f) return y > 0.0f ? 0.0f : kInfF;
    if (x == kInfF) return y > 0.0f ? kInfF : 0.0f;
    if (y >= 1.0f && y <= 256.0f && float(int(y)) == y) {
        // A whole exponent (Phong's usual ones): square and multiply in
        // double, rounded to float once. Faster than log and exp, and as
        // good as correctly rounded (16 double roundings at most). The SIMD
        // twin does these multiplications in this order.
        const int n = int(y);
        double p = double(x), r = 1.0;
        for (int k = 0; (n >> k) != 0; ++k) {
            if ((n >> k) & 1) r = r * p;
            p = p * p;
        }
        return float(r);
    }
    FF l = log2_ff(x);
    float ph = y * l.hi;
    if (ph > 256.0f) return kInfF;
    if (ph < -256.0f) return 0.0f;
    FF p = two_prod_f(y, l.hi);
    float lo = p.lo + y * l.lo;
    return exp2_ff(p.hi, lo);
}

} // namespace canopy::dmath
