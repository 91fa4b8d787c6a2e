#include "io/manifest.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include "core/hash.hpp"
#include "io/image_io.hpp"
#include "io/limits.hpp"
#include "npr/animate/frame_list.hpp"

namespace canopy::io {
namespace {

std::string quoted(const std::string& s) {
    std::ostringstream o;
    o << toml::value<std::string>(s);
    return o.str();
}

Error bad(const std::string& path, const std::string& m) {
    return make_error(ErrorKind::InvalidInput, m, path);
}

// Ascending frames as a compact farm list ("0-3,7").
std::string compact(const std::vector<int>& f) {
    std::string out;
    for (size_t i = 0; i < f.size();) {
        size_t j = i;
        while (j + 1 < f.size() && f[j + 1] == f[j] + 1) ++j;
        if (!out.empty()) out += ',';
        out += std::to_string(f[i]);
        if (j > i) {
            out += '-';
            out += std::to_string(f[j]);
        }
        i = j + 1;
    }
    return out;
}

} // namespace

uint64_t pixel_hash(const raster::ImageRGBA8& im) {
    uint8_t dims[8];
    for (int k = 0; k < 4; ++k) {
        dims[k] = uint8_t(uint32_t(im.width) >> (8 * k));
        dims[4 + k] = uint8_t(uint32_t(im.height) >> (8 * k));
    }
    return fnv1a64(im.pixels.data(), im.pixels.size(), fnv1a64(dims, 8));
}

std::string manifest_text(const Manifest& m) {
    std::ostringstream o;
    o << "# canopy animate: one shard's frames (check a set with `canopy check-manifests`)\n";
    o << "shot = " << quoted(m.shot) << "\n";
    o << "frame_count = " << m.frame_count << "\n";
    o << "frames = " << quoted(m.frames) << "\n";
    o << "shard = " << m.shard << "\n";
    o << "shards = " << m.shards << "\n";
    o << "pattern = " << quoted(m.pattern) << "\n";
    for (const ManifestFrame& f : m.rendered) {
        char secs[32];
        std::snprintf(secs, sizeof secs, "%.6f", f.seconds);
        o << "\n[[frame]]\nframe = " << f.frame << "\nfile = " << quoted(f.file) << "\npixels = \""
          << hex64(f.pixels) << "\"\nseconds = " << secs << "\n";
        if (f.skipped) o << "skipped = true\n";
    }
    return o.str();
}

Result<Manifest> parse_manifest(const std::string& text, const std::string& path) {
    if (text.size() > limits::kMaxManifestBytes) return bad(path, "manifest too large");
    toml::table root;
#if TOML_EXCEPTIONS
    try {
        root = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        return make_error(ErrorKind::InvalidInput, std::string(e.description()), path,
                          int(e.source().begin.line));
    }
#else
    toml::parse_result r = toml::parse(text, path);
    if (!r)
        return make_error(ErrorKind::InvalidInput, std::string(r.error().description()), path,
                          int(r.error().source().begin.line));
    root = std::move(r).table();
#endif
    Manifest m;
    auto str = [&](const char* k, std::string& out) -> Status {
        auto v = root[k].value<std::string>();
        if (!v) return bad(path, std::string("manifest: '") + k + "' missing or not a string");
        out = *v;
        return {};
    };
    auto num = [&](const char* k, int& out) -> Status {
        auto v = root[k].value<int64_t>();
        if (!v || *v < 0 || *v > 1000000000)
            return bad(path, std::string("manifest: '") + k + "' missing or not a count");
        out = int(*v);
        return {};
    };
    for (Status s : {str("shot", m.shot), str("frames", m.frames), str("pattern", m.pattern),
                     num("frame_count", m.frame_count), num("shard", m.shard), num("shards", m.shards)})
        if (!s) return s.error();
    if (const toml::array* frames = root["frame"].as_array()) {
        for (const toml::node& n : *frames) {
            const toml::table* t = n.as_table();
            const int line = int(n.source().begin.line);
            auto fr = t ? (*t)["frame"].value<int64_t>() : std::nullopt;
            auto file = t ? (*t)["file"].value<std::string>() : std::nullopt;
            auto px = t ? (*t)["pixels"].value<std::string>() : std::nullopt;
            auto sec = t ? (*t)["seconds"].value<double>() : std::nullopt;
            if (!fr || !file || !px || !sec || px->size() != 16 || *fr < 0 || *fr > 1000000000)
                return make_error(ErrorKind::InvalidInput,
                                  "manifest: a [[frame]] needs frame, file, pixels (16 hex digits), seconds",
                                  path, line);
            ManifestFrame f;
            f.frame = int(*fr);
            f.file = *file;
            f.seconds = *sec;
            f.skipped = t->contains("skipped") && (*t)["skipped"].value_or(false);
            try {
                size_t used = 0;
                f.pixels = std::stoull(*px, &used, 16);
                if (used != 16) throw 0;
            } catch (...) {
                return make_error(ErrorKind::InvalidInput, "manifest: pixels: expected 16 hex digits", path,
                                  line);
            }
            m.rendered.push_back(std::move(f));
        }
    }
    return m;
}

Result<Manifest> read_manifest(const std::string& path) {
    auto text = read_file(path, limits::kMaxManifestBytes);
    if (!text) return text.error();
    return parse_manifest(*text, path);
}

ManifestCheck check_manifests(const std::vector<Manifest>& ms, bool verify_files) {
    ManifestCheck c;
    if (ms.empty()) {
        c.problems.push_back("no manifests");
        return c;
    }
    const Manifest& first = ms.front();
    auto expected = npr::animate::parse_frame_list(first.frames, std::max(first.frame_count, 1));
    if (!expected) {
        c.problems.push_back("the frame list '" + first.frames + "': " + expected.error().message);
        return c;
    }
    c.frames_expected = int(expected->size());
    std::map<int, int> seen;
    std::map<int, const ManifestFrame*> entry;
    std::vector<int> shard_seen(size_t(std::max(first.shards, 1)), 0);
    for (const Manifest& m : ms) {
        if (m.shot != first.shot || m.frames != first.frames || m.frame_count != first.frame_count ||
            m.shards != first.shards) {
            c.problems.push_back("shard " + std::to_string(m.shard) +
                                 " is of another shot or frame list (shot " + m.shot + ", frames '" +
                                 m.frames + "', " + std::to_string(m.shards) + " shards) than shard " +
                                 std::to_string(first.shard));
            continue;
        }
        if (m.shard >= 0 && m.shard < int(shard_seen.size())) ++shard_seen[size_t(m.shard)];
        for (const ManifestFrame& f : m.rendered) {
            ++seen[f.frame];
            entry[f.frame] = &f;
        }
    }
    std::vector<int> missing, twice, extra, dup_shards, missing_shards;
    for (size_t s = 0; s < shard_seen.size(); ++s) {
        if (shard_seen[s] == 0) missing_shards.push_back(int(s));
        if (shard_seen[s] > 1) dup_shards.push_back(int(s));
    }
    for (int f : *expected) {
        auto it = seen.find(f);
        if (it == seen.end())
            missing.push_back(f);
        else if (it->second > 1)
            twice.push_back(f);
    }
    for (const auto& [f, n] : seen)
        if (!std::binary_search(expected->begin(), expected->end(), f)) extra.push_back(f);
    if (!missing_shards.empty()) c.problems.push_back("missing shards " + compact(missing_shards));
    if (!dup_shards.empty()) c.problems.push_back("shards given twice " + compact(dup_shards));
    if (!missing.empty()) c.problems.push_back("missing frames " + compact(missing));
    if (!twice.empty()) c.problems.push_back("frames in more than one manifest " + compact(twice));
    if (!extra.empty()) c.problems.push_back("frames outside the list " + compact(extra));
    for (int f : *expected) {
        auto it = entry.find(f);
        if (it == entry.end()) continue;
        ++c.frames_found;
        if (!verify_files) continue;
        auto img = read_image(it->second->file);
        if (!img)
            c.problems.push_back("frame " + std::to_string(f) + ": " + img.error().to_string());
        else if (pixel_hash(*img) != it->second->pixels)
            c.problems.push_back("frame " + std::to_string(f) + ": " + it->second->file +
                                 " does not match its pixel hash");
    }
    c.complete = c.problems.empty();
    return c;
}

} // namespace canopy::io
