#include "cli/frame_pattern.hpp"

#include "core/text.hpp"

namespace canopy::cli {
namespace {

// Walks the pattern; calls `conv(width)` at the conversion. False on a bad one.
template <typename Lit, typename Conv>
bool walk(const std::string& p, Lit lit, Conv conv, int& conversions) {
    conversions = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        if (p[i] != '%') {
            lit(p[i]);
            continue;
        }
        if (i + 1 < p.size() && p[i + 1] == '%') {
            lit('%');
            ++i;
            continue;
        }
        size_t j = i + 1;
        int width = 0;
        if (j < p.size() && p[j] == '0') {
            ++j;
            if (j >= p.size() || p[j] < '1' || p[j] > '9') return false;
            width = p[j] - '0';
            ++j;
        }
        if (j >= p.size() || p[j] != 'd') return false;
        conv(width);
        ++conversions;
        i = j;
    }
    return true;
}

} // namespace

Status check_frame_pattern(const std::string& pattern) {
    int n = 0;
    const bool ok = walk(
        pattern, [](char) {}, [](int) {}, n);
    if (!ok || n != 1)
        return make_error(ErrorKind::InvalidInput, "-o: expected a file pattern with one %d or %0Nd (N 1-9), "
                                                   "e.g. frames/frame_%04d.png, got '" +
                                                       quote_input(pattern, 256) + "'");
    return {};
}

std::string frame_path(const std::string& pattern, int frame) {
    std::string out;
    int n = 0;
    walk(
        pattern, [&](char c) { out += c; },
        [&](int width) {
            std::string d = std::to_string(frame);
            if (int(d.size()) < width) d.insert(0, size_t(width) - d.size(), '0');
            out += d;
        },
        n);
    return out;
}

} // namespace canopy::cli
