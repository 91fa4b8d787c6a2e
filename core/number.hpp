// core/number: the one way Canopy reads a float from text, so a flag, a
// scene value and an OBJ vertex agree on what a number is.
//
// The whole token must be a decimal number (what std::from_chars accepts,
// with an optional leading '+'), correctly rounded to float. NaN and
// infinities are refused everywhere: nothing Canopy draws has a meaning for
// them and they poison every comparison after. A value too small for a float
// reads as 0 (with its sign), as an IEEE conversion would give; one too
// large is refused as "out of float range" rather than turned into an
// infinity.
#pragma once

#include <charconv>
#include <string_view>

namespace canopy {

enum class NumberStatus { Ok, Malformed, NotFinite, OutOfRange };

struct ParsedFloat {
    float value = 0.0f;
    NumberStatus status = NumberStatus::Malformed;
};

inline ParsedFloat parse_float(std::string_view token) {
    if (!token.empty() && token[0] == '+') token.remove_prefix(1);
    if (token.empty() || token[0] == '+') return {};
    float v = 0.0f;
    const char* end = token.data() + token.size();
    auto [p, ec] = std::from_chars(token.data(), end, v);
    if (p != end || (ec != std::errc() && ec != std::errc::result_out_of_range)) return {};
    if (ec == std::errc::result_out_of_range) {
        // Well-formed, only too small or too large for a float. A double
        // holds every float denormal, so those round through it.
        double d = 0.0;
        auto [q, ec2] = std::from_chars(token.data(), end, d);
        if (ec2 == std::errc() && q == end)
            return d > -3.4028234663852886e38 && d < 3.4028234663852886e38
                       ? ParsedFloat{float(d), NumberStatus::Ok}
                       : ParsedFloat{0.0f, NumberStatus::OutOfRange};
        // Beyond a double too: small if its exponent is negative, or if it
        // has none and no digit before the point is non-zero ("0.000...1").
        const size_t e = token.find_first_of("eE");
        bool small = false;
        if (e != std::string_view::npos) {
            small = e + 1 < token.size() && token[e + 1] == '-';
        } else {
            small = true;
            for (char c : token.substr(0, token.find('.')))
                if (c >= '1' && c <= '9') small = false;
        }
        if (small) return {token[0] == '-' ? -0.0f : 0.0f, NumberStatus::Ok};
        return {0.0f, NumberStatus::OutOfRange};
    }
    if (!(v - v == 0.0f)) return {0.0f, NumberStatus::NotFinite};
    return {v, NumberStatus::Ok};
}

// What is wrong, to follow the quoted token: "'1e39' is out of float range".
inline const char* number_status_text(NumberStatus s) {
    switch (s) {
    case NumberStatus::Ok:
        return "is a number";
    case NumberStatus::Malformed:
        return "is not a number";
    case NumberStatus::NotFinite:
        return "is not a finite number";
    case NumberStatus::OutOfRange:
        return "is out of float range";
    }
    return "is not a number";
}

} // namespace canopy
