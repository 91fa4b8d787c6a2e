// Bounds the error of canopy::dmath against libm (long double where it has
// more precision than double), and pins the special values. Tests may call
// libm; the library may not.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include "core/rng.hpp"
#include "raster/dmath.hpp"

namespace dm = canopy::dmath;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kInfF = std::numeric_limits<float>::infinity();

// |got - ref| in units of the last place of ref rounded to double.
double ulps(double got, long double ref) {
    double r = double(ref);
    if (got == r) return 0.0;
    if (!std::isfinite(r) || !std::isfinite(got)) return 1e300;
    int e = 0;
    std::frexp(r, &e);
    double ulp = std::ldexp(1.0, std::max(e - 53, -1074));
    return double(std::fabs((static_cast<long double>(got) - ref) / ulp));
}

double ulps_f(float got, double ref) {
    float r = float(ref);
    if (got == r) return 0.0;
    if (!std::isfinite(r) || !std::isfinite(got)) return 1e30;
    int e = 0;
    std::frexp(r, &e);
    double ulp = std::ldexp(1.0, std::max(e - 24, -149));
    return std::fabs((double(got) - ref) / ulp);
}

double max_ulps(const std::function<double(double)>& f, const std::function<long double(long double)>& ref,
                double lo, double hi, int n = 100000) {
    canopy::Rng rng(42);
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
        double x = rng.uniform(lo, hi);
        worst = std::max(worst, ulps(f(x), ref(x)));
    }
    return worst;
}

double max_ulps_f(const std::function<float(float)>& f, const std::function<double(double)>& ref, double lo,
                  double hi, int n = 200000) {
    canopy::Rng rng(7);
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
        float x = float(rng.uniform(lo, hi));
        worst = std::max(worst, ulps_f(f(x), ref(x)));
    }
    return worst;
}

} // namespace

TEST_CASE("dmath sin, cos, tan stay within 1 ulp of libm", "[dmath]") {
    auto s = [](double x) { return dm::sin(x); };
    auto c = [](double x) { return dm::cos(x); };
    auto t = [](double x) { return dm::tan(x); };
    auto sl = [](long double x) { return sinl(x); };
    auto cl = [](long double x) { return cosl(x); };
    auto tl = [](long double x) { return tanl(x); };
    CHECK(max_ulps(s, sl, -0.8, 0.8) <= 1.0);
    CHECK(max_ulps(s, sl, -20.0, 20.0) <= 1.0);
    CHECK(max_ulps(c, cl, -20.0, 20.0) <= 1.0);
    CHECK(max_ulps(t, tl, -20.0, 20.0) <= 1.0);
    CHECK(max_ulps(s, sl, 1e5, 1e22) <= 1.0); // Payne-Hanek range
    CHECK(max_ulps(c, cl, -1e300, -1e200) <= 1.0);
    // sincos gives the same bits as sin and cos.
    canopy::Rng rng(3);
    for (int i = 0; i < 1000; ++i) {
        double x = rng.uniform(-1e4, 1e4), sv = 0, cv = 0;
        dm::sincos(x, &sv, &cv);
        REQUIRE(sv == dm::sin(x));
        REQUIRE(cv == dm::cos(x));
    }
}

TEST_CASE("dmath sin, cos, tan special and huge arguments", "[dmath]") {
    CHECK(std::signbit(dm::sin(-0.0)));
    CHECK(dm::sin(0.0) == 0.0);
    CHECK(dm::cos(0.0) == 1.0);
    CHECK(dm::sin(5e-324) == 5e-324);
    CHECK(std::signbit(dm::tan(-0.0)));
    CHECK(std::isnan(dm::sin(kInf)));
    CHECK(std::isnan(dm::cos(-kInf)));
    CHECK(std::isnan(dm::tan(std::nan(""))));
    // The reduction is exact for any finite double: these match libm's bits.
    for (double x : {1e30, -1e30, 1e300, 1.7976931348623157e308, 0x1p1023, 6381956970095103.0 * 0x1p797}) {
        INFO(x);
        double s = dm::sin(x);
        CHECK(s >= -1.0);
        CHECK(s <= 1.0);
        CHECK(ulps(s, sinl((long double)x)) <= 1.0);
        CHECK(ulps(dm::cos(x), cosl((long double)x)) <= 1.0);
    }
    CHECK(dm::sin(dm::kPi) == std::sin(dm::kPi));
    CHECK(dm::cos(dm::kPi / 2) == std::cos(dm::kPi / 2));
}

