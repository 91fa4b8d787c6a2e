#include "raster/samples.hpp"

#include <array>

namespace canopy::raster {
namespace {

constexpr std::array<SampleOffset, 1> k1 = {{{0, 0}}};
constexpr std::array<SampleOffset, 4> k4 = {{{-2, -6}, {6, -2}, {-6, 2}, {2, 6}}};
constexpr std::array<SampleOffset, 8> k8 = {
    {{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}}};
constexpr std::array<SampleOffset, 16> k16 = {{{1, 1},
                                               {-1, -3},
                                               {-3, 2},
                                               {4, -1},
                                               {-5, -2},
                                               {2, 5},
                                               {5, 3},
                                               {3, -5},
                                               {-2, 6},
                                               {0, -7},
                                               {-4, -6},
                                               {-6, 4},
                                               {-8, 0},
                                               {7, -4},
                                               {6, 7},
                                               {-7, -8}}};

} // namespace

std::span<const SampleOffset> sample_pattern(int samples) {
    switch (samples) {
    case 1:
        return k1;
    case 4:
        return k4;
    case 8:
        return k8;
    case 16:
        return k16;
    default:
        return {};
    }
}

} // namespace canopy::raster
