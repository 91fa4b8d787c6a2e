#include "cli/render_setup.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "cli/exit_codes.hpp"
#include "cli/scene_file.hpp"
#include "core/text.hpp"
#include "io/scene_toml.hpp"
#include "raster/dmath.hpp"
#include "raster/limits.hpp"

namespace canopy::cli {
namespace {

bool ends_with(const std::string& s, const char* suffix) {
    const std::string x(suffix);
    if (s.size() < x.size()) return false;
    return ascii_lower(s.substr(s.size() - x.size())) == x;
}

// Decides the tree source from the positional input and the scene file.
int resolve_sources(RenderArgs& a, CLI::App& sub) {
    std::string scene_path;
    if (a.input == "-") {
        // Standard input has no extension to tell its kind by.
        if (a.input_format == "toml")
            scene_path = a.input;
        else if (a.input_format == "obj")
            a.mesh.file = a.input;
        else if (a.input_format == "lsystem")
            a.source.file = a.input;
        else
            return report(
                make_error(ErrorKind::InvalidInput,
                           "reading the tree from standard input (-) needs --input-format toml, lsystem "
                           "or obj"));
    } else if (!a.input_format.empty()) {
        return report(make_error(ErrorKind::InvalidInput,
                                 "--input-format is for standard input (-); a file's kind is its extension"));
    } else if (ends_with(a.input, ".toml"))
        scene_path = a.input;
    else if (ends_with(a.input, ".obj"))
        a.mesh.file = a.input;
    else
        a.source.file = a.input;
    const bool cli_tree = (!a.input.empty() && scene_path.empty()) || !a.source.preset.empty() ||
                          !a.lsystem.empty() || !a.mesh.file.empty();
    // What the command line itself gave (the scene file's values come next).
    for (const CLI::Option* o : sub.get_options())
        if (o->count() > 0) a.given.push_back(o);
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
    return kExitOk;
}

} // namespace

void print_warning(std::string_view text) {
    std::fprintf(stderr, "canopy: warning: %.*s\n", int(text.size()), text.data());
}

void print_to_stderr(std::string_view text) {
    std::fwrite(text.data(), 1, text.size(), stderr);
    std::fflush(stderr);
}

int list_keys(CLI::App& sub) {
    for (const CLI::Option* o : sub.get_options()) {
        const std::string k = scene_key(*o);
        if (!k.empty()) std::printf("%-28s --%s\n", k.c_str(), o->get_lnames().front().c_str());
    }
    std::printf("%-28s --regions-clear-layers + one --regions-layer per table\n", "[[regions.layers]]");
    if (sub.get_option_no_throw("--camera-key"))
        std::printf("%-28s one --camera-key per table\n", "[[animate.camera]]");
    return kExitOk;
}

int print_scene(CLI::App& sub, const RenderArgs& a) {
    // Tables in the order their options were registered; the top level first (TOML's rule).
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::string>> lines, unset;
    for (const CLI::Option* o : sub.get_options()) {
        const std::string key = scene_key(*o);
        if (key.empty() || key == "tree.preset" || key == "tree.lsystem" || key == "tree.mesh") continue;
        const size_t dot = key.find('.');
        const std::string table = dot == std::string::npos ? "" : key.substr(0, dot);
        const std::string name = dot == std::string::npos ? key : key.substr(dot + 1);
        if (!lines.count(table) && !unset.count(table)) order.push_back(table);
        const std::string v = scene_value_text(*o);
        if (v.empty())
            unset[table].push_back("# " + name + " is unset (--" + o->get_lnames().front() + ")");
        else
            lines[table].push_back(name + " = " + v);
    }
    std::string tree;
    if (!a.mesh.file.empty())
        tree = "mesh = " + quote_toml(a.mesh.file);
    else if (!a.source.file.empty())
        tree = "lsystem = " + quote_toml(a.source.file);
    else
        tree = "preset = " +
               quote_toml(a.source.preset.empty() ? std::string(plant::kDefaultPreset) : a.source.preset);
    lines["tree"].insert(lines["tree"].begin(), tree);
    std::stable_partition(order.begin(), order.end(), [](const std::string& t) { return t.empty(); });
    std::printf(
        "# canopy render's resolved scene (canopy render --print-scene). Paths are as given: relative\n"
        "# to the folder canopy ran in, so keep this file there (or make them absolute and set\n"
        "# tree.allow_outside_paths). `canopy render THIS.toml` draws the same pixels.\n");
    for (const std::string& t : order) {
        if (!t.empty()) std::printf("\n[%s]\n", t.c_str());
        for (const std::string& l : lines[t]) std::printf("%s\n", l.c_str());
        for (const std::string& l : unset[t]) std::printf("%s\n", l.c_str());
    }
    return kExitOk;
}

int prepare_render(RenderArgs& a, const std::vector<Style>& styles, CLI::App& sub, PreparedRender& out) {
    if (int code = resolve_sources(a, sub); code != kExitOk) return code;
    auto size = parse_size(a.size, raster::limits::kMaxTargetSize);
    if (!size)
        return report(make_error(ErrorKind::InvalidInput, "--size: expected WxH with each side 1 to " +
                                                              std::to_string(raster::limits::kMaxTargetSize) +
                                                              ", got '" + quote_input(a.size) + "'"));
    out.size = *size;
    out.pool = std::make_unique<raster::ThreadPool>(a.threads);
    if (a.test_scene) return kExitOk;

    for (const auto& s : styles)
        if (s.name == a.style) out.style = &s;
    if (!out.style)
        return report(
            make_error(ErrorKind::InvalidInput, "--style: unknown style '" + quote_input(a.style) + "'"));

    // A flag of another style is ignored: said, so a typo in --style or a
    // flag meant for another style does not pass in silence.
    if (!a.quiet) {
        const std::string own =
            std::string(1, char(out.style->name[0] - 'a' + 'A')) + out.style->name.substr(1) + " style";
        for (const CLI::Option* o : a.given) {
            const std::string& g = o->get_group();
            if (g.size() > 6 && g.compare(g.size() - 6, 6, " style") == 0 && g != own)
                print_warning("--" + o->get_lnames().front() + " is a " +
                              ascii_lower(g.substr(0, g.size() - 6)) + " option: --style " + out.style->name +
                              " ignores it");
        }
        if (!a.passes.empty() && !out.style->write_passes)
            print_warning("--passes: the " + out.style->name + " style has no intermediate passes");
    }
    scene::Scene& sc = out.scene;
    sc.tree = a.source;
    sc.tree.print = print_to_stderr;
    sc.mesh = a.mesh;
    sc.style = out.style->kind;
    sc.width = size->width;
    sc.height = size->height;
    sc.camera.azimuth = a.azimuth;
    sc.camera.elevation = a.elevation;
    sc.camera.fov = a.fov;
    sc.camera.margin = a.margin;
    sc.max_work = a.max_work;
    sc.samples = a.samples;
    if (!a.background.empty()) {
        auto bg = parse_color(a.background);
        if (!bg)
            return report(
                make_error(ErrorKind::InvalidInput,
                           "--background: expected #rrggbb, rrggbb, #rrggbbaa, a CSS colour name or "
                           "'transparent', got '" +
                               a.background + "'"));
        sc.background = *bg;
    }
    if (Status st = scene::validate_scene(sc); !st) return report(st.error());
    // The tree: grown (preset, L-system) or read (mesh), and framed.
    const auto t0 = std::chrono::steady_clock::now();
    auto loaded = scene::load_scene(sc);
    if (!loaded) return report(loaded.error());
    out.loaded = std::move(*loaded);
    if (!a.quiet)
        for (const Error& w : out.loaded->warnings) print_warning(w.to_string());
    if (a.verbose) {
        const plant::TreeModel& t = out.loaded->tree();
        double az, el;
        angles_of(out.loaded->direction, az, el);
        std::fprintf(
            stderr,
            "canopy: loaded %s in %.3f s: %zu segments, %zu leaves; camera from azimuth %.1f, elevation "
            "%.1f, fov %g\n",
            out.loaded->name.c_str(),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), t.segments.size(),
            t.leaves.size(), az, el, a.fov);
    }
    StyleContext& ctx = out.ctx;
    static_cast<scene::DrawContext&>(ctx) = out.loaded->draw();
    ctx.background = sc.background;
    if (!a.quiet) ctx.warn = print_warning;
    // The work budget of a still, and of each frame of a shot: --max-work
    // times the image's pixels (scene/work_limits.hpp).
    out.budget = std::make_unique<raster::WorkBudget>(
        scene::work_budget_pixels(a.max_work, size->width, size->height, a.samples),
        scene::work_budget_message(a.max_work, size->width, size->height));
    ctx.budget = out.budget.get();
    ctx.pool = out.pool.get();
    ctx.output = a.output;
    {
        auto format = io::output_format(a.output, a.format);
        if (!format) return report(format.error());
        ctx.output_format = *format;
    }
    ctx.passes_dir = a.passes;
    if (!a.passes.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(a.passes, ec);
        if (ec)
            return report(make_error(ErrorKind::Io, "cannot create the folder: " + ec.message(), a.passes));
    }
    return kExitOk;
}

