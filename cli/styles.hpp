// cli/styles: the rendering styles `canopy render --style NAME` knows.
//
// A style registers its own flags on the render subcommand and renders from
// a StyleContext the render command prepares (the tree, the camera, the
// output path). Each style lives in cli/style_<name>.cpp; cli/styles.cpp
// lists them.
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

namespace canopy::cli {

struct StyleContext {
    const plant::TreeModel* tree = nullptr; // the tree to draw
    const plant::Preset* preset = nullptr;  // when it came from a preset (else nullptr)
    const raster::Mesh* mesh = nullptr;     // when it came from a mesh file: that mesh, textures bound
                                            // (the photo style draws it as it is; `tree` is inferred from it)
    const std::vector<int32_t>* mesh_triangle_leaf = nullptr; // with `mesh`: leaf of each triangle, -1 bark
    const std::vector<int32_t>* mesh_triangle_segment = nullptr; // with `mesh`: segment of each, -1 leaf
    double division_diameter = 0.0; // the blob grouping the source suggests (0 = the style decides)
    raster::Camera camera;          // frames the tree; width/height are the output size
    raster::ThreadPool* pool = nullptr;
    std::string output;                                   // image to write (atomically)
    io::ImageFormat output_format = io::ImageFormat::Png; // by -o's extension or --format
    std::string passes_dir;                               // "" = no intermediate passes
    glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f};         // RGBA in [0, 1]; alpha 0 = transparent
    bool background_set = false;          // --background was given (else white, every style's default)
    raster::WorkBudget* budget = nullptr; // --max-work: every draw and per-pixel pass charges it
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

struct Style {
    std::string name;
    std::string help;
    std::function<void(CLI::App&)> add_options;     // flags on `canopy render`
    std::function<int(const StyleContext&)> render; // returns an exit code
    // Set up once for a shot (options checked, tree meshed), then one call
    // per frame: the camera is the shot's at that frame (ctx.camera unused).
    std::function<Result<FrameRenderer>(const StyleContext&, const AnimSetup&)> animate;
};

Style photo_style();   // cli/style_photo.cpp
Style blobs_style();   // cli/style_blobs.cpp
Style regions_style(); // cli/style_regions.cpp
std::vector<Style> all_styles();

} // namespace canopy::cli
