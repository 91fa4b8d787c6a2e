// cli/render_setup: what `canopy render` and `canopy animate` share: the
// options that choose a tree, a style and a camera (with their scene-file
// keys), and turning them into a loaded tree, a style and a StyleContext.
//
// One code path for both commands, so a frame of an animation is drawn
// exactly as `canopy render` draws a still with the same settings.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include "cli/mesh_source.hpp"
#include "cli/options.hpp"
#include "cli/styles.hpp"
#include "raster/thread_pool.hpp"
#include "scene/load_scene.hpp"
#include "scene/scene.hpp"
#include "scene/tree_source.hpp"
#include "scene/work_limits.hpp"

namespace canopy::cli {

struct RenderArgs {
    std::string input;        // .l, .obj or .toml; - = standard input
    std::string input_format; // for standard input: toml, lsystem or obj
    std::string lsystem;
    scene::TreeSpec source;
    scene::MeshSpec mesh;
    std::string size = "1024x1024";
    int threads = 0;
    std::string output = "canopy.png";
    std::string format; // --format png|jpeg; empty = by the output's extension
    std::string style = "photo";
    std::string passes;
    std::string background;
    std::optional<double> azimuth, elevation;
    double fov = 35.0;
    double margin = 1.05;
    bool test_scene = false;
    bool list_keys = false;
    double max_work = scene::kDefaultMaxWork;
    int samples = 4; // per pixel of the final image (Scene::samples)
    // What the command says (stills only): no "wrote" line, the stages'
    // times, a JSON report, the resolved scene instead of a render.
    bool quiet = false, verbose = false, json = false, print_scene = false;
    std::vector<const CLI::Option*> given; // options the command line gave (not the scene file)
};

// Which of render's options a command takes.
struct RenderOptionSet {
    bool stills = true; // --passes, --test-scene (render only)
    std::string output_help =
        "Output image, PNG or JPEG by its extension (.png, .jpg, .jpeg; none: PNG; others refused): replaced "
        "atomically; a device or FIFO is written in place; - is standard output";
};

// Registers the tree, render, output, camera and style options on `sub`.
void add_render_options(CLI::App* sub, RenderArgs& args, const std::vector<Style>& styles,
                        const RenderOptionSet& set = {});

// Every scene-file key of `sub` with its flag, one per line.
int list_keys(CLI::App& sub);

// The scene of the flags, its loaded tree, its style and the context
// (where the output goes, the warning sink). Not movable: the context points
// into it.
struct PreparedRender {
    scene::Scene scene; // the style's part is filled by Style::configure (run_render)
    std::unique_ptr<scene::LoadedScene> loaded;
    const Style* style = nullptr;
    Size size;
    std::unique_ptr<raster::ThreadPool> pool;
    std::unique_ptr<raster::WorkBudget> budget; // a still's (--max-work)
    StyleContext ctx;                           // camera framed for the still (a render's)

    PreparedRender() = default;
    PreparedRender(const PreparedRender&) = delete;
    PreparedRender& operator=(const PreparedRender&) = delete;
};

// Reads the scene file (if the input is one), loads the tree, picks the
// style and frames the camera. Returns an exit code; kExitOk when `out` is
// ready. Errors are reported on stderr.
int prepare_render(RenderArgs& a, const std::vector<Style>& styles, CLI::App& sub, PreparedRender& out);

// --print-scene: every scene key of `sub` with its resolved value (the
// command line and the scene file applied, defaults filled in) as a scene
// file on stdout; unset optional keys as comments.
int print_scene(CLI::App& sub, const RenderArgs& a);

// Prints a warning: "canopy: warning: TEXT".
void print_warning(std::string_view text);

// Where an L-system's printf text goes on the command line.
void print_to_stderr(std::string_view text);

using scene::angles_of;

} // namespace canopy::cli
