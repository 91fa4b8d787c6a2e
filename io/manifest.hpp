// io/manifest: what one shard of `canopy animate` rendered, as a small TOML
// file beside its frames, and the check that a set of them covers a shot.
//
// A manifest names the shot (a hash of the settings that decide the
// pixels), the run's whole frame list, the shard and every frame it wrote:
// frame number, file, pixel hash (FNV-1a 64 of width, height and the RGBA
// bytes, so it does not depend on PNG compression) and seconds. It is
// rewritten atomically after each frame, so a killed shard leaves a true
// manifest of what it finished. Limits: io/limits.hpp kMaxManifestBytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "raster/image.hpp"

namespace canopy::io {

struct ManifestFrame {
    int frame = 0;
    std::string file;
    uint64_t pixels = 0; // pixel_hash
    double seconds = 0.0;
    bool skipped = false; // already there (--skip-existing): hashed, not rendered
};

struct Manifest {
    std::string shot; // hex hash of the settings
    int frame_count = 0;
    std::string frames; // the run's frame list, before sharding (farm syntax)
    int shard = 0, shards = 1;
    std::string pattern;
    std::vector<ManifestFrame> rendered;
};

uint64_t pixel_hash(const raster::ImageRGBA8& image);

std::string manifest_text(const Manifest& m);
Result<Manifest> parse_manifest(const std::string& text, const std::string& path);
Result<Manifest> read_manifest(const std::string& path);

struct ManifestCheck {
    bool complete = false;
    int frames_expected = 0, frames_found = 0;
    std::vector<std::string> problems; // one line each, e.g. "missing frames 4-7,12"
};

// Checks that `manifests` are of one shot and one frame list and that
// together they hold every frame of it exactly once. With `verify_files`,
// each frame's file is read and its pixels hashed against the manifest.
ManifestCheck check_manifests(const std::vector<Manifest>& manifests, bool verify_files);

} // namespace canopy::io
