// cli/styles: the rendering styles `canopy render --style NAME` knows.
//
// A style registers its own flags on the render subcommand and turns them
// into the Scene's options for that style; the library draws the still
// (scene/render.hpp). For `canopy animate` a style also sets up a frame
// renderer from a StyleContext. Each style lives in cli/style_<name>.cpp;
// cli/styles.cpp lists them.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include "core/status.hpp"
#include "io/image_io.hpp"
#include "npr/animate/blob_animation.hpp"
#include "npr/animate/camera_path.hpp"
#include "npr/blobs/composite.hpp"
#include "plant/presets.hpp"
#include "plant/tree_model.hpp"
#include "plant/wind.hpp"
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

// What `canopy animate` asks of a style: the shot, and for the blob style
// its coherence; `trace` asks for what the flicker report needs.
struct AnimSetup {
    const npr::animate::Shot* shot = nullptr;
    const npr::animate::Framing* framing = nullptr;
    npr::animate::BlobAnimation blobs;
    bool trace = false;
    plant::WindParams wind;    // strength 0 = still air
    bool slf_rest_pose = true; // regions under wind: SLFs on the rest pose (else the frame's own)
    std::string tree_file;     // the mesh file, for messages
};

struct AnimFrame {
    raster::ImageRGBA8 image;
    std::map<uint32_t, std::vector<glm::vec2>> points; // blob style: control points by group id
    std::map<uint32_t, int> rank;                      // blob style: painter's position by group id
    npr::blobs::CompositeTrace trace;                  // with AnimSetup::trace, blob style
    bool has_trace = false;
    int keyframes_computed = 0; // so far in this run (blob style, keyframed)
    // Regions style, with AnimSetup::trace: per leaf its dominant layer,
    // colour and pixels (the wind's stability figures).
    std::vector<uint8_t> leaf_layer;
    std::vector<uint32_t> leaf_colour, leaf_pixels;
};

// Renders frame f of the shot (ascending f is fastest).
using FrameRenderer = std::function<Result<AnimFrame>(int frame)>;

// The passes a still asked for (--passes), as the library filled them.
struct StillPasses {
    npr::blobs::BlobPasses blobs;
    npr::regions::RegionPasses regions;
};

struct Style {
    std::string name;
    std::string help;
    scene::Style kind = scene::Style::Photo;
    std::function<void(CLI::App&)> add_options; // flags on `canopy render`
    // Puts the style's flags into the scene (scene.photo, .blobs or .regions);
    // an error names the flag.
    std::function<Status(scene::Scene&)> configure;
    // Writes the passes of a still into `dir` (and prints what they measure).
    std::function<Status(const std::string& dir, const scene::Scene&, const StillPasses&,
                         const raster::ImageRGBA8& frame)>
        write_passes;
    // Set up once for a shot (options checked, tree meshed), then one call
    // per frame: the camera is the shot's at that frame (ctx.camera unused).
    std::function<Result<FrameRenderer>(const StyleContext&, const AnimSetup&)> animate;
};

Style photo_style();   // cli/style_photo.cpp
Style blobs_style();   // cli/style_blobs.cpp
Style regions_style(); // cli/style_regions.cpp
std::vector<Style> all_styles();

} // namespace canopy::cli
