// The blob style (Dudley & Grimm): leaf groups as outlined colour washes
// with photoreal detail showing through, composited with the trunk. Every
// BlobOptions field is a flag here (and a [blobs] key, io/style_blobs_toml).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cli/exit_codes.hpp"
#include "cli/options.hpp"
#include "cli/styles.hpp"
#include "core/text.hpp"
#include "io/image_io.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "plant/presets.hpp"
#include "raster/rasterizer.hpp"
#include "scene/draw.hpp"

namespace canopy::cli {
namespace {

using npr::blobs::BlobOptions;

struct BlobArgs {
    BlobOptions o;
    std::optional<double> division_diameter;
    std::string blend_light, scene_light, outline_color, outline_direction,
        texture = "both", texture_mapping = "leaf", outline_curve = "bspline", outline_fit = "paper";
    std::optional<float> scene_ambient;
};

Error usage(const std::string& m) {
    return make_error(ErrorKind::InvalidInput, m);
}

// Applies the string flags to the options; an error names the flag.
Status finish(const BlobArgs& a, BlobOptions& o) {
    if (!a.blend_light.empty() && !parse_numbers(a.blend_light, 3, &o.blend_light.direction.x))
        return usage("--blend-light: expected X,Y,Z, got '" + quote_input(a.blend_light) + "'");
    if (!a.scene_light.empty()) {
        glm::vec3 v;
        if (!parse_numbers(a.scene_light, 3, &v.x))
            return usage("--scene-light: expected X,Y,Z, got '" + quote_input(a.scene_light) + "'");
        o.scene_lights.lights[0].vector = v;
    }
    if (a.scene_ambient) o.scene_lights.ambient = glm::vec3(*a.scene_ambient);
    if (!a.outline_color.empty()) {
        auto c = parse_color(a.outline_color);
        if (!c)
            return usage("--outline-color: expected #rrggbb, rrggbb or a CSS colour name, got '" +
                         quote_input(a.outline_color) + "'");
        o.outline_color = glm::vec3(*c);
    }
    if (!a.outline_direction.empty() && !parse_numbers(a.outline_direction, 2, &o.outline_direction.x))
        return usage("--outline-direction: expected X,Y, got '" + quote_input(a.outline_direction) + "'");
    if (a.texture == "both")
        o.texture_target = npr::blobs::TextureTarget::Both;
    else if (a.texture == "leaves")
        o.texture_target = npr::blobs::TextureTarget::LeavesOnly;
    else if (a.texture == "branches")
        o.texture_target = npr::blobs::TextureTarget::BranchesOnly;
    else if (a.texture == "none")
        o.texture_target = npr::blobs::TextureTarget::None;
    else
        return usage("--blobs-texture: expected both, leaves, branches or none, got '" +
                     quote_input(a.texture) + "'");
    if (a.texture_mapping == "leaf")
        o.texture_mapping = npr::blobs::TextureMapping::PerLeaf;
    else if (a.texture_mapping == "face")
        o.texture_mapping = npr::blobs::TextureMapping::PerFace;
    else
        return usage("--blobs-texture-mapping: expected leaf or face, got '" +
                     quote_input(a.texture_mapping) + "'");
    if (a.outline_curve == "bspline")
        o.outline_curve = npr::blobs::OutlineCurve::BSpline;
    else if (a.outline_curve == "through-points")
        o.outline_curve = npr::blobs::OutlineCurve::ThroughPoints;
    else
        return usage("--outline-curve: expected bspline or through-points, got '" +
                     quote_input(a.outline_curve) + "'");
    if (a.outline_fit == "leaves")
        o.outline_fit = npr::blobs::OutlineFit::Leaves;
    else if (a.outline_fit == "paper")
        o.outline_fit = npr::blobs::OutlineFit::Paper;
    else
        return usage("--outline-fit: expected leaves or paper, got '" + quote_input(a.outline_fit) + "'");
    return npr::blobs::validate_blob_options(o);
}

Status write_passes(const std::string& dir, const npr::blobs::BlobPasses& p,
                    const raster::ImageRGBA8& frame) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return make_error(ErrorKind::Io, "cannot create the folder: " + ec.message(), dir);
    const std::pair<const char*, raster::ImageRGBA8 npr::blobs::BlobGroupPasses::*> stages[] = {
        {"a_group", &npr::blobs::BlobGroupPasses::group},
        {"b_shrink_wrap", &npr::blobs::BlobGroupPasses::shrink},
        {"c_peaks", &npr::blobs::BlobGroupPasses::peaks},
        {"d_side", &npr::blobs::BlobGroupPasses::side},
        {"e_abstract", &npr::blobs::BlobGroupPasses::abstract},
        {"f_mask", &npr::blobs::BlobGroupPasses::mask},
        {"g_detail", &npr::blobs::BlobGroupPasses::detail},
        {"h_billboard", &npr::blobs::BlobGroupPasses::billboard}};
    for (const auto& g : p.groups)
        for (const auto& [name, member] : stages) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "blob%03u_", g.id);
            if (Status s = io::write_png(dir + "/" + buf + name + ".png", g.*member); !s) return s;
        }
    if (Status s = io::write_png(dir + "/structure.png", p.structure); !s) return s;
    return io::write_png(dir + "/composite.png", frame);
}

