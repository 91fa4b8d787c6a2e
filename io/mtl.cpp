// io/mtl: implementation (see mtl.hpp).
#include "io/mtl.hpp"

#include "core/number.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "core/text.hpp"
#include "io/limits.hpp"
#include "raster/dmath.hpp"

namespace canopy::io {

namespace text {

LineReader::LineReader(std::string_view text, const std::string& file_name) : text_(text), file_(file_name) {
    if (text_.size() >= 3 && uint8_t(text_[0]) == 0xEF && uint8_t(text_[1]) == 0xBB &&
        uint8_t(text_[2]) == 0xBF)
        pos_ = 3;
}

namespace {

// Removes a comment: "#" at the start or after white space.
std::string_view strip_comment(std::string_view s) {
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '#' && (i == 0 || is_space(s[i - 1]))) return s.substr(0, i);
    }
    return s;
}

} // namespace

bool LineReader::next(std::string_view* line) {
    if (failed_) return false;
    joined_.clear();
    bool joining = false;
    while (pos_ < text_.size()) {
        size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) end = text_.size();
        std::string_view phys = text_.substr(pos_, end - pos_);
        pos_ = end < text_.size() ? end + 1 : end;
        ++physical_;
        if (!joining) start_line_ = physical_;
        while (!phys.empty() && phys.back() == '\r') phys.remove_suffix(1);
        if (phys.size() > limits::kMaxLineBytes || joined_.size() + phys.size() > limits::kMaxLineBytes) {
            failed_ = true;
            error_ = make_error(ErrorKind::LimitExceeded,
                                "line longer than " + std::to_string(limits::kMaxLineBytes) + " bytes", file_,
                                start_line_);
            return false;
        }
        bool cont = !phys.empty() && phys.back() == '\\';
        if (cont) phys.remove_suffix(1);
        if (!cont && !joining) {
            *line = trim(strip_comment(phys));
            if (line->empty()) continue;
            return true;
        }
        joined_.append(phys);
        joined_.push_back(' ');
        joining = cont;
        if (!cont) {
            *line = trim(strip_comment(joined_));
            if (line->empty()) {
                joined_.clear();
                continue;
            }
            return true;
        }
    }
    if (joining) { // a "\" on the last line: take what was joined
        *line = trim(strip_comment(joined_));
        return !line->empty();
    }
    return false;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

std::string_view next_token(std::string_view* s) {
    size_t i = 0;
    while (i < s->size() && is_space((*s)[i])) ++i;
    size_t j = i;
    while (j < s->size() && !is_space((*s)[j])) ++j;
    std::string_view tok = s->substr(i, j - i);
    s->remove_prefix(j);
    return tok;
}

bool parse_float(std::string_view token, float* out) {
    const ParsedFloat f = canopy::parse_float(token);
    if (f.status != NumberStatus::Ok) return false;
    *out = f.value;
    return true;
}

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        char x = a[i], y = b[i];
        if (x >= 'A' && x <= 'Z') x = char(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = char(y - 'A' + 'a');
        if (x != y) return false;
    }
    return true;
}

Status check_text_kind(std::string_view src, const std::string& file_name, const char* kind,
                       bool (*is_keyword)(std::string_view)) {
    int line = 1;
    for (size_t i = 0; i < src.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(src[i]);
        if (c == '\n') ++line;
        if (c >= 0x20 || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r') continue;
        static const char kHex[] = "0123456789abcdef";
        return make_error(ErrorKind::InvalidInput,
                          c == 0 ? std::string("NUL byte in a text line (binary file?)")
                                 : std::string("control byte 0x") + kHex[c >> 4] + kHex[c & 15] +
                                       " in a text line (binary file?)",
                          file_name, line);
    }
    LineReader reader(src, file_name);
    std::string_view first;
    if (!reader.next(&first)) return {}; // empty, or an error the parser reports
    std::string_view rest = first;
    if (is_keyword(next_token(&rest))) return {};
    const std::string k(kind);
    return make_error(ErrorKind::InvalidInput,
                      "not an " + k + " file: its first statement is not one " + k + " has", file_name,
                      reader.line_number());
}

} // namespace text

