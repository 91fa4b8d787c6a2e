// core/text: the small, locale-free text helpers several modules need.
//
// std::tolower depends on the C locale; names in files (materials, keys,
// extensions) are compared the same way on every machine. quote_input is how
// a message shows input: short, escaped.
#pragma once

#include <string>
#include <string_view>

namespace canopy {

// A copy with A-Z turned to a-z; every other byte as it is.
inline std::string ascii_lower(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return s;
}

} // namespace canopy

namespace canopy {

// Input quoted in a message: at most `max_bytes` bytes of `s`, each byte
// outside printable ASCII (control bytes, DEL, bytes >= 0x80) and the
// backslash written as \xNN, and "..." when `s` was longer. What a message
// may show of text it did not understand, so a file read by mistake (a
// password file named as a material library) is never echoed at length and
// nothing in a message can drive a terminal.
inline std::string quote_input(std::string_view s, size_t max_bytes = 40) {
    static const char kHex[] = "0123456789abcdef";
    std::string out;
    const size_t n = s.size() < max_bytes ? s.size() : max_bytes;
    for (size_t i = 0; i < n; ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c >= 0x20 && c < 0x7f && c != '\\') {
            out.push_back(char(c));
        } else {
            out += "\\x";
            out.push_back(kHex[c >> 4]);
            out.push_back(kHex[c & 15]);
        }
    }
    if (s.size() > n) out += "...";
    return out;
}

} // namespace canopy
