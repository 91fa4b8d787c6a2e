// io/toml_values: reading typed values out of toml++ nodes with errors that
// name the key and its line, shared by the style tables' readers
// (io/style_blobs_toml, io/style_regions_toml). Internal to io.
//
// `name` is the key as the user should see it ("blobs.detail",
// "regions.layers[2].color"); every message starts with it.
#pragma once

#include <cstdint>
#include <string>

#include <toml++/toml.h>

#include "core/status.hpp"

namespace canopy::io::toml_values {

inline Error at(const toml::source_region& src, const std::string& message) {
    return make_error(ErrorKind::InvalidInput, message, src.path ? *src.path : std::string(),
                      int(src.begin.line), int(src.begin.column));
}

inline Error at(const toml::node& n, const std::string& message) {
    return at(n.source(), message);
}

// An integer or a float (an integer too large for a double is refused,
// not dereferenced).
inline Status number(const toml::node& n, const std::string& name, double& out) {
    if (auto v = n.value<double>(); v && (n.is_floating_point() || n.is_integer())) {
        out = *v;
        return {};
    }
    return at(n, name + ": expected a number");
}

inline Status number(const toml::node& n, const std::string& name, float& out) {
    double d = 0;
    Status s = number(n, name, d);
    if (s) out = float(d);
    return s;
}

// An integer within [-limit, limit].
inline Status integer(const toml::node& n, const std::string& name, int& out, int64_t limit) {
    if (!n.is_integer()) return at(n, name + ": expected an integer");
    const int64_t v = *n.value<int64_t>();
    if (v < -limit || v > limit) return at(n, name + ": integer out of range");
    out = int(v);
    return {};
}

inline Status string(const toml::node& n, const std::string& name, std::string& out) {
    if (!n.is_string()) return at(n, name + ": expected a string");
    out = *n.value<std::string>();
    return {};
}

// An array of exactly N numbers.
template <int N>
Status numbers(const toml::node& n, const std::string& name, float* out) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != size_t(N))
        return at(n, name + ": expected an array of " + std::to_string(N) + " numbers");
    for (int i = 0; i < N; ++i)
        if (Status s = number((*a)[size_t(i)], name, out[i]); !s) return s;
    return {};
}

// "#rrggbb" to three bytes; false when it is not that.
inline bool hex_rgb(const std::string& c, uint8_t out[3]) {
    auto hex = [](char h) {
        return h >= '0' && h <= '9'   ? h - '0'
               : h >= 'a' && h <= 'f' ? h - 'a' + 10
               : h >= 'A' && h <= 'F' ? h - 'A' + 10
                                      : -1;
    };
    if (c.size() != 7 || c[0] != '#') return false;
    for (size_t i = 1; i < 7; ++i)
        if (hex(c[i]) < 0) return false;
    for (size_t i = 0; i < 3; ++i) out[i] = uint8_t(hex(c[1 + 2 * i]) * 16 + hex(c[2 + 2 * i]));
    return true;
}

} // namespace canopy::io::toml_values
