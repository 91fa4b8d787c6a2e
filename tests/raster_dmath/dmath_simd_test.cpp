// The Highway twins in raster/dmath-inl.h give the scalar float functions'
// bits on every lane, for every target compiled into this binary (dynamic
// dispatch, as the shading kernels use them).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster_dmath/dmath_simd_test.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include "hwy/highway.h"
#include "raster/dmath-inl.h"

#include <cstddef>

HWY_BEFORE_NAMESPACE();
namespace canopy_dmath_test::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// which: 0 expf, 1 exp2f, 2 log2f, 3 powf. n is a multiple of 16 (the widest vector).
void RunFloat(int which, const float* x, const float* y, float* out, size_t n) {
    const hn::ScalableTag<float> d;
    const size_t N = hn::Lanes(d);
    for (size_t i = 0; i + N <= n; i += N) {
        const auto vx = hn::LoadU(d, x + i);
        hn::Vec<decltype(d)> r;
        switch (which) {
        case 0:
            r = canopy::dmath::HWY_NAMESPACE::ExpF(d, vx);
            break;
        case 1:
            r = canopy::dmath::HWY_NAMESPACE::Exp2F(d, vx);
            break;
        case 2:
            r = canopy::dmath::HWY_NAMESPACE::Log2F(d, vx);
            break;
        default:
            r = canopy::dmath::HWY_NAMESPACE::PowF(d, vx, hn::LoadU(d, y + i));
            break;
        }
        hn::StoreU(r, d, out + i);
    }
}

} // namespace canopy_dmath_test::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "raster/dmath.hpp"

namespace canopy_dmath_test {
HWY_EXPORT(RunFloat);

namespace {

std::vector<float> special_floats() {
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> v = {0.0f,
                            -0.0f,
                            0x1p-149f,
                            0x1p-140f,
                            0x1.8p-127f,
                            0x1p-126f,
                            1e-38f,
                            1e-30f,
                            1e-10f,
                            0.001f,
                            0.25f,
                            0.5f,
                            0.70710677f,
                            0.7071068f,
                            0.9999999f,
                            1.0f,
                            1.0000001f,
                            1.4142135f,
                            1.4142137f,
                            2.0f,
                            3.0f,
                            10.0f,
                            87.0f,
                            88.72f,
                            88.73f,
                            100.0f,
                            100.5f,
                            -103.0f,
                            -103.97f,
                            -104.0f,
                            -110.0f,
                            -110.5f,
                            127.0f,
                            127.99f,
                            128.0f,
                            128.5f,
                            -126.0f,
                            -149.0f,
                            -150.0f,
                            -150.5f,
                            -151.0f,
                            -151.5f,
                            -1.0f,
                            -0.5f,
                            -2.0f,
                            1e30f,
                            -1e30f,
                            3.4028235e38f,
                            -3.4028235e38f,
                            inf,
                            -inf,
                            std::numeric_limits<float>::quiet_NaN(),
                            -std::numeric_limits<float>::quiet_NaN(),
                            std::bit_cast<float>(0x7f800001u)};
    return v;
}

// Specials, then random bit patterns (every kind of float), then random
// values in the ranges the renderer uses.
std::vector<float> inputs(uint64_t seed, size_t random_bits, size_t random_range, double lo, double hi) {
    std::vector<float> v = special_floats();
    canopy::Rng rng(seed);
    for (size_t i = 0; i < random_bits; ++i) v.push_back(std::bit_cast<float>(rng.next_u32()));
    for (size_t i = 0; i < random_range; ++i) v.push_back(float(rng.uniform(lo, hi)));
    while (v.size() % 16 != 0) v.push_back(1.0f);
    return v;
}

float scalar(int which, float x, float y) {
    switch (which) {
    case 0:
        return canopy::dmath::expf(x);
    case 1:
        return canopy::dmath::exp2f(x);
    case 2:
        return canopy::dmath::log2f(x);
    default:
        return canopy::dmath::powf(x, y);
    }
}

// Number of lanes whose bits differ from the scalar function; reports the first.
size_t compare(int which, const std::vector<float>& x, const std::vector<float>& y, const char* target) {
    std::vector<float> out(x.size(), -12345.0f);
    HWY_DYNAMIC_DISPATCH(RunFloat)(which, x.data(), y.data(), out.data(), x.size());
    size_t bad = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        const uint32_t want = std::bit_cast<uint32_t>(scalar(which, x[i], y[i]));
        const uint32_t got = std::bit_cast<uint32_t>(out[i]);
        if (want != got && bad++ == 0) {
            UNSCOPED_INFO(target << " function " << which << ": x=" << x[i] << " y=" << y[i]
                                 << " scalar bits " << want << " simd bits " << got);
        }
    }
    return bad;
}

} // namespace

TEST_CASE("dmath SIMD twins match the scalar float functions bit for bit on every target", "[dmath][simd]") {
    const std::vector<float> xs = inputs(1, 20000, 20000, -160.0, 160.0);
    const std::vector<float> pos = inputs(2, 20000, 20000, 0.0, 4.0);
    std::vector<float> none(xs.size(), 0.0f);
    // powf: every special x against every special y, then (0, 1] x [1, 256], then random bits.
    std::vector<float> px, py;
    const std::vector<float> sp = special_floats();
    for (float a : sp)
        for (float b : sp) px.push_back(a), py.push_back(b);
    canopy::Rng rng(3);
    for (int i = 0; i < 20000; ++i)
        px.push_back(float(rng.uniform())), py.push_back(float(rng.uniform(1.0, 256.0)));
    for (int i = 0; i < 20000; ++i)
        px.push_back(std::bit_cast<float>(rng.next_u32())),
            py.push_back(std::bit_cast<float>(rng.next_u32()));
    for (int i = 0; i < 20000; ++i)
        px.push_back(float(rng.uniform(0.0, 3.0))), py.push_back(float(rng.uniform(-300.0, 300.0)));
    // Whole exponents: lanes of different ones, then vectors of one each
    // (powf's two square-and-multiply paths), x up to overflow.
    for (int i = 0; i < 20000; ++i)
        px.push_back(float(rng.uniform(0.0, 1.5))), py.push_back(float(1 + rng.next_u32() % 256u));
    while (px.size() % 16 != 0) px.push_back(1.0f), py.push_back(1.0f);
    for (int v = 0; v < 2000; ++v) {
        const float n = float(1 + rng.next_u32() % 256u);
        for (int j = 0; j < 16; ++j)
            px.push_back(j == 0 ? sp[size_t(v) % sp.size()] : float(rng.uniform(0.0, 3.0))), py.push_back(n);
    }
    while (px.size() % 16 != 0) px.push_back(1.0f), py.push_back(1.0f);

    const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
    REQUIRE(!targets.empty());
    size_t tested = 0;
    // Every entry, the best target (entry 0, AVX3 on this machine) included:
    // it is the one most users run.
    for (size_t t = 0; t < targets.size(); ++t) {
        hwy::SetSupportedTargetsForTest(targets[t]);
        const char* name = hwy::TargetName(targets[t]);
        INFO("target " << name);
        CHECK(compare(0, xs, none, name) == 0);
        CHECK(compare(1, xs, none, name) == 0);
        CHECK(compare(2, pos, none, name) == 0);
        CHECK(compare(2, xs, none, name) == 0);
        CHECK(compare(3, px, py, name) == 0);
        ++tested;
    }
    hwy::SetSupportedTargetsForTest(0);
    CHECK(tested == targets.size());
}

} // namespace canopy_dmath_test
#endif // HWY_ONCE