TEST_CASE("dmath atan, atan2, acos", "[dmath]") {
    auto a = [](double x) { return dm::atan(x); };
    auto al = [](long double x) { return atanl(x); };
    CHECK(max_ulps(a, al, -3.0, 3.0) <= 1.0);
    CHECK(max_ulps(a, al, -1e8, 1e8) <= 1.0);
    CHECK(max_ulps([](double x) { return dm::acos(x); }, [](long double x) { return acosl(x); }, -1.0, 1.0) <=
          2.0);
    canopy::Rng rng(11);
    double worst = 0;
    for (int i = 0; i < 100000; ++i) {
        double y = rng.uniform(-10, 10), x = rng.uniform(-10, 10);
        worst = std::max(worst, ulps(dm::atan2(y, x), atan2l(y, x)));
    }
    CHECK(worst <= 1.5);
    CHECK(dm::atan(kInf) == std::atan(kInf));
    CHECK(dm::atan(-kInf) == std::atan(-kInf));
    CHECK(std::signbit(dm::atan(-0.0)));
    CHECK(dm::atan2(0.0, -1.0) == std::atan2(0.0, -1.0));
    CHECK(dm::atan2(-0.0, -1.0) == std::atan2(-0.0, -1.0));
    CHECK(dm::atan2(1.0, 0.0) == std::atan2(1.0, 0.0));
    CHECK(dm::atan2(kInf, -kInf) == std::atan2(kInf, -kInf));
    CHECK(dm::atan2(1e-300, -1e300) == std::atan2(1e-300, -1e300));
    CHECK(dm::acos(1.0) == 0.0);
    CHECK(dm::acos(-1.0) == std::acos(-1.0));
    CHECK(std::isnan(dm::acos(1.0000000000000002)));
    CHECK(std::isnan(dm::atan2(std::nan(""), 1.0)));
}

TEST_CASE("dmath exp, log, pow", "[dmath]") {
    auto e = [](double x) { return dm::exp(x); };
    auto el = [](long double x) { return expl(x); };
    CHECK(max_ulps(e, el, -700.0, 709.0) <= 1.0);
    CHECK(max_ulps(e, el, -1.0, 1.0) <= 1.0);
    CHECK(max_ulps([](double x) { return dm::log(x); }, [](long double x) { return logl(x); }, 0.5, 2.0) <=
          1.0);
    CHECK(max_ulps([](double x) { return dm::log(x); }, [](long double x) { return logl(x); }, 1e-300,
                   1e-200) <= 1.0);
    canopy::Rng rng(5);
    double worst = 0;
    for (int i = 0; i < 100000; ++i) {
        double x = rng.uniform(0.0, 1000.0), y = rng.uniform(-100.0, 100.0);
        long double ref = powl(x, y);
        if (ref > 1e-300L && ref < 1e300L) worst = std::max(worst, ulps(dm::pow(x, y), ref));
        double x2 = rng.uniform(0.99, 1.01), y2 = rng.uniform(-60000.0, 60000.0);
        worst = std::max(worst, ulps(dm::pow(x2, y2), powl(x2, y2)));
    }
    CHECK(worst <= 1.0);
    // Special values (C99 Annex F).
    CHECK(dm::exp(0.0) == 1.0);
    CHECK(dm::exp(710.0) == kInf);
    CHECK(dm::exp(-746.0) == 0.0);
    CHECK(dm::exp(-kInf) == 0.0);
    CHECK(dm::exp(-740.0) == std::exp(-740.0)); // denormal result
    CHECK(std::isnan(dm::exp(std::nan(""))));
    CHECK(dm::log(1.0) == 0.0);
    CHECK(dm::log(0.0) == -kInf);
    CHECK(std::isnan(dm::log(-1.0)));
    CHECK(dm::log(5e-324) == std::log(5e-324));
    CHECK(dm::pow(2.0, 10.0) == 1024.0);
    CHECK(dm::pow(-2.0, 3.0) == -8.0);
    CHECK(std::isnan(dm::pow(-2.0, 0.5)));
    CHECK(dm::pow(0.0, -1.0) == kInf);
    CHECK(dm::pow(-0.0, -3.0) == -kInf);
    CHECK(std::signbit(dm::pow(-0.0, 3.0)));
    CHECK(dm::pow(std::nan(""), 0.0) == 1.0);
    CHECK(dm::pow(1.0, std::nan("")) == 1.0);
    CHECK(dm::pow(0.5, kInf) == 0.0);
    CHECK(dm::pow(0.5, -kInf) == kInf);
    CHECK(dm::pow(-1.0, kInf) == 1.0);
    CHECK(dm::pow(-kInf, 3.0) == -kInf);
    CHECK(dm::pow(10.0, 400.0) == kInf);
    CHECK(dm::pow(10.0, -400.0) == 0.0);
}

