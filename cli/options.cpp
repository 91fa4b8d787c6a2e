#include "cli/options.hpp"

#include <algorithm>
#include <charconv>
#include <vector>

#include "core/number.hpp"
#include "core/text.hpp"

namespace canopy::cli {

std::optional<Size> parse_size(const std::string& text, int max_side) {
    size_t x = text.find_first_of("xX");
    if (x == std::string::npos) return std::nullopt;
    Size s;
    const char* b = text.data();
    auto r1 = std::from_chars(b, b + x, s.width);
    auto r2 = std::from_chars(b + x + 1, b + text.size(), s.height);
    if (r1.ec != std::errc() || r1.ptr != b + x || r2.ec != std::errc() || r2.ptr != b + text.size())
        return std::nullopt;
    if (s.width < 1 || s.height < 1 || s.width > max_side || s.height > max_side) return std::nullopt;
    return s;
}

} // namespace canopy::cli

namespace canopy::cli {

// The 148 named colours of CSS Color Module Level 4 (sorted by name).
struct NamedColour {
    const char* name;
    uint32_t rgb;
};
constexpr NamedColour kCssColours[] = {
    {"aliceblue", 0xf0f8ff},
    {"antiquewhite", 0xfaebd7},
    {"aqua", 0x00ffff},
    {"aquamarine", 0x7fffd4},
    {"azure", 0xf0ffff},
    {"beige", 0xf5f5dc},
    {"bisque", 0xffe4c4},
    {"black", 0x000000},
    {"blanchedalmond", 0xffebcd},
    {"blue", 0x0000ff},
    {"blueviolet", 0x8a2be2},
    {"brown", 0xa52a2a},
    {"burlywood", 0xdeb887},
    {"cadetblue", 0x5f9ea0},
    {"chartreuse", 0x7fff00},
    {"chocolate", 0xd2691e},
    {"coral", 0xff7f50},
    {"cornflowerblue", 0x6495ed},
    {"cornsilk", 0xfff8dc},
    {"crimson", 0xdc143c},
    {"cyan", 0x00ffff},
    {"darkblue", 0x00008b},
    {"darkcyan", 0x008b8b},
    {"darkgoldenrod", 0xb8860b},
    {"darkgray", 0xa9a9a9},
    {"darkgreen", 0x006400},
    {"darkgrey", 0xa9a9a9},
    {"darkkhaki", 0xbdb76b},
    {"darkmagenta", 0x8b008b},
    {"darkolivegreen", 0x556b2f},
    {"darkorange", 0xff8c00},
    {"darkorchid", 0x9932cc},
    {"darkred", 0x8b0000},
    {"darksalmon", 0xe9967a},
    {"darkseagreen", 0x8fbc8f},
    {"darkslateblue", 0x483d8b},
    {"darkslategray", 0x2f4f4f},
    {"darkslategrey", 0x2f4f4f},
    {"darkturquoise", 0x00ced1},
    {"darkviolet", 0x9400d3},
    {"deeppink", 0xff1493},
    {"deepskyblue", 0x00bfff},
    {"dimgray", 0x696969},
    {"dimgrey", 0x696969},
    {"dodgerblue", 0x1e90ff},
    {"firebrick", 0xb22222},
    {"floralwhite", 0xfffaf0},
    {"forestgreen", 0x228b22},
    {"fuchsia", 0xff00ff},
    {"gainsboro", 0xdcdcdc},
    {"ghostwhite", 0xf8f8ff},
    {"gold", 0xffd700},
    {"goldenrod", 0xdaa520},
    {"gray", 0x808080},
    {"green", 0x008000},
    {"greenyellow", 0xadff2f},
    {"grey", 0x808080},
    {"honeydew", 0xf0fff0},
    {"hotpink", 0xff69b4},
    {"indianred", 0xcd5c5c},
    {"indigo", 0x4b0082},
    {"ivory", 0xfffff0},
    {"khaki", 0xf0e68c},
    {"lavender", 0xe6e6fa},
    {"lavenderblush", 0xfff0f5},
    {"lawngreen", 0x7cfc00},
    {"lemonchiffon", 0xfffacd},
    {"lightblue", 0xadd8e6},
    {"lightcoral", 0xf08080},
    {"lightcyan", 0xe0ffff},
    {"lightgoldenrodyellow", 0xfafad2},
    {"lightgray", 0xd3d3d3},
    {"lightgreen", 0x90ee90},
    {"lightgrey", 0xd3d3d3},
    {"lightpink", 0xffb6c1},
    {"lightsalmon", 0xffa07a},
    {"lightseagreen", 0x20b2aa},
    {"lightskyblue", 0x87cefa},
    {"lightslategray", 0x778899},
    {"lightslategrey", 0x778899},
    {"lightsteelblue", 0xb0c4de},
    {"lightyellow", 0xffffe0},
    {"lime", 0x00ff00},
    {"limegreen", 0x32cd32},
    {"linen", 0xfaf0e6},
    {"magenta", 0xff00ff},
    {"maroon", 0x800000},
    {"mediumaquamarine", 0x66cdaa},
    {"mediumblue", 0x0000cd},
    {"mediumorchid", 0xba55d3},
    {"mediumpurple", 0x9370db},
    {"mediumseagreen", 0x3cb371},
    {"mediumslateblue", 0x7b68ee},
    {"mediumspringgreen", 0x00fa9a},
    {"mediumturquoise", 0x48d1cc},
    {"mediumvioletred", 0xc71585},
    {"midnightblue", 0x191970},
    {"mintcream", 0xf5fffa},
    {"mistyrose", 0xffe4e1},
    {"moccasin", 0xffe4b5},
    {"navajowhite", 0xffdead},
    {"navy", 0x000080},
    {"oldlace", 0xfdf5e6},
    {"olive", 0x808000},
    {"olivedrab", 0x6b8e23},
    {"orange", 0xffa500},
    {"orangered", 0xff4500},
    {"orchid", 0xda70d6},
    {"palegoldenrod", 0xeee8aa},
    {"palegreen", 0x98fb98},
    {"paleturquoise", 0xafeeee},
    {"palevioletred", 0xdb7093},
    {"papayawhip", 0xffefd5},
    {"peachpuff", 0xffdab9},
    {"peru", 0xcd853f},
    {"pink", 0xffc0cb},
    {"plum", 0xdda0dd},
    {"powderblue", 0xb0e0e6},
    {"purple", 0x800080},
    {"rebeccapurple", 0x663399},
    {"red", 0xff0000},
    {"rosybrown", 0xbc8f8f},
    {"royalblue", 0x4169e1},
    {"saddlebrown", 0x8b4513},
    {"salmon", 0xfa8072},
    {"sandybrown", 0xf4a460},
    {"seagreen", 0x2e8b57},
    {"seashell", 0xfff5ee},
    {"sienna", 0xa0522d},
    {"silver", 0xc0c0c0},
    {"skyblue", 0x87ceeb},
    {"slateblue", 0x6a5acd},
    {"slategray", 0x708090},
    {"slategrey", 0x708090},
    {"snow", 0xfffafa},
    {"springgreen", 0x00ff7f},
    {"steelblue", 0x4682b4},
    {"tan", 0xd2b48c},
    {"teal", 0x008080},
    {"thistle", 0xd8bfd8},
    {"tomato", 0xff6347},
    {"turquoise", 0x40e0d0},
    {"violet", 0xee82ee},
    {"wheat", 0xf5deb3},
    {"white", 0xffffff},
    {"whitesmoke", 0xf5f5f5},
    {"yellow", 0xffff00},
    {"yellowgreen", 0x9acd32},
};

std::optional<glm::vec4> parse_color(const std::string& text) {
    std::string t = ascii_lower(text);
    if (t == "transparent") return glm::vec4(0.0f);
    for (const NamedColour& n : kCssColours)
        if (t == n.name)
            return glm::vec4(float(n.rgb >> 16) / 255.0f, float((n.rgb >> 8) & 255) / 255.0f,
                             float(n.rgb & 255) / 255.0f, 1.0f);
    if (!t.empty() && t[0] == '#') t.erase(0, 1); // "#rrggbb" or "rrggbb", with alpha "aa" after
    if (t.size() != 6 && t.size() != 8) return std::nullopt;
    float c[4] = {0, 0, 0, 1};
    for (size_t k = 0; k * 2 < t.size(); ++k) {
        unsigned v = 0;
        auto r = std::from_chars(t.data() + k * 2, t.data() + 2 + k * 2, v, 16);
        if (r.ec != std::errc() || r.ptr != t.data() + 2 + k * 2) return std::nullopt;
        c[k] = float(v) / 255.0f;
    }
    return glm::vec4(c[0], c[1], c[2], c[3]);
}

} // namespace canopy::cli