void add_render_options(CLI::App* sub, RenderArgs& a, const std::vector<Style>& styles,
                        const RenderOptionSet& set) {
    RenderArgs* args = &a;
    sub->add_option("input", args->input,
                    "A scene file (.toml), an L-system (.l) or a mesh (.obj); - reads standard input (with "
                    "--input-format); without it, --preset is drawn");
    sub->add_option("--input-format", args->input_format,
                    "What standard input (input -) holds: toml (a scene file), lsystem or obj")
        ->check(CLI::IsMember({"toml", "lsystem", "obj"}));

    std::string preset_help = "Built-in tree (default " + std::string(plant::kDefaultPreset) + "):";
    for (const auto& p : plant::presets()) preset_help += " " + std::string(p.name);
    sub->add_option("--preset", args->source.preset, preset_help)->group(kGroupTree);
    sub->add_option("--lsystem", args->lsystem, "L-system file (.l), as the positional input")
        ->group(kGroupTree);
    sub->add_option("--mesh", args->mesh.file, "Mesh file (.obj, with its .mtl), as the positional input")
        ->group(kGroupTree);
    sub->add_option("--view-file", args->source.view_file, "cpfg view file (.v) for the L-system")
        ->group(kGroupTree);
    sub->add_option("--functions", args->source.function_files,
                    "cpfg function and contour files (.func .fset .con .cset) for func() and curveX/Y/Z(), "
                    "after the view file's")
        ->group(kGroupTree);
    sub->add_option("--steps", args->source.steps,
                    "Derivation steps (default: the grammar's derivation length)")
        ->check(CLI::Range(0, 1000))
        ->group(kGroupTree);
    sub->add_option_function<uint64_t>(
           "--seed", [args](uint64_t s) { args->source.seed = s; }, "Seed of stochastic productions")
        ->group(kGroupTree);
    add_mesh_options(sub, args->mesh);
    for (const char* n :
         {"--texture", "--textures-dir", "--leaf-material", "--kd-space", "--allow-outside-paths"})
        sub->get_option(n)->group(kGroupTree);

    std::string style_help = "Style:";
    for (const auto& s : styles) style_help += " " + s.name + " (" + s.help + ");";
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
    if (set.stills)
        sub->add_flag("--test-scene", args->test_scene,
                      "Draw the built-in lit test scene (a sphere on a floor) instead")
            ->group(kGroupRender);
    sub->add_flag("--list-keys", args->list_keys, "Print every scene-file key and its option, then stop");
    if (set.stills) {
        const char* g = "Messages";
        sub->add_flag("--quiet,-q", args->quiet,
                      "No \"wrote FILE\" line and no warnings on stderr (errors only)")
            ->group(g);
        sub->add_flag("--verbose,-v", args->verbose,
                      "Also say what was loaded, how it was framed and how long each stage took")
            ->group(g);
        sub->add_flag(
               "--json", args->json,
               "Print a JSON report on stdout: output, size, style, groups, leaves, triangles, seconds, "
               "pixel hash")
            ->group(g);
        sub->add_flag("--print-scene", args->print_scene,
                      "Print the resolved scene (every key, flags and scene file applied) as a scene file on "
                      "stdout instead of rendering, to pin a render")
            ->group(g);
    }
    sub->add_option("--samples", args->samples,
                    "Samples per pixel of the final image: 1, 4, 8 or 16 (multisampling: coverage and depth "
                    "per sample, each triangle shaded once per pixel, an integer resolve; every style)")
        ->check(CLI::IsMember({1, 4, 8, 16}))
        ->capture_default_str()
        ->group(kGroupRender);
    sub->add_option("--max-work", args->max_work,
                    set.stills
                        ? "Work budget: pixel visits allowed, as a multiple of the image's pixels (0 = "
                          "no bound; scene/work_limits.hpp)"
                        : "Work budget of each frame (and of each blob keyframe): pixel visits allowed, "
                          "as a multiple of a frame's pixels (0 = no bound; scene/work_limits.hpp)")
        ->check(CLI::Range(0.0, scene::kMaxMaxWork))
        ->capture_default_str()
        ->group(kGroupRender);

    sub->add_option("-o,--output", args->output, set.output_help)
        ->check(non_empty_path())
        ->capture_default_str()
        ->group(kGroupOutput);
    sub->add_option("--format", args->format,
                    "Output format, png or jpeg (default: by the output's extension; JPEG is for looking at, "
                    "PNG for comparing: docs/ci.md)")
        ->check(CLI::IsMember({"png", "jpeg", "jpg"}))
        ->group(kGroupOutput);
    if (set.stills)
        sub->add_option("--passes", args->passes, "Folder for the style's intermediate passes")
            ->group(kGroupOutput);
    sub->add_option(
           "--background", args->background,
           "Background colour #rrggbb[aa], a CSS name or 'transparent' (default: white, for every style)")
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
    for (const auto& s : styles) {
        const size_t before = sub->get_options().size();
        s.add_options(*sub);
        std::string group = s.name;
        group[0] = char(group[0] - 'a' + 'A');
        group += " style";
        auto opts = sub->get_options();
        for (size_t i = before; i < opts.size(); ++i) opts[i]->group(group);
    }
}

} // namespace canopy::cli
