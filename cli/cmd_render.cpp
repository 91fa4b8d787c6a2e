// canopy render: draw a tree (a preset, an L-system file or a mesh) in a
// style, from flags or a scene file (cli/scene_file.hpp) or both.
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/render_setup.hpp"
#include "cli/test_scene.hpp"
#include "io/image_io.hpp"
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

int run_render(RenderArgs& a, const std::vector<Style>& styles, CLI::App& sub) {
    if (a.list_keys) return list_keys(sub);
    PreparedRender p;
    if (int code = prepare_render(a, styles, sub, p); code != kExitOk) return code;
    if (a.test_scene) return render_test_scene(a, p.size, p.ctx.output_format, *p.pool);
    if (Status st = p.style->configure(p.scene); !st) return report(st.error());
    // The library draws the still (scene/render.hpp): a program that links
    // it gets these very pixels from the same Scene.
    StillPasses passes;
    scene::RenderOptions ro;
    ro.pool = p.pool.get();
    ro.warn = print_warning;
    const bool want_passes = !p.ctx.passes_dir.empty();
    if (want_passes) {
        ro.blob_passes = &passes.blobs;
        ro.region_passes = &passes.regions;
    }
    auto image = scene::render(p.scene, *p.loaded, ro);
    if (!image) return report(image.error());
    if (want_passes && p.style->write_passes)
        if (Status st = p.style->write_passes(p.ctx.passes_dir, p.scene, passes, *image); !st)
            return report(st.error());
    if (Status st = io::write_image(p.ctx.output, *image, p.ctx.output_format); !st)
        return report(st.error());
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
