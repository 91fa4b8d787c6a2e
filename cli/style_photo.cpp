// The photoreal style: the tree's mesh under Phong lights, textured.
#include <memory>
#include <optional>
#include <string>

#include "cli/exit_codes.hpp"
#include "cli/options.hpp"
#include "cli/styles.hpp"
#include "io/image_io.hpp"
#include "npr/animate/tree_motion.hpp"
#include "plant/mesher.hpp"
#include "plant/skin.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"

namespace canopy::cli {
namespace {

struct PhotoArgs {
    int sides = 0;
    double leaf_thickness = 0.02;
    std::string key_light; // "X,Y,Z" toward the key light, "" = the default
    std::optional<float> ambient;
};

// A key light from up-right-front and a cool fill from the left, over a soft
// ambient: reads as daylight without a sky.
raster::LightSet photo_lights() {
    raster::LightSet s;
    s.ambient = glm::vec3(0.22f, 0.24f, 0.26f);
    raster::Light key;
    key.vector = glm::vec3(0.6f, 0.9f, 0.7f);
    key.color = glm::vec3(1.0f, 0.97f, 0.9f);
    key.diffuse = 0.85f;
    key.specular = 0.15f;
    raster::Light fill;
    fill.vector = glm::vec3(-0.8f, 0.2f, 0.3f);
    fill.color = glm::vec3(0.55f, 0.62f, 0.75f);
    fill.diffuse = 0.35f;
    fill.specular = 0.0f;
    s.lights = {key, fill};
    return s;
}

Result<plant::TreeMesh> mesh_of(const PhotoArgs& a, const StyleContext& ctx) {
    plant::MeshOptions mo;
    mo.sides = a.sides;
    mo.leaf_thickness = a.leaf_thickness;
    return plant::mesh_tree(*ctx.tree, mo);
}

// A mesh from a file is drawn as it is, with its textures; a grown tree is
// meshed here (or given meshed, `premeshed`).
Result<raster::ImageRGBA8> photo_image(const PhotoArgs& a, const StyleContext& ctx,
                                       const plant::TreeMesh* premeshed) {
    std::optional<plant::TreeMesh> tm;
    if (!ctx.mesh && !premeshed) {
        auto m = mesh_of(a, ctx);
        if (!m) return m.error();
        tm = std::move(*m);
        premeshed = &*tm;
    }
    raster::ClipMesh cm = raster::transform(ctx.mesh ? *ctx.mesh : premeshed->mesh, ctx.camera, *ctx.pool);
    raster::ImageRGBA8 img;
    raster::ShadeOptions so;
    so.background = ctx.background; // white unless --background: every style's default
    raster::LightSet lights = photo_lights();
    if (!a.key_light.empty()) // checked by number_list(3) while parsing
        parse_numbers(a.key_light, 3, &lights.lights[0].vector.x);
    if (a.ambient) lights.ambient = glm::vec3(*a.ambient);
    raster::DrawOptions draw;
    draw.budget = ctx.budget;
    if (Status st = raster::render_phong(cm, draw, lights, so, img, *ctx.pool); !st) return st.error();
    return img;
}

} // namespace

Style photo_style() {
    auto args = std::make_shared<PhotoArgs>();
    Style s;
    s.name = "photo";
    s.help = "photoreal: textured bark and leaves under Phong lights";
    s.add_options = [args](CLI::App& app) {
        app.add_option("--sides", args->sides, "photo: sides of each branch cylinder (0 = the view file's)")
            ->check(CLI::Range(0, 64))
            ->capture_default_str();
        app.add_option("--key-light", args->key_light,
                       "photo: direction X,Y,Z toward the key light, world space (default 0.6,0.9,0.7)")
            ->check(number_list(3));
        app.add_option("--ambient", args->ambient,
                       "photo: ambient light, a grey level (default a cool grey, 0.22 to 0.26)")
            ->check(CLI::Range(0.0, 1.0));
        app.add_option("--leaf-thickness", args->leaf_thickness,
                       "photo: leaf thickness as a fraction of leaf size (0 = single sheet)")
            ->check(CLI::Range(0.0, 0.5))
            ->capture_default_str();
    };
    s.render = [args](const StyleContext& ctx) {
        auto img = photo_image(*args, ctx, nullptr);
        if (!img) return report(img.error());
        if (Status st = io::write_image(ctx.output, *img, ctx.output_format); !st) return report(st.error());
        return int(kExitOk);
    };
    s.animate = [args](const StyleContext& ctx, const AnimSetup& setup) -> Result<FrameRenderer> {
        auto tm = std::make_shared<plant::TreeMesh>();
        if (!ctx.mesh) {
            auto m = mesh_of(*args, ctx);
            if (!m) return m.error();
            *tm = std::move(*m);
        }
        auto motion = std::make_shared<npr::animate::TreeMotion>();
        {
            npr::SourceMesh src{ctx.mesh, ctx.mesh_triangle_leaf, ctx.mesh_triangle_segment};
            auto mo = npr::animate::tree_motion(*ctx.tree, setup.wind, setup.shot->fps, src, setup.tree_file);
            if (!mo) return mo.error();
            *motion = std::move(*mo);
        }
        // Under wind the mesh drawn is the rest mesh moved with its branches and leaves.
        if (motion->moving && !ctx.mesh) {
            auto skin = plant::skin_of(tm->mesh, tm->triangle_element, *ctx.tree);
            if (!skin) return skin.error();
            motion->source_skin = std::move(*skin);
        }
        return FrameRenderer([args, ctx, setup, tm, motion](int f) -> Result<AnimFrame> {
            StyleContext c = ctx;
            c.camera = npr::animate::camera_at(*setup.shot, *setup.framing, double(f));
            // Each frame its own budget: passing never depends on the frames before.
            std::unique_ptr<raster::WorkBudget> budget;
            if (ctx.budget)
                budget = std::make_unique<raster::WorkBudget>(ctx.budget->limit, ctx.budget->message);
            c.budget = budget.get();
            raster::Mesh posed;
            if (motion->moving) {
                plant::pose_mesh(ctx.mesh ? *ctx.mesh : tm->mesh, motion->source_skin,
                                 npr::animate::pose_at_frame(*motion, f), posed, ctx.pool);
                c.mesh = &posed;
            }
            auto img = photo_image(*args, c, c.mesh ? nullptr : tm.get());
            if (!img) return img.error();
            AnimFrame out;
            out.image = std::move(*img);
            return out;
        });
    };
    return s;
}

} // namespace canopy::cli
