// cli/styles: the rendering styles `canopy render --style NAME` knows.
//
// A style registers its own flags on `canopy render` and `canopy animate`
// and turns them into the Scene's options for that style; the library draws
// from the Scene: the still (scene/render.hpp) and every frame of a shot
// (scene/animate.hpp). Each style lives in cli/style_<name>.cpp;
// cli/styles.cpp lists them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/status.hpp"
#include "io/image_io.hpp"
#include "plant/presets.hpp"
#include "plant/tree_model.hpp"
#include "raster/camera.hpp"
#include "raster/mesh.hpp"
#include "raster/thread_pool.hpp"
#include "raster/work_budget.hpp"
#include "scene/draw.hpp"
#include "scene/scene.hpp"

namespace canopy::cli {

// What a style draws from (scene/draw.hpp), and where `canopy render` and
// `canopy animate` put the result.
struct StyleContext : scene::DrawContext {
    std::string output;                                   // image to write (atomically)
    io::ImageFormat output_format = io::ImageFormat::Png; // by -o's extension or --format
    std::string passes_dir;                               // "" = no intermediate passes
};

// The passes a still asked for (--passes), as the library filled them.
struct StillPasses {
    npr::blobs::BlobPasses blobs;
    npr::regions::RegionPasses regions;
};

struct Style {
    std::string name;
    std::string help;
    scene::Style kind = scene::Style::Photo;
    std::function<void(CLI::App&)> add_options; // flags on `canopy render` and `canopy animate`
    // Puts the style's flags into the scene (scene.photo, .blobs or .regions);
    // an error names the flag.
    std::function<Status(scene::Scene&)> configure;
    // Writes the passes of a still into `dir` (and prints what they measure).
    std::function<Status(const std::string& dir, const scene::Scene&, const StillPasses&,
                         const raster::ImageRGBA8& frame)>
        write_passes;
};

Style photo_style();   // cli/style_photo.cpp
Style blobs_style();   // cli/style_blobs.cpp
Style regions_style(); // cli/style_regions.cpp
std::vector<Style> all_styles();

} // namespace canopy::cli
