#include "io/style_regions_toml.hpp"

#include <string>

#include "io/files.hpp"
#include "io/limits.hpp"
#include "io/toml_values.hpp"

#include "npr/regions/palette.hpp"

namespace canopy::io {
namespace {

using npr::regions::RegionLayer;
using npr::regions::RegionOptions;
using npr::regions::Rgb8;
using npr::regions::Slf;

using toml_values::at;
using toml_values::number;
using toml_values::numbers;
using toml_values::string;

Status integer(const toml::node& n, const std::string& key, int& out) {
    return toml_values::integer(n, key, out, 1000000000);
}

Status colour(const toml::node& n, const std::string& key, Rgb8& out) {
    std::string c;
    if (Status s = string(n, key, c); !s) return at(n, key + ": expected \"#rrggbb\"");
    uint8_t rgb[3];
    if (!toml_values::hex_rgb(c, rgb)) return at(n, key + ": expected \"#rrggbb\", got \"" + c + "\"");
    for (size_t i = 0; i < 3; ++i) out[i] = rgb[i];
    return {};
}

bool slf_of(const std::string& key, Slf& out) {
    for (int s = 0; s < npr::regions::kSlfCount; ++s)
        if (key == npr::regions::slf_name(Slf(s))) {
            out = Slf(s);
            return true;
        }
    return false;
}

Status read_layer(const toml::table& t, const std::string& prefix, RegionLayer& l) {
    for (const auto& [k, node] : t) {
        const std::string key(k.str()), name = prefix + "." + key;
        Status s;
        Slf slf{};
        if (key == "name")
            s = string(node, name, l.name);
        else if (key == "color")
            s = colour(node, name, l.color);
        else if (slf_of(key, slf))
            s = numbers<4>(node, name, l.weights[size_t(slf)].data());
        else if (key == "contrast") {
            float p[2] = {0, 0};
            s = numbers<2>(node, name, p);
            if (s) l.contrast = {p[0], p[1]};
        } else if (key == "opacity")
            s = number(node, name, l.opacity);
        else
            s = at(k.source(), prefix + ": unknown key '" + key +
                                   "' (known: name, color, diffuse, spherical, centre, age, view, "
                                   "contrast, opacity)");
        if (!s) return s;
    }
    return {};
}

} // namespace

Status read_region_options(const toml::table& t, RegionOptions& out) {
    RegionOptions o = out;
    // The preset sets the base colour, layers and facing rate; every other key refines it.
    if (const toml::node* p = t.get("preset")) {
        std::string name;
        if (Status s = string(*p, "regions.preset", name); !s) return s;
        auto preset = npr::regions::region_preset(name);
        if (!preset) return at(*p, "regions.preset: " + preset.error().message);
        o.base_color = preset->base_color;
        o.layers = preset->layers;
        o.facing_rate = preset->facing_rate;
    }
    for (const auto& [k, node] : t) {
        const std::string key(k.str()), name = "regions." + key;
        Status s;
        if (key == "preset")
            continue;
        else if (key == "light_latitude")
            s = number(node, name, o.light_latitude);
        else if (key == "light_longitude")
            s = number(node, name, o.light_longitude);
        else if (key == "world_light") {
            if (!node.is_boolean())
                s = at(node, name + ": expected true or false");
            else
                o.light_relative_to_camera = !*node.value<bool>();
        } else if (key == "facing_rate")
            s = number(node, name, o.facing_rate);
        else if (key == "branches") {
            std::string v;
            s = string(node, name, v);
            if (s) {
                if (v == "palette")
                    o.branches = npr::regions::BranchStyle::Palette;
                else if (v == "photoreal")
                    o.branches = npr::regions::BranchStyle::Photoreal;
                else if (v == "hidden")
                    o.branches = npr::regions::BranchStyle::Hidden;
                else
                    s = at(node,
                           name + ": expected \"palette\", \"photoreal\" or \"hidden\", got \"" + v + "\"");
            }
        } else if (key == "branch_color")
            s = colour(node, name, o.branch_color);
        else if (key == "branch_shade")
            s = number(node, name, o.branch_shade);
        else if (key == "base_color")
            s = colour(node, name, o.base_color);
        else if (key == "background_x")
            s = integer(node, name, o.background_x);
        else if (key == "background_y")
            s = integer(node, name, o.background_y);
        else if (key == "layers") {
            const toml::array* a = node.as_array();
            if (!a) {
                s = at(node, name + ": expected an array of tables ([[regions.layers]])");
            } else {
                o.layers.clear();
                for (size_t i = 0; s && i < a->size(); ++i) {
                    const std::string prefix = name + "[" + std::to_string(i + 1) + "]";
                    const toml::table* lt = (*a)[i].as_table();
                    if (!lt) {
                        s = at((*a)[i], prefix + ": expected a table");
                        break;
                    }
                    RegionLayer l;
                    l.name = "Layer " + std::to_string(i + 1);
                    s = read_layer(*lt, prefix, l);
                    o.layers.push_back(std::move(l));
                }
            }
        } else
            s = at(k.source(), "regions: unknown key '" + key + "'");
        if (!s) return s;
    }
    out = std::move(o);
    return {};
}

Status read_region_file(const std::string& path, RegionOptions& out) {
    auto text = read_text_file(path, limits::kMaxSceneBytes);
    if (!text) return text.error();
    toml::table root;
#if TOML_EXCEPTIONS
    try {
        root = toml::parse(*text, path);
    } catch (const toml::parse_error& e) {
        return make_error(ErrorKind::InvalidInput, std::string(e.description()), path,
                          int(e.source().begin.line), int(e.source().begin.column));
    }
#else
    toml::parse_result r = toml::parse(*text, path);
    if (!r)
        return make_error(ErrorKind::InvalidInput, std::string(r.error().description()), path,
                          int(r.error().source().begin.line), int(r.error().source().begin.column));
    root = std::move(r).table();
#endif
    const toml::table* t = root["regions"].as_table();
    if (!t) return make_error(ErrorKind::InvalidInput, "expected a [regions] table", path);
    return read_region_options(*t, out);
}

} // namespace canopy::io
