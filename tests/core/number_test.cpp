// core/number: what every reader of Canopy takes for a float.
#include <catch2/catch.hpp>

#include <cstring>

#include "core/number.hpp"

using canopy::NumberStatus;
using canopy::parse_float;

namespace {
uint32_t bits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}
} // namespace

TEST_CASE("parse_float reads decimal floats, correctly rounded", "[number]") {
    CHECK(parse_float("1.5").value == 1.5f);
    CHECK(parse_float("+2").value == 2.0f);
    CHECK(parse_float("-0.1").value == -0.1f);
    CHECK(parse_float("3.4028234e38").value == 3.4028234e38f);
    CHECK(parse_float("1e-3").status == NumberStatus::Ok);
}

TEST_CASE("parse_float refuses what is not a finite float", "[number]") {
    for (const char* t : {"", "+", "++1", "1.5x", " 1", "1,5", "0x10", "e5"})
        CHECK(parse_float(t).status == NumberStatus::Malformed);
    for (const char* t : {"nan", "-nan", "inf", "-inf", "infinity", "NaN"})
        CHECK(parse_float(t).status == NumberStatus::NotFinite);
    for (const char* t : {"1e39", "-1e39", "3.5e38", "1e400", "-1e99999"})
        CHECK(parse_float(t).status == NumberStatus::OutOfRange);
    CHECK(std::string(canopy::number_status_text(NumberStatus::OutOfRange)) == "is out of float range");
}

TEST_CASE("parse_float reads a value too small for a float as 0 or its denormal", "[number]") {
    CHECK(parse_float("1e-50").status == NumberStatus::Ok);
    CHECK(bits(parse_float("1e-50").value) == 0u);
    CHECK(bits(parse_float("-1e-50").value) == 0x80000000u);
    CHECK(bits(parse_float("1e-400").value) == 0u);
    CHECK(bits(parse_float("-1e-99999").value) == 0x80000000u);
    CHECK(bits(parse_float("0." + std::string(400, '0') + "1").value) == 0u);
    // The smallest denormal, 2^-149, survives.
    CHECK(bits(parse_float("1.401298464324817e-45").value) == 1u);
    CHECK(bits(parse_float("1e-40").value) == bits(1e-40f));
}