namespace canopy::cli {

bool parse_numbers(const std::string& text, int n, float* out) {
    int count = 0;
    size_t start = 0;
    while (start <= text.size()) {
        size_t end = text.find(',', start);
        if (end == std::string::npos) end = text.size();
        size_t b = start, e = end;
        while (b < e && text[b] == ' ') ++b;
        while (e > b && text[e - 1] == ' ') --e;
        const ParsedFloat f = parse_float(std::string_view(text).substr(b, e - b));
        if (f.status != NumberStatus::Ok || count == n) return false;
        out[count++] = f.value;
        start = end + 1;
    }
    return count == n;
}

CLI::Validator number_list(int n) {
    return CLI::Validator(
        [n](std::string& text) -> std::string {
            std::vector<float> v(size_t(std::max(n, 0)));
            if (parse_numbers(text, n, v.data())) return {};
            return "expected " + std::to_string(n) + " comma-separated numbers, got '" + quote_input(text) +
                   "'";
        },
        std::to_string(n) + " NUMBERS");
}

CLI::Validator size_check(int max_side) {
    return CLI::Validator(
        [max_side](std::string& text) -> std::string {
            if (parse_size(text, max_side)) return {};
            return "expected WxH with each side 1 to " + std::to_string(max_side) + ", got '" +
                   quote_input(text) + "'";
        },
        "WxH");
}

std::string finite_problem(const std::string& text) {
    const ParsedFloat f = parse_float(text);
    if (f.status == NumberStatus::Ok) return {};
    return "'" + quote_input(text) + "' " + number_status_text(f.status);
}

CLI::Validator positive_number() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (std::string why = finite_problem(text); !why.empty()) return why;
            if (parse_float(text).value > 0.0f) return {};
            return "expected a positive number, got '" + quote_input(text) + "'";
        },
        "");
}

