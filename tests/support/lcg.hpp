// tests/support/lcg: a small seeded generator for property tests (Knuth's
// MMIX constants), so a failing case is the same case on every machine.
#pragma once

#include <cstdint>

namespace canopy::test {

struct Lcg {
    uint64_t s;
    double next() { // [0, 1)
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return double(s >> 11) * (1.0 / 9007199254740992.0);
    }
};

} // namespace canopy::test
