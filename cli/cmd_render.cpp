// canopy render: draw a tree (a preset, an L-system file or a mesh) in a
// style, from flags or a scene file (cli/scene_file.hpp) or both.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/progress_line.hpp"
#include "cli/render_setup.hpp"
#include "cli/scene_file.hpp"
#include "cli/test_scene.hpp"
#include "core/hash.hpp"
#include "io/image_io.hpp"
#include "io/manifest.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"
#include "scene/render.hpp"

namespace canopy::cli {
namespace {

int render_test_scene(const RenderArgs& a, Size size, io::ImageFormat format, raster::ThreadPool& pool) {
    raster::Mesh mesh = test_scene_mesh();
    raster::Camera cam = test_scene_camera(size.width, size.height);
    raster::ClipMesh cm = raster::transform(mesh, cam, pool);
    raster::ImageRGBA8 img;
    raster::ShadeOptions so;
    so.background = glm::vec4(0.78f, 0.84f, 0.9f, 1.0f);
    if (Status s = raster::render_phong(cm, {}, raster::default_lights(), so, img, pool); !s)
        return report(s.error());
    if (Status s = io::write_image(a.output, img, format); !s) return report(s.error());
    return kExitOk;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A JSON string of `text` (quotes, backslashes and control characters escaped).
std::string json_string(const std::string& text) {
    std::string q = "\"";
    for (unsigned char c : text) {
        if (c == '"' || c == '\\') {
            q += '\\';
            q += char(c);
        } else if (c < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            q += b;
        } else {
            q += char(c);
        }
    }
    return q + "\"";
}

// render --json: what was drawn and where, one object on standard output.
void print_json(const RenderArgs& a, const PreparedRender& p, const scene::RenderStats& stats,
                const raster::ImageRGBA8& image, double seconds) {
    std::printf("{\"output\": %s, \"format\": \"%s\", \"width\": %d, \"height\": %d, \"style\": %s, "
                "\"tree\": %s, \"groups\": %zu, \"leaves\": %zu, \"segments\": %zu, \"triangles\": %zu, "
                "\"seconds\": %.4f, \"pixel_hash\": \"%s\"}\n",
                json_string(a.output).c_str(), p.ctx.output_format == io::ImageFormat::Png ? "png" : "jpeg",
                image.width, image.height, json_string(p.style->name).c_str(),
                json_string(p.loaded->name).c_str(), stats.groups, stats.leaves, stats.segments,
                stats.triangles, seconds, hex64(io::pixel_hash(image)).c_str());
}

int run_render(RenderArgs& a, const std::vector<Style>& styles, CLI::App& sub) {
    if (a.list_keys) return list_keys(sub);
    if (a.json && a.output == "-")
        return report(make_error(ErrorKind::InvalidInput,
                                 "--json: the image goes to standard output (-o -); write it to a file"));
    const auto t0 = std::chrono::steady_clock::now();
    ProgressLine progress(!a.quiet && !a.print_scene && ProgressLine::stderr_is_terminal());
    progress.stage("loading the tree");
    PreparedRender p;
    const int prepared = prepare_render(a, styles, sub, p);
    if (prepared != kExitOk) return progress.finish(), prepared;
    if (a.test_scene) return render_test_scene(a, p.size, p.ctx.output_format, *p.pool);
    if (Status st = p.style->configure(p.scene); !st) return report(st.error());
    if (a.print_scene) return print_scene(sub, a);
    progress.stage("drawing " + p.style->name + " " + std::to_string(p.size.width) + "x" +
                   std::to_string(p.size.height));
    // The library draws the still (scene/render.hpp): a program that links
    // it gets these very pixels from the same Scene.
    StillPasses passes;
    scene::RenderStats stats;
    scene::RenderOptions ro;
    ro.pool = p.pool.get();
    if (!a.quiet)
        ro.warn = [&progress](std::string_view w) {
            progress.print_above("canopy: warning: " + std::string(w));
        };
    ro.stats = &stats;
    const bool want_passes = !p.ctx.passes_dir.empty();
    if (want_passes) {
        ro.blob_passes = &passes.blobs;
        ro.region_passes = &passes.regions;
    }
    const auto t1 = std::chrono::steady_clock::now();
    auto image = scene::render(p.scene, *p.loaded, ro);
    if (!image) return progress.finish(), report(image.error());
    progress.stage("writing " + (a.output == "-" ? std::string("standard output") : a.output));
    if (a.verbose)
        std::fprintf(stderr, "canopy: drew %s %dx%d in %.3f s (%zu groups, %zu triangles)\n",
                     p.style->name.c_str(), image->width, image->height, seconds_since(t1), stats.groups,
                     stats.triangles);
    if (want_passes && p.style->write_passes)
        if (Status st = p.style->write_passes(p.ctx.passes_dir, p.scene, passes, *image); !st)
            return report(st.error());
    if (Status st = io::write_image(p.ctx.output, *image, p.ctx.output_format); !st)
        return report(st.error());
    progress.finish();
    const double seconds = seconds_since(t0);
    if (!a.quiet)
        std::fprintf(stderr, "canopy: wrote %s (%dx%d, %s, %.2f s)\n",
                     a.output == "-" ? "standard output" : a.output.c_str(), image->width, image->height,
                     p.style->name.c_str(), seconds);
    if (a.json) print_json(a, p, stats, *image, seconds);
    return kExitOk;
}

} // namespace

Runner add_render(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    auto styles = std::make_shared<std::vector<Style>>(all_styles());
    CLI::App* sub = app.add_subcommand("render", "Render a tree to a PNG image");
    sub->footer("Every option has a scene-file key (`canopy render --list-keys`, docs/scenes.md); options "
                "given here win over the file's.");
    add_render_options(sub, *args, *styles);
    return [args, styles, sub] { return run_render(*args, *styles, *sub); };
}

} // namespace canopy::cli