namespace {

using text::iequals;
using text::next_token;
using text::parse_float;
using text::trim;

// Texture statement: options ("-o 1 2 3", "-clamp on", ...) then the path,
// which may contain spaces. Returns the path; empty if none. The options
// that would change the picture and that Canopy does not apply (a uv offset,
// scale or turbulence other than the identity, "-clamp on", "-mm", "-cc on",
// "-type", "-imfchan") are appended to `ignored` as written, so the caller
// can say so; the others (blending, boost, resolution, bump, colour space)
// change nothing here.
std::string texture_path(std::string_view rest, std::string& ignored, int& ignored_count) {
    auto note = [&](std::string_view written) {
        if (!ignored.empty()) ignored += ' ';
        ignored += std::string(trim(written));
        ++ignored_count;
    };
    for (;;) {
        std::string_view probe = rest;
        std::string_view tok = next_token(&probe);
        if (tok.size() < 2 || tok[0] != '-') break;
        const char* start = tok.data();
        // Options with up to three numbers.
        if (tok == "-o" || tok == "-s" || tok == "-t") {
            const float identity = tok == "-s" ? 1.0f : 0.0f;
            bool changes = false;
            rest = probe;
            for (int i = 0; i < 3; ++i) {
                std::string_view p2 = rest;
                float v;
                if (!parse_float(next_token(&p2), &v)) break;
                changes = changes || v != identity;
                rest = p2;
            }
            if (changes) note(std::string_view(start, size_t(rest.data() - start)));
            continue;
        }
        if (tok == "-mm") { // base gain
            next_token(&probe);
            next_token(&probe);
            rest = probe;
            note(std::string_view(start, size_t(rest.data() - start)));
            continue;
        }
        if (tok == "-blendu" || tok == "-blendv" || tok == "-boost" || tok == "-texres" || tok == "-clamp" ||
            tok == "-bm" || tok == "-imfchan" || tok == "-type" || tok == "-colorspace" || tok == "-cc") {
            const std::string_view value = next_token(&probe);
            rest = probe;
            if (((tok == "-clamp" || tok == "-cc") && iequals(value, "on")) || tok == "-type" ||
                tok == "-imfchan")
                note(std::string_view(start, size_t(rest.data() - start)));
            continue;
        }
        break; // an unknown "-x": take it as the start of the path
    }
    return std::string(trim(rest));
}

// Reads 1 or 3 numbers ("Kd 0.5" means grey). false on a malformed number.
bool parse_color(std::string_view rest, glm::vec3* out) {
    float v[3];
    int n = 0;
    for (std::string_view tok = next_token(&rest); !tok.empty(); tok = next_token(&rest)) {
        if (n == 3 || !parse_float(tok, &v[n])) return false;
        ++n;
    }
    if (n == 1)
        *out = glm::vec3(v[0]);
    else if (n == 3)
        *out = glm::vec3(v[0], v[1], v[2]);
    else
        return false;
    return true;
}

bool parse_one(std::string_view rest, float* out) {
    std::string_view tok = next_token(&rest);
    if (!parse_float(tok, out)) return false;
    return next_token(&rest).empty();
}

// The statements Canopy reads.
bool used_keyword(std::string_view key) {
    return iequals(key, "Kd") || iequals(key, "Ks") || iequals(key, "Ns") || iequals(key, "d") ||
           iequals(key, "Tr") || iequals(key, "map_Kd") || iequals(key, "map_d");
}

// Valid MTL (and its common PBR extensions) that Canopy does not use.
bool ignored_keyword(std::string_view key) {
    static constexpr const char* kIgnored[] = {
        "Ka",       "Ke",     "Ni",        "illum",  "Tf",     "sharpness", "map_Ka",  "map_Ks", "map_Ns",
        "map_bump", "bump",   "disp",      "decal",  "refl",   "norm",      "map_Ke",  "Pr",     "Pm",
        "Ps",       "Pc",     "Pcr",       "aniso",  "anisor", "map_Pr",    "map_Pm",  "map_Ps", "map_Pc",
        "map_Pcr",  "map_Pa", "map_aniso", "map_Tr", "Tc",     "map_Disp",  "map_Norm"};
    for (const char* k : kIgnored)
        if (iequals(key, k)) return true;
    return false;
}

bool mtl_keyword(std::string_view key) {
    return iequals(key, "newmtl") || used_keyword(key) || ignored_keyword(key);
}

} // namespace

const char* kd_space_name(KdSpace space) {
    return space == KdSpace::Linear ? "linear" : "display";
}

KdSpace detect_kd_space(std::string_view text) {
    if (text.size() >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB &&
        (unsigned char)text[2] == 0xBF)
        text.remove_prefix(3);
    const std::string_view first = text.substr(0, std::min(text.find('\n'), size_t(200)));
    const bool blender =
        first.substr(0, 9) == "# Blender" && first.find("MTL File") != std::string_view::npos;
    // Assimp's OBJ exporter writes the colours its importers hold, and those
    // are linear for the formats people convert from (glTF's base colour is
    // linear by its specification; FBX and COLLADA from Blender alike).
    const bool assimp = first.substr(0, 46) == "# File produced by Open Asset Import Library (";
    return blender || assimp ? KdSpace::Linear : KdSpace::Display;
}

