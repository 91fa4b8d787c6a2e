// The colour-region style (Akagi et al.): flat paint regions per leaf from
// the five shading layer functions (npr/regions). Every RegionOptions field
// is reachable from here: a flag, a [regions] key of --regions-file
// (io/style_regions_toml), or a --regions-layer edit.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <toml++/toml.h>

#include "cli/exit_codes.hpp"
#include "cli/options.hpp"
#include "cli/styles.hpp"
#include "core/text.hpp"
#include "io/image_io.hpp"
#include "io/style_regions_toml.hpp"
#include "npr/regions/palette.hpp"
#include "npr/regions/render_regions.hpp"
#include "npr/regions/synthesis.hpp"
#include "plant/presets.hpp"

namespace canopy::cli {
namespace {

using npr::regions::RegionLayer;
using npr::regions::RegionOptions;
using npr::regions::Rgb8;
using npr::regions::Slf;

struct RegionArgs {
    std::string preset = "oil";
    std::string file; // a TOML file with a [regions] table
    std::optional<double> latitude, longitude, facing_rate;
    bool world_light = false;
    std::string branches;     // "" = the preset's / file's
    std::string branch_color; // RRGGBB
    std::optional<float> branch_shade;
    std::string base_color; // RRGGBB
    bool clear_layers = false;
    std::vector<std::string> layer_edits; // LAYER:KEY=VALUE[;KEY=VALUE...]
    std::string painting;                 // background image
    double tree_x = 0.5, tree_y = 0.5, painting_scale = 1.0;
};

Error usage(const std::string& m) {
    return make_error(ErrorKind::InvalidInput, m);
}

// A paint colour: "RRGGBB", "#RRGGBB" or a CSS name, as every colour option.
bool parse_hex(const std::string& text, Rgb8& out) {
    // #rrggbb, rrggbb or a CSS name (cli/options parse_color), opaque only.
    const std::string t = ascii_lower(text);
    if (t == "transparent" || t.size() == 9 || (t.size() == 8 && t[0] != '#')) return false;
    const auto c = parse_color(text);
    if (!c) return false;
    out = {raster::to_u8(c->r), raster::to_u8(c->g), raster::to_u8(c->b)};
    return true;
}

constexpr const char* kLayerHelp =
    "regions: edit a layer, LAYER:KEY=VALUE[;KEY=VALUE...], repeatable. LAYER is a layer's name "
    "(any case) or 1-based number; a new name appends a layer. KEYs: color=RRGGBB, "
    "diffuse|spherical|centre|age|view=W1,W2,W3,W4 (weights per generation), contrast=MIN,MAX, "
    "opacity=A, name=NEW. E.g. --regions-layer \"Highlight:color=FFFFFF;contrast=0.7,0.8\"";

// Applies one --regions-layer edit.
Status edit_layer(const std::string& spec, RegionOptions& o) {
    const std::string flag = "'" + quote_input(spec) + "': ";
    const size_t colon = spec.find(':');
    if (colon == std::string::npos || colon == 0)
        return usage(flag + "expected LAYER:KEY=VALUE[;KEY=VALUE...]");
    const std::string who = spec.substr(0, colon);
    RegionLayer* layer = nullptr;
    if (who.find_first_not_of("0123456789") == std::string::npos) {
        const size_t k = size_t(std::strtoul(who.c_str(), nullptr, 10));
        if (k < 1 || k > o.layers.size())
            return usage(flag + "layer number " + who + " out of range (there are " +
                         std::to_string(o.layers.size()) + " layers)");
        layer = &o.layers[k - 1];
    } else {
        for (auto& l : o.layers)
            if (ascii_lower(l.name) == ascii_lower(who)) layer = &l;
        if (!layer) {
            RegionLayer l;
            l.name = who;
            o.layers.push_back(l);
            layer = &o.layers.back();
        }
    }
    std::string rest = spec.substr(colon + 1);
    size_t pos = 0;
    while (pos <= rest.size()) {
        const size_t end = std::min(rest.find(';', pos), rest.size());
        const std::string item = rest.substr(pos, end - pos);
        pos = end + 1;
        const size_t eq = item.find('=');
        if (eq == std::string::npos)
            return usage(flag + "expected KEY=VALUE, got '" + quote_input(item) + "'");
        const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
        bool known_slf = false;
        for (int s = 0; s < npr::regions::kSlfCount; ++s)
            if (key == npr::regions::slf_name(Slf(s))) {
                known_slf = true;
                if (!parse_numbers(value, 4, layer->weights[size_t(s)].data()))
                    return usage(flag + key + ": expected W1,W2,W3,W4, got '" + quote_input(value) + "'");
            }
        if (known_slf) continue;
        if (key == "color") {
            if (!parse_hex(value, layer->color))
                return usage(flag + "color: expected RRGGBB, #RRGGBB or a CSS colour name, got '" +
                             quote_input(value) + "'");
        } else if (key == "contrast") {
            float p[2];
            if (!parse_numbers(value, 2, p))
                return usage(flag + "contrast: expected MIN,MAX, got '" + quote_input(value) + "'");
            layer->contrast = {p[0], p[1]};
        } else if (key == "opacity") {
            if (!parse_numbers(value, 1, &layer->opacity))
                return usage(flag + "opacity: expected a number, got '" + quote_input(value) + "'");
        } else if (key == "name") {
            if (value.empty()) return usage(flag + "name: must not be empty");
            layer->name = value;
        } else {
            return usage(flag + "unknown key '" + key +
                         "' (known: color, diffuse, spherical, centre, age, view, contrast, opacity, name)");
        }
    }
    return {};
}

// An edit's syntax and values, checked while it is parsed (so a scene
// file's [[regions.layers]] error keeps its location). A layer number names a
// layer of the preset chosen later, so here the edit is tried on a new layer;
// the number itself is checked at render time.
CLI::Validator layer_edit_check() {
    return CLI::Validator(
        [](std::string& spec) -> std::string {
            std::string trial = spec;
            const size_t colon = trial.find(':');
            if (colon != std::string::npos && colon > 0 &&
                trial.substr(0, colon).find_first_not_of("0123456789") == std::string::npos)
                trial = "layer" + trial.substr(colon);
            RegionOptions scratch;
            scratch.layers.clear();
            if (Status st = edit_layer(trial, scratch); !st) {
                // "'TRIAL': what" -> "'SPEC': what"
                return "'" + quote_input(spec) + "'" +
                       st.error().message.substr(quote_input(trial).size() + 2);
            }
            if (Status st = npr::regions::validate_layers(scratch.layers); !st) {
                // "regions: layer 1 ('A'): what": the number is the trial's, not the preset's.
                const std::string& m = st.error().message;
                const size_t k = m.find("): ");
                return "'" + quote_input(spec) + "': " + (k == std::string::npos ? m : m.substr(k + 3));
            }
            return {};
        },
        "");
}

Result<RegionOptions> options_from(const RegionArgs& a) {
    auto o = npr::regions::region_preset(a.preset);
    if (!o) return o.error();
    if (!a.file.empty())
        if (Status s = io::read_region_file(a.file, *o); !s) return s.error();
    if (a.latitude) o->light_latitude = *a.latitude;
    if (a.longitude) o->light_longitude = *a.longitude;
    if (a.world_light) o->light_relative_to_camera = false;
    if (a.facing_rate) o->facing_rate = *a.facing_rate;
    if (!a.branches.empty())
        o->branches = a.branches == "photoreal" ? npr::regions::BranchStyle::Photoreal
                      : a.branches == "hidden"  ? npr::regions::BranchStyle::Hidden
                                                : npr::regions::BranchStyle::Palette;
    if (!a.branch_color.empty() && !parse_hex(a.branch_color, o->branch_color))
        return usage("--branch-color: expected RRGGBB, #RRGGBB or a CSS colour name, got '" +
                     quote_input(a.branch_color) + "'");
    if (a.branch_shade) o->branch_shade = *a.branch_shade;
    if (!a.base_color.empty() && !parse_hex(a.base_color, o->base_color))
        return usage("--base-color: expected RRGGBB, #RRGGBB or a CSS colour name, got '" +
                     quote_input(a.base_color) + "'");
    if (a.clear_layers) o->layers.clear();
    for (const auto& e : a.layer_edits)
        if (Status s = edit_layer(e, *o); !s) {
            Error err = s.error();
            err.message = "--regions-layer " + err.message;
            return err;
        }
    return o;
}

// The region spec of the flags: the preset, the file, the flags' edits, the painting.
Result<scene::RegionsSpec> spec_from(const RegionArgs& a) {
    auto o = options_from(a);
    if (!o) return o.error();
    scene::RegionsSpec spec;
    spec.options = std::move(*o);
    spec.facing_rate_set = a.facing_rate.has_value();
    spec.painting = a.painting;
    spec.painting_scale = a.painting_scale;
    spec.tree_x = a.tree_x;
    spec.tree_y = a.tree_y;
    return spec;
}

Status write_passes(const std::string& dir, const scene::Scene& sc, const StillPasses& still) {
    const npr::regions::RegionPasses& passes = still.regions;
    for (const auto& p : passes.images)
        if (Status st = io::write_png(dir + "/regions_" + p.name + ".png", p.image); !st) return st;
    if (!passes.shares.covers.empty()) {
        // What each paint takes of the foliage (synthesis.hpp paint_shares).
        std::printf(
            "regions: each paint's share of the foliage (of its composite / of the pixels it dominates)\n");
        for (size_t k = 0; k < passes.shares.covers.size(); ++k) {
            const std::string name = k == 0 ? "base colour" : sc.regions.options.layers[k - 1].name;
            std::printf("  %-2zu %-22s %6.2f %% / %6.2f %%\n", k, name.c_str(),
                        100.0 * passes.shares.covers[k], 100.0 * passes.shares.dominant[k]);
        }
    }
    return {};
}

} // namespace

Style regions_style() {
    auto args = std::make_shared<RegionArgs>();
    Style s;
    s.name = "regions";
    s.help = "colour regions (Akagi et al.): flat paint regions from shading layer functions";
    s.kind = scene::Style::Regions;
    s.add_options = [args](CLI::App& app) {
        app.add_option("--regions-preset", args->preset,
                       "regions: the starting style, paper (Table 1-2), oil or watercolor")
            ->check(CLI::IsMember({"paper", "oil", "watercolor"}))
            ->capture_default_str();
        app.add_option("--regions-file", args->file,
                       "regions: TOML file whose [regions] table refines the preset (docs/regions.md); "
                       "the flags below refine it again");
        app.add_option("--regions-light-latitude,--light-latitude", args->latitude,
                       "regions: light degrees above the horizon (default 40)")
            ->check(CLI::Range(-90.0, 90.0));
        app.add_option(
               "--regions-light-longitude,--light-longitude", args->longitude,
               "regions: light degrees around the up axis (0 = behind the viewer, + = right; default 50)")
            ->check(CLI::Range(-360.0, 360.0));
        app.add_flag("--regions-world-light,--world-light", args->world_light,
                     "regions: longitude in world space (0 = +z, 90 = +x) instead of from the camera");
        app.add_option("--regions-facing-rate,--facing-rate", args->facing_rate,
                       "regions: leaves turn toward the camera by this share in [0, 1] (default: the "
                       "preset's; 0 for a mesh)")
            ->check(CLI::Range(0.0, 1.0));
        const CLI::Validator hex(
            [](std::string& t) -> std::string {
                Rgb8 c;
                return parse_hex(t, c)
                           ? std::string()
                           : "expected RRGGBB, #RRGGBB or a CSS colour name, got '" + quote_input(t) + "'";
            },
            "RRGGBB");
        app.add_option("--regions-base-color,--base-color", args->base_color,
                       "regions: the ground colour under every layer, RRGGBB (default: the preset's)")
            ->check(hex);
        app.add_flag("--regions-clear-layers", args->clear_layers,
                     "regions: drop the preset's layers (build your own with --regions-layer)");
        app.add_option("--regions-layer", args->layer_edits, kLayerHelp)->check(layer_edit_check());
        app.add_option("--regions-branches,--branches", args->branches,
                       "regions: palette, photoreal or hidden (default palette)")
            ->check(CLI::IsMember({"palette", "photoreal", "hidden"}));
        app.add_option("--regions-branch-color,--branch-color", args->branch_color,
                       "regions: flat branch colour RRGGBB (default 4A3E32)")
            ->check(hex);
        app.add_option("--regions-branch-shade,--branch-shade", args->branch_shade,
                       "regions: branch colour factor on the side away from the light, [0, 1] (default 0.62)")
            ->check(CLI::Range(0.0, 1.0));
        app.add_option("--regions-painting,--painting", args->painting,
                       "regions: background image (PNG/JPEG) the tree is laid over");
        app.add_option("--regions-painting-scale,--painting-scale", args->painting_scale,
                       "regions: resize the painting by this factor before the tree goes on it")
            ->check(CLI::Range(0.01, 16.0))
            ->capture_default_str();
        app.add_option("--regions-tree-x,--tree-x", args->tree_x,
                       "regions: tree centre across the painting, 0..1")
            ->check(CLI::Range(0.0, 1.0))
            ->capture_default_str();
        app.add_option("--regions-tree-y,--tree-y", args->tree_y,
                       "regions: tree centre down the painting, 0..1")
            ->check(CLI::Range(0.0, 1.0))
            ->capture_default_str();
    };
    s.configure = [args](scene::Scene& sc) -> Status {
        auto spec = spec_from(*args);
        if (!spec) return spec.error();
        sc.regions = std::move(*spec);
        return {};
    };
    s.write_passes = [](const std::string& dir, const scene::Scene& sc, const StillPasses& p,
                        const raster::ImageRGBA8&) { return write_passes(dir, sc, p); };
    return s;
}

} // namespace canopy::cli