TEST_CASE("dmath float functions", "[dmath]") {
    CHECK(max_ulps_f(
              dm::expf, [](double x) { return std::exp(x); }, -103.0, 88.0) <= 1.5);
    CHECK(max_ulps_f(
              dm::expf, [](double x) { return std::exp(x); }, -1.0, 1.0) <= 1.5);
    CHECK(max_ulps_f(
              dm::exp2f, [](double x) { return std::exp2(x); }, -149.0, 127.9) <= 1.5);
    CHECK(max_ulps_f(
              dm::log2f, [](double x) { return std::log2(x); }, 0.5, 2.0) <= 1.0);
    CHECK(max_ulps_f(
              dm::log2f, [](double x) { return std::log2(x); }, 1e-45, 3e38) <= 1.0);
    // powf: relative error < 1e-6 for x in (0, 1], y in [1, 256] (Phong specular).
    canopy::Rng rng(9);
    double worst = 0;
    for (int i = 0; i < 300000; ++i) {
        float x = float(rng.uniform()), y = float(rng.uniform(1.0, 256.0));
        if (x == 0.0f) continue;
        double ref = std::pow(double(x), double(y));
        if (ref < 1e-37) continue; // below FLT_MIN the result is denormal: absolute error only
        worst = std::max(worst, std::fabs(double(dm::powf(x, y)) - ref) / ref);
    }
    CHECK(worst < 1e-6);
    // Whole exponents 1..256 square and multiply in double, rounded once:
    // within half an ulp (plus the double products' 1e-15) of the exact power.
    double worst_whole = 0;
    int inexact = 0;
    for (int i = 0; i < 200000; ++i) {
        const float x = float(rng.uniform(0.0, 1.5));
        const int n = 1 + int(rng.next_u32() % 256u);
        const double ref = std::pow(double(x), double(n));
        if (ref < 1e-37 || ref > 1e38) continue;
        const double u = ulps_f(dm::powf(x, float(n)), ref);
        worst_whole = std::max(worst_whole, u);
        inexact += u != 0.0 && u > 0.5;
    }
    CHECK(worst_whole <= 0.5000001);
    CHECK(inexact == 0);
    CHECK(dm::powf(0.5f, 256.0f) == 0.0f); // 2^-256: below the smallest float
    CHECK(dm::powf(2.0f, 127.0f) == 0x1p127f);
    CHECK(dm::powf(2.0f, 128.0f) == kInfF);
    CHECK(dm::powf(3.0f, 5.0f) == 243.0f);
    CHECK(dm::powf(0.0f, 1.0f) == 0.0f);
    CHECK(dm::powf(0.0f, 256.0f) == 0.0f);
    CHECK(dm::powf(0.0f, 0.5f) == 0.0f);
    CHECK(dm::powf(0.0f, 0.0f) == 1.0f);
    CHECK(dm::powf(1.0f, 200.0f) == 1.0f);
    CHECK(dm::powf(0.5f, 2.0f) == 0.25f);
    CHECK(dm::powf(2.0f, 10.0f) == 1024.0f);
    CHECK(dm::powf(1e-30f, 10.0f) == 0.0f);
    CHECK(dm::powf(kInfF, 2.0f) == kInfF);
    CHECK(std::isnan(dm::powf(-1.0f, 2.0f)));
    CHECK(dm::exp2f(0.0f) == 1.0f);
    CHECK(dm::exp2f(-149.0f) == 0x1p-149f);
    CHECK(dm::exp2f(127.0f) == 0x1p127f);
    CHECK(dm::exp2f(128.0f) == kInfF);
    CHECK(dm::exp2f(-kInfF) == 0.0f);
    CHECK(dm::expf(0.0f) == 1.0f);
    CHECK(dm::expf(89.0f) == kInfF);
    CHECK(dm::log2f(1.0f) == 0.0f);
    CHECK(dm::log2f(8.0f) == 3.0f);
    CHECK(dm::log2f(0x1p-149f) == -149.0f);
    CHECK(dm::log2f(0.0f) == -kInfF);
    CHECK(dm::log2f(kInfF) == kInfF);
    CHECK(std::isnan(dm::log2f(-1.0f)));
}
