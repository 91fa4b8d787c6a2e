#include "cli/gallery_wind.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "gallery/landscape.hpp"
#include "io/apng.hpp"
#include "io/files.hpp"
#include "io/image_io.hpp"
#include "raster/image.hpp"

namespace canopy::cli {
namespace {

constexpr int kFrames = 72; // 3 s at 24 fps: a few gusts
constexpr int kSize = 256;
constexpr int kPaintingW = 336, kPaintingH = 256;

double json_number(const std::string& json, const std::string& key, size_t from = 0) {
    const size_t at = json.find("\"" + key + "\"", from);
    if (at == std::string::npos) return 0.0;
    return std::strtod(json.c_str() + json.find(':', at) + 1, nullptr);
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// `canopy animate ARGS` in-process.
Status animate(const std::string& args) {
    std::vector<std::string> words{"canopy", "animate"};
    std::istringstream ss(args);
    for (std::string w; ss >> w;) words.push_back(w);
    std::vector<const char*> argv;
    for (const auto& w : words) argv.push_back(w.c_str());
    CLI::App app{"canopy", "canopy"};
    app.require_subcommand(1);
    Runner run = add_animate(app);
    try {
        app.parse(int(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        return make_error(ErrorKind::Internal, std::string("gallery: bad animate arguments: ") + e.what());
    }
    if (int code = run(); code != 0)
        return make_error(ErrorKind::Internal,
                          "gallery: canopy animate " + args + " exited " + std::to_string(code));
    return {};
}

struct Spec {
    const char* name;
    const char* title;
    std::string flags; // the shot, without output, report and threads
    bool regions;
};

} // namespace

Result<std::vector<GalleryWindMovie>> write_gallery_wind(const std::string& dir, int threads) {
    if (Status s = io::write_png(dir + "/landscape.png",
                                 gallery::paint_landscape(kPaintingW, kPaintingH, gallery::Landscape::Day));
        !s)
        return s.error();
    const std::string common = "--size " + std::to_string(kSize) + "x" + std::to_string(kSize) +
                               " --frame-count " + std::to_string(kFrames) + " --azimuth 20 --azimuth-to 20";
    const std::string painted =
        " --style regions --regions-preset paper --painting landscape.png --tree-y 0.5 --wind-strength 1";
    const Spec specs[] = {
        {"regions_wind_rest", "Fig. 1's tree over a painting, in a moderate wind: SLFs on the rest pose",
         common + painted + " --wind-slf-pose rest", true},
        {"regions_wind_current", "The same, SLFs on each frame's own pose",
         common + painted + " --wind-slf-pose current", true},
        {"blobs_wind_bush", "The bush in the blob style, in a fresh wind (keyframes every 8)",
         "--preset bush --style blobs --wind-strength 1.5 " + common, false},
    };
    std::vector<GalleryWindMovie> out;
    const std::filesystem::path work = std::filesystem::path(dir) / ".wind-frames";
    for (const Spec& sp : specs) {
        std::error_code ec;
        std::filesystem::remove_all(work, ec);
        // The painting is named relative to the gallery folder in the caption.
        std::string flags = sp.flags;
        if (const size_t at = flags.find("landscape.png"); at != std::string::npos)
            flags.replace(at, 13, dir + "/landscape.png");
        const std::string report = (work / "report.json").string();
        const auto t0 = std::chrono::steady_clock::now();
        if (Status s = animate(flags + " --quiet --threads " + std::to_string(threads) + " --report " +
                               report + " -o " + (work / "f_%03d.png").string());
            !s)
            return s.error();
        GalleryWindMovie m;
        m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        m.file = std::string(sp.name) + ".png";
        m.title = sp.title;
        m.command = "canopy animate " + sp.flags;
        m.frames = kFrames;
        io::ApngEncoder enc({1, 24, 0});
        for (int f = 0; f < kFrames; ++f) {
            char name[32];
            std::snprintf(name, sizeof name, "f_%03d.png", f);
            auto img = io::read_image((work / name).string());
            if (!img) return img.error();
            if (Status s = enc.add(*img); !s) return s.error();
        }
        auto bytes = enc.finish();
        if (!bytes) return bytes.error();
        if (Status s = io::write_file_atomic(dir + "/" + m.file, *bytes); !s) return s.error();
        auto json = io::read_file(report, size_t(64) << 20);
        if (!json) return json.error();
        const std::string& j = *json;
        if (sp.regions) {
            const size_t rs = j.find("\"region_stability\"");
            m.figures = {
                {"leaves changing layer per frame",
                 fmt("%.3f %%", 100.0 * json_number(j, "leaves_changing_layer", rs)) + " (worst pair " +
                     fmt("%.3f %%", 100.0 * json_number(j, "leaves_changing_layer_max", rs)) + ")"},
                {"foliage pixels changing colour per frame",
                 fmt("%.3f %%", 100.0 * json_number(j, "foliage_pixels_changing_colour", rs)) +
                     " (worst pair " +
                     fmt("%.3f %%", 100.0 * json_number(j, "foliage_pixels_changing_colour_max", rs)) + ")"},
            };
        } else {
            m.figures = {
                {"outline jitter",
                 fmt("%.4f px/frame&sup2;", json_number(j, "outline_jitter_px_per_frame2"))},
                {"popping", fmt("%.2f px/frame", json_number(j, "popping_px_per_frame"))},
                {"owner change", fmt("%.1f px/frame", json_number(j, "owner_change_px_per_frame"))},
            };
        }
        out.push_back(std::move(m));
    }
    std::error_code ec;
    std::filesystem::remove_all(work, ec);
    return out;
}

} // namespace canopy::cli