// The library's own validation of one value, run while the flag (or the
// scene key) is parsed, so a bad value is refused with its location instead
// of at render time without one. `set` puts the value into default options;
// the library judges the whole struct, so its bounds live in one place.
template <typename T, typename Set>
CLI::Validator library_check(Set set) {
    return CLI::Validator(
        [set](std::string& text) -> std::string {
            if constexpr (std::is_floating_point_v<T>) {
                // The finite check comes after this one (it is added last): say it first.
                if (std::string why = finite_problem(text); !why.empty()) return why;
            }
            T v{};
            if (!CLI::detail::lexical_cast(text, v)) return {}; // CLI11 reports that itself
            BlobOptions o;
            set(o, v);
            Status st = npr::blobs::validate_blob_options(o);
            return st ? std::string() : st.error().message;
        },
        "");
}

template <typename T>
CLI::Validator field_check(T BlobOptions::*field) {
    return library_check<T>([field](BlobOptions& o, T v) { o.*field = v; });
}

template <typename T>
CLI::Validator blend_check(T npr::blobs::BlendLight::*field) {
    return library_check<T>([field](BlobOptions& o, T v) { o.blend_light.*field = v; });
}

// The blob spec of the flags (the library adds the tree's division diameter
// and the background, and validates: scene::blob_options).
Result<scene::BlobsSpec> spec_from(const BlobArgs& a) {
    scene::BlobsSpec spec;
    spec.options = a.o;
    spec.division_diameter = a.division_diameter;
    if (Status st = finish(a, spec.options); !st) return st.error();
    return spec;
}

} // namespace

