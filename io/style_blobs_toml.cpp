#include "io/style_blobs_toml.hpp"

#include <string>

#include "io/toml_values.hpp"

namespace canopy::io {
namespace {

using npr::blobs::BlobOptions;

using toml_values::at;
using toml_values::string;

// The readers' messages name the key as "blobs.KEY".
Status number(const toml::node& n, const std::string& key, double& out) {
    return toml_values::number(n, "blobs." + key, out);
}

Status integer(const toml::node& n, const std::string& key, int& out) {
    return toml_values::integer(n, "blobs." + key, out, 1000000);
}

template <int N>
Status vec(const toml::node& n, const std::string& key, float* out) {
    return toml_values::numbers<N>(n, "blobs." + key, out);
}

} // namespace

Status read_blob_options(const toml::table& t, BlobOptions& o) {
    for (const auto& kv : t) {
        const toml::key& k = kv.first;
        const toml::node& node = kv.second;
        const std::string key(k.str());
        double d = 0;
        Status s;
        auto num = [&](float& f) {
            s = number(node, key, d);
            if (s) f = float(d);
        };
        if (key == "control_points")
            s = integer(node, key, o.control_points);
        else if (key == "shrink_step")
            num(o.shrink_step);
        else if (key == "spline_samples")
            s = integer(node, key, o.spline_samples);
        else if (key == "gaussian_width")
            num(o.gaussian_width);
        else if (key == "blob_height")
            num(o.blob_height);
        else if (key == "blend_light")
            s = vec<3>(node, key, &o.blend_light.direction.x);
        else if (key == "blend_strength")
            num(o.blend_light.strength);
        else if (key == "blend_diffuse")
            num(o.blend_light.diffuse);
        else if (key == "blend_ambient")
            num(o.blend_light.ambient);
        else if (key == "scene_light") {
            glm::vec3 v;
            s = vec<3>(node, key, &v.x);
            if (s && !o.scene_lights.lights.empty()) o.scene_lights.lights[0].vector = v;
        } else if (key == "scene_ambient") {
            float a = 0;
            num(a);
            if (s) o.scene_lights.ambient = glm::vec3(a);
        } else if (key == "outline_color") {
            std::string c;
            s = string(node, "blobs." + key, c);
            uint8_t rgb[3];
            if (s && !toml_values::hex_rgb(c, rgb))
                s = at(node, "blobs.outline_color: expected \"#rrggbb\", got \"" + c + "\"");
            else if (s)
                for (int i = 0; i < 3; ++i) o.outline_color[i] = float(rgb[i]) / 255.0f;
        } else if (key == "outline_mix")
            num(o.outline_mix);
        else if (key == "outline_width")
            num(o.outline_width);
        else if (key == "outline_wide_width")
            num(o.outline_wide_width);
        else if (key == "outline_reference")
            num(o.outline_reference);
        else if (key == "outline_direction")
            s = vec<2>(node, key, &o.outline_direction.x);
        else if (key == "silhouettes") {
            if (!node.is_boolean())
                s = at(node, "blobs.silhouettes: expected true or false");
            else
                o.silhouettes = *node.value<bool>();
        } else if (key == "attach_branches") {
            if (!node.is_boolean())
                s = at(node, "blobs.attach_branches: expected true or false");
            else
                o.attach_branches = *node.value<bool>();
        } else if (key == "silhouette_tone")
            num(o.silhouette_tone);
        else if (key == "detail")
            num(o.detail);
        else if (key == "texture") {
            std::string v;
            s = string(node, "blobs." + key, v);
            if (s) {
                if (v == "both")
                    o.texture_target = npr::blobs::TextureTarget::Both;
                else if (v == "leaves")
                    o.texture_target = npr::blobs::TextureTarget::LeavesOnly;
                else if (v == "branches")
                    o.texture_target = npr::blobs::TextureTarget::BranchesOnly;
                else if (v == "none")
                    o.texture_target = npr::blobs::TextureTarget::None;
                else
                    s = at(node,
                           "blobs.texture: expected \"both\", \"leaves\", \"branches\" or \"none\", got \"" +
                               v + "\"");
            }
        } else if (key == "texture_mapping") {
            std::string v;
            s = string(node, "blobs." + key, v);
            if (s) {
                if (v == "leaf")
                    o.texture_mapping = npr::blobs::TextureMapping::PerLeaf;
                else if (v == "face")
                    o.texture_mapping = npr::blobs::TextureMapping::PerFace;
                else
                    s = at(node, "blobs.texture_mapping: expected \"leaf\" or \"face\", got \"" + v + "\"");
            }
        } else if (key == "outline_curve") {
            std::string v;
            s = string(node, "blobs." + key, v);
            if (s) {
                if (v == "bspline")
                    o.outline_curve = npr::blobs::OutlineCurve::BSpline;
                else if (v == "through-points")
                    o.outline_curve = npr::blobs::OutlineCurve::ThroughPoints;
                else
                    s = at(node, "blobs.outline_curve: expected \"bspline\" or \"through-points\", got \"" +
                                     v + "\"");
            }
        } else if (key == "outline_fit") {
            std::string v;
            s = string(node, "blobs." + key, v);
            if (s) {
                if (v == "leaves")
                    o.outline_fit = npr::blobs::OutlineFit::Leaves;
                else if (v == "paper")
                    o.outline_fit = npr::blobs::OutlineFit::Paper;
                else
                    s = at(node, "blobs.outline_fit: expected \"leaves\" or \"paper\", got \"" + v + "\"");
            }
        } else if (key == "structure_level")
            s = integer(node, key, o.structure_level);
        else if (key == "division_diameter") {
            s = number(node, key, d);
            if (s) o.division_diameter = d;
        } else
            s = at(k.source(), "blobs: unknown key '" + key + "'");
        if (!s) return s;
    }
    return {};
}

} // namespace canopy::io