glm::vec3 display_diffuse(glm::vec3 kd, KdSpace space) {
    if (space == KdSpace::Display) return kd;
    auto encode = [](float c) {
        const double x = c > 0.0f ? double(c) : 0.0;
        return float(x <= 0.0031308 ? 12.92 * x : 1.055 * dmath::pow(x, 1.0 / 2.4) - 0.055);
    };
    return {encode(kd.r), encode(kd.g), encode(kd.b)};
}

Result<MtlLibrary> parse_mtl(std::string_view src, const std::string& file_name) {
    if (src.size() > limits::kMaxMtlBytes)
        return make_error(ErrorKind::LimitExceeded,
                          "material library larger than " + std::to_string(limits::kMaxMtlBytes) + " bytes",
                          file_name);
    if (Status st = text::check_text_kind(src, file_name, "MTL", mtl_keyword); !st) return st.error();
    MtlLibrary lib;
    const KdSpace space = detect_kd_space(src);
    text::LineReader reader(src, file_name);
    std::string_view line;
    MtlMaterial* cur = nullptr;
    bool skipping_repeat = false;
    std::set<std::string> names, warned;
    auto warn = [&](std::string msg, int line_no) {
        if (lib.warnings.size() < limits::kMaxWarnings)
            lib.warnings.push_back(make_error(ErrorKind::InvalidInput, std::move(msg), file_name, line_no));
    };
    while (reader.next(&line)) {
        const int ln = reader.line_number();
        std::string_view rest = line;
        std::string_view key = next_token(&rest);
        rest = trim(rest);
        auto bad = [&](const char* what) {
            return make_error(ErrorKind::InvalidInput,
                              std::string(key) + ": " + what + ", got '" + quote_input(rest) + "'", file_name,
                              ln);
        };
        if (iequals(key, "newmtl")) {
            std::string name(rest);
            skipping_repeat = names.count(name) != 0;
            if (skipping_repeat) {
                warn("material '" + quote_input(name) + "' defined again; the first definition is kept", ln);
                cur = nullptr;
                continue;
            }
            if (lib.materials.size() >= limits::kMaxMaterials)
                return make_error(ErrorKind::LimitExceeded,
                                  "more than " + std::to_string(limits::kMaxMaterials) + " materials",
                                  file_name, ln);
            names.insert(name);
            lib.materials.push_back(MtlMaterial{});
            cur = &lib.materials.back();
            cur->name = std::move(name);
            cur->file = file_name;
            cur->line = ln;
            cur->kd_space = space;
            continue;
        }
        if (!used_keyword(key)) {
            if (!ignored_keyword(key) && warned.insert(std::string(key)).second)
                warn("unknown statement '" + quote_input(key) + "' skipped", ln);
            continue;
        }
        if (skipping_repeat) continue;
        if (!cur) {
            warn(std::string(key) + " before any newmtl is ignored", ln);
            continue;
        }
        if (iequals(key, "Kd") || iequals(key, "Ks")) {
            glm::vec3 c;
            std::string_view probe = rest;
            std::string_view first = next_token(&probe);
            if (first == "spectral" || first == "xyz") {
                warn(std::string(key) + " " + std::string(first) + " is not supported; the default is kept",
                     ln);
                continue;
            }
            if (!parse_color(rest, &c)) return bad("expected 1 or 3 numbers");
            (iequals(key, "Kd") ? cur->diffuse : cur->specular) = c;
        } else if (iequals(key, "Ns")) {
            if (!parse_one(rest, &cur->shininess)) return bad("expected one number");
        } else if (iequals(key, "d") || iequals(key, "Tr")) {
            float v;
            std::string_view r2 = rest;
            if (next_token(&r2) == "-halo") rest = r2; // "d -halo 0.5": take the number
            if (!parse_one(rest, &v)) return bad("expected one number");
            cur->opacity = iequals(key, "d") ? v : 1.0f - v;
        } else if (iequals(key, "map_Kd") || iequals(key, "map_d")) {
            std::string ignored;
            int count = 0;
            const bool kd = iequals(key, "map_Kd");
            (kd ? cur->map_kd : cur->map_d) = texture_path(rest, ignored, count);
            (kd ? cur->map_kd_line : cur->map_d_line) = ln;
            if (count > 0)
                warn(std::string(key) + (count == 1 ? " option '" : " options '") + quote_input(ignored, 80) +
                         (count == 1 ? "' is" : "' are") + " not supported; the texture is drawn without " +
                         (count == 1 ? "it" : "them"),
                     ln);
        }
    }
    if (reader.failed()) return reader.error();
    return lib;
}

} // namespace canopy::io
