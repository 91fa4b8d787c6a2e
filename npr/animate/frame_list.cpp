#include "npr/animate/frame_list.hpp"

#include <algorithm>
#include <charconv>
#include <string>

#include "core/text.hpp"
#include "npr/animate/limits.hpp"

namespace canopy::npr::animate {
namespace {

Error item_error(size_t item, std::string_view text, const std::string& what) {
    return make_error(ErrorKind::InvalidInput,
                      "frame list: item " + std::to_string(item) + " '" + quote_input(text) + "': " + what);
}

// A whole number in [0, 2^31) filling `s` exactly.
bool whole(std::string_view s, long long& out) {
    if (s.empty() || s.size() > 10) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
}

} // namespace

Result<std::vector<int>> parse_frame_list(std::string_view text, int frame_count) {
    if (frame_count < 1 || frame_count > limits::kMaxFrames)
        return make_error(ErrorKind::LimitExceeded, "frame count: expected 1 to " +
                                                        std::to_string(limits::kMaxFrames) + ", got " +
                                                        std::to_string(frame_count));
    if (text.size() > limits::kMaxFrameListBytes)
        return make_error(ErrorKind::LimitExceeded,
                          "frame list: longer than " + std::to_string(limits::kMaxFrameListBytes) + " bytes");
    if (trim(text).empty()) return make_error(ErrorKind::InvalidInput, "frame list: empty");
    std::vector<uint8_t> chosen(size_t(frame_count), 0);
    size_t item = 0, start = 0;
    while (start <= text.size()) {
        size_t end = text.find(',', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view it = trim(text.substr(start, end - start));
        ++item;
        start = end + 1;
        if (it.empty()) return item_error(item, it, "empty item");
        long long a = 0, b = 0, step = 1;
        const size_t dash = it.find('-');
        if (dash == std::string_view::npos) {
            if (!whole(it, a)) return item_error(item, it, "expected N, A-B or A-BxS");
            b = a;
        } else {
            std::string_view rest = it.substr(dash + 1);
            const size_t x = rest.find('x');
            if (!whole(it.substr(0, dash), a) ||
                !whole(x == std::string_view::npos ? rest : rest.substr(0, x), b))
                return item_error(item, it, "expected N, A-B or A-BxS");
            if (x != std::string_view::npos && !whole(rest.substr(x + 1), step))
                return item_error(item, it, "expected N, A-B or A-BxS");
            if (b < a) return item_error(item, it, "the range ends before it starts");
            if (step < 1) return item_error(item, it, "the step must be at least 1");
        }
        if (b >= frame_count)
            return item_error(item, it,
                              "frame " + std::to_string(b) + " is past the shot's last frame " +
                                  std::to_string(frame_count - 1));
        for (long long f = a; f <= b; f += step) chosen[size_t(f)] = 1;
    }
    std::vector<int> out;
    for (int f = 0; f < frame_count; ++f)
        if (chosen[size_t(f)]) out.push_back(f);
    return out;
}

std::vector<int> all_frames(int frame_count) {
    std::vector<int> out(size_t(std::max(frame_count, 0)));
    for (size_t i = 0; i < out.size(); ++i) out[i] = int(i);
    return out;
}

std::vector<int> shard_frames(const std::vector<int>& frames, int index, int count) {
    if (count < 1 || index < 0 || index >= count) return {};
    const size_t n = frames.size(), c = size_t(count), i = size_t(index);
    const size_t base = n / c, extra = n % c;
    const size_t begin = i * base + std::min(i, extra);
    const size_t len = base + (i < extra ? 1 : 0);
    return std::vector<int>(frames.begin() + long(begin), frames.begin() + long(begin + len));
}

} // namespace canopy::npr::animate
