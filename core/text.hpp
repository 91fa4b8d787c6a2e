// core/text: the small, locale-free text helpers several modules need.
//
// std::tolower depends on the C locale; names in files (materials, keys,
// extensions) are compared the same way on every machine.
#pragma once

#include <string>

namespace canopy {

// A copy with A-Z turned to a-z; every other byte as it is.
inline std::string ascii_lower(std::string s) {
    for (char& c : s)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return s;
}

} // namespace canopy