Style blobs_style() {
    auto a = std::make_shared<BlobArgs>();
    Style s;
    s.name = "blobs";
    s.help = "Dudley & Grimm: leaf groups as outlined colour washes with photoreal detail";
    s.kind = scene::Style::Blobs;
    s.add_options = [a](CLI::App& app) {
        BlobOptions& o = a->o;
        app.add_option("--blobs-control-points,--control-points", o.control_points,
                       "blobs: shrink-wrap control points per blob")
            ->check(field_check(&BlobOptions::control_points))
            ->capture_default_str();
        app.add_option("--blobs-shrink-step,--shrink-step", o.shrink_step,
                       "blobs: share of the distance to the centre per step")
            ->check(field_check(&BlobOptions::shrink_step))
            ->capture_default_str();
        app.add_option("--blobs-spline-samples,--spline-samples", o.spline_samples,
                       "blobs: outline points per B-spline span")
            ->check(field_check(&BlobOptions::spline_samples))
            ->capture_default_str();
        app.add_option("--blobs-gaussian-width,--gaussian-width", o.gaussian_width,
                       "blobs: peak sigma as a share of the blob radius")
            ->check(field_check(&BlobOptions::gaussian_width))
            ->capture_default_str();
        app.add_option("--blobs-blob-height,--blob-height", o.blob_height,
                       "blobs: height-field height in grid units (of 10)")
            ->check(field_check(&BlobOptions::blob_height))
            ->capture_default_str();
        app.add_option(
               "--blobs-blend-light,--blend-light", a->blend_light,
               "blobs: blend light direction X,Y,Z relative to the viewer (default 1,1,0.35: right and up)")
            ->check(number_list(3))
            ->check(library_check<std::string>([](BlobOptions& b, const std::string& t) {
                parse_numbers(t, 3, &b.blend_light.direction.x);
            }));
        app.add_option("--blobs-blend-strength,--blend-strength", o.blend_light.strength,
                       "blobs: blend light strength")
            ->check(blend_check(&npr::blobs::BlendLight::strength))
            ->capture_default_str();
        app.add_option("--blobs-blend-diffuse,--blend-diffuse", o.blend_light.diffuse,
                       "blobs: blend light diffuse share")
            ->check(blend_check(&npr::blobs::BlendLight::diffuse))
            ->capture_default_str();
        app.add_option("--blobs-blend-ambient,--blend-ambient", o.blend_light.ambient,
                       "blobs: blend light ambient share")
            ->check(blend_check(&npr::blobs::BlendLight::ambient))
            ->capture_default_str();
        app.add_option("--blobs-scene-light,--scene-light", a->scene_light,
                       "blobs: key scene light direction X,Y,Z (world)")
            ->check(number_list(3));
        app.add_option("--blobs-scene-ambient,--scene-ambient", a->scene_ambient,
                       "blobs: scene ambient grey (default 0.3)");
        app.add_option("--blobs-outline-color,--outline-color", a->outline_color,
                       "blobs: outline colour #rrggbb (default black)")
            ->check(color_check());
        app.add_option("--blobs-outline-mix,--outline-mix", o.outline_mix,
                       "blobs: outline = mix(blob colour, outline colour, this)")
            ->check(field_check(&BlobOptions::outline_mix))
            ->capture_default_str();
        app.add_option("--blobs-outline-width,--outline-width", o.outline_width,
                       "blobs: outline width, pixels at a --outline-reference frame (scaled with the image)")
            ->check(field_check(&BlobOptions::outline_width))
            ->capture_default_str();
        app.add_option("--blobs-outline-curve,--outline-curve", a->outline_curve,
                       "blobs: the outline through the shrink-wrapped points: bspline (the paper's, inside "
                       "them) or through-points (passes through them: more leaves inside)")
            ->check(CLI::IsMember({"bspline", "through-points"}))
            ->capture_default_str();
        app.add_option("--blobs-outline-fit,--outline-fit", a->outline_fit,
                       "blobs: paper (the paper's shrink-wrap as it is: about a third of the leaves poke "
                       "out) or leaves (the points move out to the outermost leaf on each ray and the "
                       "outline is pushed out over every leaf pixel: all of the group inside)")
            ->check(CLI::IsMember({"leaves", "paper"}))
            ->capture_default_str();
        app.add_option(
               "--blobs-outline-reference,--outline-reference", o.outline_reference,
               "blobs: frame size (shorter side, pixels) the outline widths are for; a frame of s pixels "
               "draws them s/this as wide (0 = fixed pixels)")
            ->check(field_check(&BlobOptions::outline_reference))
            ->capture_default_str();
        app.add_option("--blobs-outline-wide-width,--outline-wide-width", o.outline_wide_width,
                       "blobs: outline width on the side facing --outline-direction")
            ->check(field_check(&BlobOptions::outline_wide_width))
            ->capture_default_str();
        app.add_option("--blobs-outline-direction,--outline-direction", a->outline_direction,
                       "blobs: screen direction X,Y (y up) of the wide outline (default -1,0: left)")
            ->check(number_list(2));
        app.add_flag("--blobs-silhouettes,--silhouettes", o.silhouettes,
                     "blobs: draw each leaf's silhouette on the detail");
        app.add_option("--blobs-silhouette-tone,--silhouette-tone", o.silhouette_tone,
                       "blobs: silhouette colour -1 black .. 0 leaf average .. 1 white")
            ->check(field_check(&BlobOptions::silhouette_tone))
            ->capture_default_str();
        app.add_option("--blobs-detail,--detail", o.detail,
                       "blobs: detail amount 0..1 (1 = the paper's blend)")
            ->check(field_check(&BlobOptions::detail))
            ->capture_default_str();
        app.add_option("--blobs-texture", a->texture, "blobs: textured parts: both, leaves, branches, none")
            ->check(CLI::IsMember({"both", "leaves", "branches", "none"}))
            ->capture_default_str();
        app.add_option("--blobs-texture-mapping", a->texture_mapping,
                       "blobs: leaf texture stretched over each leaf (leaf) or on every face (face)")
            ->check(CLI::IsMember({"leaf", "face"}))
            ->capture_default_str();
        app.add_option("--blobs-structure-level,--structure-level", o.structure_level,
                       "blobs: structure branches drawn up to this generation (0 = none)")
            ->capture_default_str();
        app.add_flag("--blobs-attach-branches,--attach-branches,!--no-attach-branches", o.attach_branches,
                     "blobs: draw each group's own branches from the structure up to its blob's outline "
                     "(default on; off = the paper's look, where a group's branches are never drawn)")
            ->default_str(o.attach_branches ? "true" : "false"); // --print-scene's value when not given
        app.add_option("--blobs-division-diameter,--division-diameter", a->division_diameter,
                       "blobs: branch diameter below which leaves form a group, in the tree's units "
                       "(default: the preset's; for meshes and L-system files 0.35 of the thickest branch)")
            ->check(positive_number());
    };
    s.configure = [a](scene::Scene& sc) -> Status {
        auto spec = spec_from(*a);
        if (!spec) return spec.error();
        sc.blobs = std::move(*spec);
        return {};
    };
    s.write_passes = [](const std::string& dir, const scene::Scene&, const StillPasses& p,
                        const raster::ImageRGBA8& frame) { return write_passes(dir, p.blobs, frame); };
    return s;
}

} // namespace canopy::cli
