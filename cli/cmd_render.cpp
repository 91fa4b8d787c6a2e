// canopy render: draw a tree (a preset, an L-system file or a mesh) in a
// style, from flags or a scene file (cli/scene_file.hpp) or both.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/mesh_source.hpp"
#include "cli/options.hpp"
#include "cli/scene_file.hpp"
#include "cli/styles.hpp"
#include "cli/test_scene.hpp"
#include "cli/tree_source.hpp"
#include "cli/work_limits.hpp"
#include "core/text.hpp"
#include "io/image_io.hpp"
#include "raster/dmath.hpp"
#include "raster/limits.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"

namespace canopy::cli {
namespace {

struct RenderArgs {
    std::string input; // .l, .obj or .toml
    std::string lsystem;
    TreeSourceArgs source;
    MeshSourceArgs mesh;
    std::string size = "1024x1024";
    int threads = 0;
    std::string output = "canopy.png";
    std::string style = "photo";
    std::string passes;
    std::string background;
    std::optional<double> azimuth, elevation;
    double fov = 35.0;
    double margin = 1.05;
    bool test_scene = false;
    bool list_keys = false;
    double max_work = kDefaultMaxWork;
};

bool ends_with(const std::string& s, const char* suffix) {
    const std::string x(suffix);
    if (s.size() < x.size()) return false;
    return ascii_lower(s.substr(s.size() - x.size())) == x;
}

int render_test_scene(const RenderArgs& a, Size size, raster::ThreadPool& pool) {
    raster::Mesh mesh = test_scene_mesh();
    raster::Camera cam = test_scene_camera(size.width, size.height);
    raster::ClipMesh cm = raster::transform(mesh, cam, pool);
    raster::ImageRGBA8 img;
    raster::ShadeOptions so;
    so.background = glm::vec4(0.78f, 0.84f, 0.9f, 1.0f);
    if (Status s = raster::render_phong(cm, {}, raster::default_lights(), so, img, pool); !s)
        return report(s.error());
    if (Status s = io::write_png(a.output, img); !s) return report(s.error());
    return kExitOk;
}

// Direction toward the camera from azimuth (degrees about +y, 0 = +z) and elevation.
glm::dvec3 direction_from(double azimuth_deg, double elevation_deg) {
    double sa, ca, se, ce;
    dmath::sincos(dmath::radians(azimuth_deg), &sa, &ca);
    dmath::sincos(dmath::radians(elevation_deg), &se, &ce);
    return {ce * sa, se, ce * ca};
}

// Every scene-file key with its flag, one per line (for docs and for users).
int list_keys(CLI::App& sub) {
    for (const CLI::Option* o : sub.get_options()) {
        const std::string k = scene_key(*o);
        if (!k.empty()) std::printf("%-28s --%s\n", k.c_str(), o->get_lnames().front().c_str());
    }
    std::printf("%-28s --regions-clear-layers + one --regions-layer per table\n", "[[regions.layers]]");
    return kExitOk;
}

// Decides the tree source from the positional input and the scene file.
int resolve_sources(RenderArgs& a, CLI::App& sub) {
    std::string scene_path;
    if (ends_with(a.input, ".toml"))
        scene_path = a.input;
    else if (ends_with(a.input, ".obj"))
        a.mesh.file = a.input;
    else
        a.source.file = a.input;
    const bool cli_tree = (!a.input.empty() && scene_path.empty()) || !a.source.preset.empty() ||
                          !a.lsystem.empty() || !a.mesh.file.empty();
    if (!scene_path.empty()) {
        auto scene = io::read_scene_file(scene_path);
        if (!scene) return report(scene.error());
        const size_t cli_textures = a.mesh.textures.size();
        if (Status s = apply_scene(*scene, sub, cli_tree); !s) return report(s.error());
        // The file's bindings come first (apply_scene): those are confined.
        a.mesh.scene_textures = a.mesh.textures.size() - std::min(cli_textures, a.mesh.textures.size());
    }
    a.source.allow_outside = a.mesh.allow_outside;
    if (!a.lsystem.empty()) {
        if (!a.source.file.empty())
            return report(
                make_error(ErrorKind::InvalidInput, "two L-system files: '" + quote_input(a.source.file) +
                                                        "' and --lsystem '" + quote_input(a.lsystem) + "'"));
        a.source.file = a.lsystem;
    }
    int sources = int(!a.source.file.empty()) + int(!a.mesh.file.empty()) + int(!a.source.preset.empty());
    if (sources > 1)
        return report(
            make_error(ErrorKind::InvalidInput, "give one tree: a preset, an L-system file or a mesh, not " +
                                                    std::to_string(sources)));
    return kExitOk;
}

int run_render(RenderArgs& a, const std::vector<Style>& styles, CLI::App& sub) {
    if (a.list_keys) return list_keys(sub);
    if (int code = resolve_sources(a, sub); code != kExitOk) return code;
    auto size = parse_size(a.size, raster::limits::kMaxTargetSize);
    if (!size)
        return report(make_error(ErrorKind::InvalidInput, "--size: expected WxH with each side 1 to " +
                                                              std::to_string(raster::limits::kMaxTargetSize) +
                                                              ", got '" + quote_input(a.size) + "'"));
    raster::ThreadPool pool(a.threads);
    if (a.test_scene) return render_test_scene(a, *size, pool);

    const Style* style = nullptr;
    for (const auto& s : styles)
        if (s.name == a.style) style = &s;
    if (!style)
        return report(
            make_error(ErrorKind::InvalidInput, "--style: unknown style '" + quote_input(a.style) + "'"));

    StyleContext ctx;
    if (!a.background.empty()) {
        auto bg = parse_color(a.background);
        if (!bg)
            return report(make_error(ErrorKind::InvalidInput, "--background: expected #rrggbb, #rrggbbaa or "
                                                              "'transparent', got '" +
                                                                  a.background + "'"));
        ctx.background = *bg;
        ctx.background_set = true;
    }
    // The tree: grown (preset, L-system) or read (mesh).
    std::optional<TreeSource> grown;
    std::optional<LoadedMesh> loaded;
    const plant::TreeModel* tree = nullptr;
    glm::dvec3 dir{0.0, 0.0, 1.0};
    std::string name;
    if (!a.mesh.file.empty()) {
        auto m = load_mesh(a.mesh);
        if (!m) return report(m.error());
        loaded = std::move(*m);
        for (const Error& w : loaded->scene.warnings)
            std::fprintf(stderr, "canopy: warning: %s\n", w.to_string().c_str());
        for (const Error& w : loaded->warnings)
            std::fprintf(stderr, "canopy: warning: %s\n", w.to_string().c_str());
        tree = &loaded->tree.tree;
        name = a.mesh.file;
        if (loaded->tree.mesh.indices.empty())
            return report(make_error(ErrorKind::InvalidInput, "the mesh has no triangles", name));
    } else {
        auto src = load_tree(a.source);
        if (!src) return report(src.error());
        grown = std::move(*src);
        tree = &grown->tree.model;
        dir = grown->camera_direction;
        name = grown->name;
        ctx.preset = grown->preset;
        ctx.division_diameter = grown->division_diameter;
    }
    const plant::TreeModel& model = *tree;
    if (!loaded && plant::bounds_of(model).empty)
        return report(make_error(ErrorKind::InvalidInput, name + ": the tree has no geometry"));
    if (a.azimuth || a.elevation) {
        // Start from the source's own direction for whichever angle is not given.
        double az = dmath::atan2(dir.x, dir.z) * (180.0 / dmath::kPi);
        double el = dmath::atan2(dir.y, std::sqrt(dir.x * dir.x + dir.z * dir.z)) * (180.0 / dmath::kPi);
        dir = direction_from(a.azimuth.value_or(az), a.elevation.value_or(el));
    }
    ctx.tree = &model;
    if (loaded) {
        ctx.mesh = &loaded->tree.mesh;
        ctx.mesh_triangle_leaf = &loaded->tree.triangle_leaf;
        ctx.mesh_triangle_segment = &loaded->tree.triangle_segment;
    }
    // Frame what is drawn: a mesh's vertices, or segment ends and leaves
    // padded by the largest leaf and branch.
    std::vector<glm::vec3> pts;
    float pad = 0.0f;
    if (loaded) {
        const raster::Mesh& m = loaded->tree.mesh;
        pts.reserve(m.indices.size());
        for (uint32_t i : m.indices) pts.push_back(m.positions[i]); // only what triangles use
    } else {
        for (const auto& seg : model.segments) {
            pts.emplace_back(seg.start);
            pts.emplace_back(seg.end);
            pad = std::max(pad, float(seg.radius_start));
        }
        for (const auto& leaf : model.leaves) {
            pts.emplace_back(leaf.position);
            pad = std::max(pad, float(leaf.size));
        }
        for (const auto& p : model.polygon_points) pts.emplace_back(p);
    }
    if (Status s = raster::check_frameable(pts, pad); !s)
        return report(make_error(ErrorKind::InvalidInput, s.error().message, name));
    ctx.camera = raster::frame_points(pts, pad, -glm::vec3(dir), glm::vec3(0, 1, 0), float(a.fov),
                                      size->width, size->height, float(a.margin));
    // The work budget: --max-work times the image's pixels (cli/work_limits.hpp).
    raster::WorkBudget budget(work_budget_pixels(a.max_work, size->width, size->height),
                              work_budget_message(a.max_work, size->width, size->height));
    ctx.budget = &budget;
    ctx.pool = &pool;
    ctx.output = a.output;
    ctx.passes_dir = a.passes;
    if (!a.passes.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(a.passes, ec);
        if (ec)
            return report(make_error(ErrorKind::Io, "cannot create the folder: " + ec.message(), a.passes));
    }
    return style->render(ctx);
}

} // namespace

Runner add_render(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    auto styles = std::make_shared<std::vector<Style>>(all_styles());
    CLI::App* sub = app.add_subcommand("render", "Render a tree to a PNG image");
    sub->footer("Every option has a scene-file key (`canopy render --list-keys`, docs/scenes.md); options "
                "given here win over the file's.");
    sub->add_option("input", args->input,
                    "A scene file (.toml), an L-system (.l) or a mesh (.obj); without it, --preset is drawn");

    std::string preset_help = "Built-in tree (default " + std::string(plant::kDefaultPreset) + "):";
    for (const auto& p : plant::presets()) preset_help += " " + std::string(p.name);
    sub->add_option("--preset", args->source.preset, preset_help)->group(kGroupTree);
    sub->add_option("--lsystem", args->lsystem, "L-system file (.l), as the positional input")
        ->group(kGroupTree);
    sub->add_option("--mesh", args->mesh.file, "Mesh file (.obj, with its .mtl), as the positional input")
        ->group(kGroupTree);
    sub->add_option("--view-file", args->source.view_file, "cpfg view file (.v) for the L-system")
        ->group(kGroupTree);
    sub->add_option("--steps", args->source.steps,
                    "Derivation steps (default: the grammar's derivation length)")
        ->check(CLI::Range(0, 1000))
        ->group(kGroupTree);
    sub->add_option_function<uint64_t>(
           "--seed", [args](uint64_t s) { args->source.seed = s; }, "Seed of stochastic productions")
        ->group(kGroupTree);
    add_mesh_options(sub, args->mesh);
    for (const char* n : {"--texture", "--textures-dir", "--leaf-material", "--allow-outside-paths"})
        sub->get_option(n)->group(kGroupTree);

    std::string style_help = "Style:";
    for (const auto& s : *styles) style_help += " " + s.name + " (" + s.help + ");";
    sub->add_option("--style", args->style, style_help)->capture_default_str()->group(kGroupRender);
    sub->add_option("--size", args->size, "Image size as WxH")
        ->check(size_check(raster::limits::kMaxTargetSize))
        ->capture_default_str()
        ->group(kGroupRender);
    sub->add_option("--threads", args->threads,
                    "Worker threads; 0 = one per core (output is identical for any count)")
        ->capture_default_str()
        ->check(CLI::Range(0, raster::limits::kMaxThreads))
        ->group(kGroupRender);
    sub->add_flag("--test-scene", args->test_scene,
                  "Draw the built-in lit test scene (a sphere on a floor) instead")
        ->group(kGroupRender);
    sub->add_flag("--list-keys", args->list_keys, "Print every scene-file key and its option, then stop");
    sub->add_option("--max-work", args->max_work,
                    "Work budget: pixel visits allowed, as a multiple of the image's pixels (0 = no bound; "
                    "cli/work_limits.hpp)")
        ->check(CLI::Range(0.0, kMaxMaxWork))
        ->capture_default_str()
        ->group(kGroupRender);

    sub->add_option(
           "-o,--output", args->output,
           "Output PNG file: replaced atomically; a device or FIFO is written in place; - is standard "
           "output")
        ->check(non_empty_path())
        ->capture_default_str()
        ->group(kGroupOutput);
    sub->add_option("--passes", args->passes, "Folder for the style's intermediate passes")
        ->group(kGroupOutput);
    sub->add_option("--background", args->background, "Background colour #rrggbb[aa] or 'transparent'")
        ->check(color_check())
        ->group(kGroupOutput);

    sub->add_option_function<double>(
           "--azimuth", [args](double v) { args->azimuth = v; },
           "Camera azimuth in degrees about +y (0 = from +z)")
        ->check(CLI::Range(-360.0, 360.0))
        ->group(kGroupCamera);
    sub->add_option_function<double>(
           "--elevation", [args](double v) { args->elevation = v; }, "Camera elevation in degrees")
        ->check(CLI::Range(-89.0, 89.0))
        ->group(kGroupCamera);
    sub->add_option("--fov", args->fov, "Vertical field of view in degrees")
        ->check(CLI::Range(5.0, 120.0))
        ->capture_default_str()
        ->group(kGroupCamera);
    sub->add_option("--margin", args->margin, "Framing margin around the tree (1 = touching the frame)")
        ->check(CLI::Range(0.5, 4.0))
        ->capture_default_str()
        ->group(kGroupCamera);

    // Each style's options in a help group of its own, which is also its
    // table in a scene file ("Blobs style" -> [blobs]).
    for (const auto& s : *styles) {
        const size_t before = sub->get_options().size();
        s.add_options(*sub);
        std::string group = s.name;
        group[0] = char(group[0] - 'a' + 'A');
        group += " style";
        auto opts = sub->get_options();
        for (size_t i = before; i < opts.size(); ++i) opts[i]->group(group);
    }
    return [args, styles, sub] { return run_render(*args, *styles, *sub); };
}

} // namespace canopy::cli