CLI::Validator non_empty_path() {
    return CLI::Validator(
        [](std::string& text) -> std::string { return text.empty() ? "the file name is empty" : ""; }, "");
}

CLI::Validator finite_number() {
    return CLI::Validator([](std::string& text) { return finite_problem(text); }, "");
}

void require_finite_numbers(CLI::App& app) {
    for (CLI::Option* o : app.get_options()) {
        const std::string t = o->get_type_name();
        if (t.rfind("FLOAT", 0) == 0) o->check(finite_number());
    }
    for (CLI::App* sub : app.get_subcommands({})) require_finite_numbers(*sub);
}

namespace {

// Edit distance with adjacent transpositions ("stlye" is 1 from "style").
size_t edit_distance(const std::string& a, const std::string& b) {
    const size_t n = a.size(), m = b.size();
    std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1, 0));
    for (size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (size_t i = 1; i <= n; ++i)
        for (size_t j = 1; j <= m; ++j) {
            const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

// The closest of `names` to `word`, when close enough to be a slip (at most
// 2 edits, and fewer than a third of the word); "" otherwise.
std::string closest(const std::string& word, const std::vector<std::string>& names) {
    std::string best;
    size_t best_d = SIZE_MAX;
    for (const std::string& n : names) {
        const size_t d = edit_distance(word, n);
        if (d < best_d) {
            best_d = d;
            best = n;
        }
    }
    if (best_d == 0 || best_d > 2 || best_d * 3 > std::max<size_t>(word.size(), 3)) return {};
    return best;
}

} // namespace

std::string did_you_mean(CLI::App& app, int argc, const char* const* argv) {
    CLI::App* sub = nullptr;
    for (CLI::App* s : app.get_subcommands({}))
        if (s->parsed()) sub = s;
    if (!sub) {
        std::vector<std::string> names;
        for (CLI::App* s : app.get_subcommands({})) names.push_back(s->get_name());
        for (int i = 1; i < argc; ++i)
            if (argv[i][0] != '-') {
                const std::string c = closest(argv[i], names);
                return c.empty() ? std::string() : "'" + c + "'";
            }
        return {};
    }
    std::vector<std::string> longs;
    for (const CLI::App* a : {static_cast<const CLI::App*>(sub), static_cast<const CLI::App*>(&app)})
        for (const CLI::Option* o : a->get_options())
            for (const std::string& l : o->get_lnames()) longs.push_back("--" + l);
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0 || arg == "--") continue;
        arg = arg.substr(0, arg.find('='));
        if (std::find(longs.begin(), longs.end(), arg) != longs.end()) continue;
        const std::string c = closest(arg, longs);
        if (!c.empty()) return c;
    }
    return {};
}

std::string usage_error_line(const CLI::ParseError& e, int argc, const char* const* argv,
                             const std::string& hint) {
    std::string what = e.what();
    for (char& c : what)
        if (c == '\n') c = ' ';
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i], value = arg.substr(arg.find('=') + 1);
        for (const std::string& raw : {arg, value}) {
            const std::string quoted = quote_input(raw, 60);
            if (raw.empty() || quoted == raw) continue;
            for (size_t at = what.find(raw); at != std::string::npos; at = what.find(raw, at + quoted.size()))
                what.replace(at, raw.size(), quoted);
        }
    }
    return "canopy: " + what + (hint.empty() ? "" : "; did you mean " + hint + "?") + " (see --help)";
}

CLI::Validator color_check() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (parse_color(text)) return {};
            return "expected #rrggbb, rrggbb, #rrggbbaa, a CSS colour name or 'transparent', got '" +
                   quote_input(text) + "'";
        },
        "COLOR");
}

} // namespace canopy::cli
