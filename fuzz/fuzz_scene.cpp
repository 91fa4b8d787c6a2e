// Fuzz target: scene files (io/scene_toml) and the style tables in them
// (io/style_blobs_toml, io/style_regions_toml), all on the same bytes.
//
// The scene reader must flatten any TOML into values or refuse it with a
// located error; every value it keeps must name a line inside the file.
// The style readers then take the [blobs] and [regions] tables as a
// --regions-file would give them, and their results go through the styles'
// own range checks.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <toml++/toml.h>

#include "io/scene_toml.hpp"
#include "io/style_blobs_toml.hpp"
#include "io/style_regions_toml.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/regions/render_regions.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace canopy;
    std::string_view text(reinterpret_cast<const char*>(data), size);
    auto scene = io::parse_scene(text, "fuzz.toml");
    if (scene) {
        size_t lines = 1;
        for (char c : text) lines += c == '\n';
        for (const auto& v : scene->values) {
            if (v.line < 1 || size_t(v.line) > lines || (v.items.empty() && v.type != io::SceneType::Array))
                std::abort();
            (void)v.name();
        }
    }
#if TOML_EXCEPTIONS
    toml::table root;
    try {
        root = toml::parse(text, std::string_view("fuzz.toml"));
    } catch (const toml::parse_error&) {
        return 0;
    }
#else
    toml::parse_result parsed = toml::parse(text, std::string_view("fuzz.toml"));
    if (!parsed) return 0;
    toml::table root = std::move(parsed).table();
#endif
    if (const toml::table* b = root["blobs"].as_table()) {
        npr::blobs::BlobOptions o;
        if (io::read_blob_options(*b, o)) (void)npr::blobs::validate_blob_options(o);
    }
    if (const toml::table* r = root["regions"].as_table()) {
        npr::regions::RegionOptions o;
        if (io::read_region_options(*r, o)) (void)npr::regions::validate_region_options(o);
    }
    return 0;
}
