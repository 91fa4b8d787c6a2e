// The photoreal style: the tree's mesh under Phong lights, textured.
#include <memory>
#include <optional>
#include <string>

#include "cli/options.hpp"
#include "cli/styles.hpp"
#include "npr/animate/tree_motion.hpp"
#include "plant/mesher.hpp"
#include "plant/skin.hpp"
#include "scene/draw.hpp"

namespace canopy::cli {
namespace {

struct PhotoArgs {
    int sides = 0;
    double leaf_thickness = 0.02;
    std::string key_light; // "X,Y,Z" toward the key light, "" = the default
    std::optional<float> ambient;
};

// The photo options of the flags.
scene::PhotoOptions options_from(const PhotoArgs& a) {
    scene::PhotoOptions o;
    o.sides = a.sides;
    o.leaf_thickness = a.leaf_thickness;
    if (!a.key_light.empty()) // checked by number_list(3) while parsing
        parse_numbers(a.key_light, 3, &o.lights.lights[0].vector.x);
    if (a.ambient) o.lights.ambient = glm::vec3(*a.ambient);
    return o;
}

} // namespace

Style photo_style() {
    auto args = std::make_shared<PhotoArgs>();
    Style s;
    s.name = "photo";
    s.help = "photoreal: textured bark and leaves under Phong lights";
    s.kind = scene::Style::Photo;
    s.add_options = [args](CLI::App& app) {
        app.add_option("--photo-sides,--sides", args->sides,
                       "photo: sides of each branch cylinder (0 = the view file's)")
            ->check(CLI::Range(0, 64))
            ->capture_default_str();
        app.add_option("--photo-key-light,--key-light", args->key_light,
                       "photo: direction X,Y,Z toward the key light, world space (default 0.6,0.9,0.7)")
            ->check(number_list(3));
        app.add_option("--photo-ambient,--ambient", args->ambient,
                       "photo: ambient light, a grey level (default a cool grey, 0.22 to 0.26)")
            ->check(CLI::Range(0.0, 1.0));
        app.add_option("--photo-leaf-thickness,--leaf-thickness", args->leaf_thickness,
                       "photo: leaf thickness as a fraction of leaf size (0 = single sheet)")
            ->check(CLI::Range(0.0, 0.5))
            ->capture_default_str();
    };
    s.configure = [args](scene::Scene& sc) -> Status {
        sc.photo = options_from(*args);
        return {};
    };
    s.animate = [args](const StyleContext& ctx, const AnimSetup& setup) -> Result<FrameRenderer> {
        auto tm = std::make_shared<plant::TreeMesh>();
        if (!ctx.mesh) {
            auto m = scene::photo_mesh(options_from(*args), *ctx.tree);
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
            const auto budget = raster::fresh_budget(ctx.budget);
            c.budget = budget.get();
            raster::Mesh posed;
            if (motion->moving) {
                plant::pose_mesh(ctx.mesh ? *ctx.mesh : tm->mesh, motion->source_skin,
                                 npr::animate::pose_at_frame(*motion, f), posed, ctx.pool);
                c.mesh = &posed;
            }
            auto img = scene::draw_photo(options_from(*args), c, c.mesh ? nullptr : tm.get());
            if (!img) return img.error();
            AnimFrame out;
            out.image = std::move(*img);
            return out;
        });
    };
    return s;
}

} // namespace canopy::cli
