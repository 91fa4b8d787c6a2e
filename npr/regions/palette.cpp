#include "npr/regions/palette.hpp"

#include <array>
#include <string>

namespace canopy::npr::regions {
namespace {

constexpr std::array<PaletteColor, 9> kPaper = {{
    {'A', "Ground Color", {118, 165, 120}},
    {'B', "Under Darkness", {24, 27, 29}},
    {'C', "Inner Area", {3, 72, 68}},
    {'D', "Accent Light", {217, 221, 107}},
    {'E', "Shaded Side", {86, 132, 95}},
    {'F', "Deep Green", {89, 128, 89}},
    {'G', "Accent Shadow", {87, 126, 120}},
    {'H', "Light Side", {107, 171, 136}},
    {'I', "Highlight", {178, 225, 212}},
}};

constexpr std::array<std::string_view, 3> kNames = {"paper", "oil", "watercolor"};

RegionLayer layer(const PaletteColor& c, Contrast k) {
    RegionLayer l;
    l.name = std::string(c.name);
    l.color = c.rgb;
    l.contrast = k;
    return l;
}

RegionOptions paper() {
    RegionOptions o;
    o.base_color = kPaper[0].rgb;
    o.facing_rate = 0.36;
    auto& L = o.layers;
    // B-F: Table 1's SLFs and weights (first SLF W1..W4, second SLF on
    // generation 1); G-I: ours (Table 1 has no columns for them). The
    // contrast points are ours: the table's (as its garbled text reads) let
    // F cover almost every leaf and buried B, C, D and the ground colour
    // (0 % of the foliage each). These clip E-I to smaller areas (§4.3: "the
    // function of contrast controlling is useful for clipping a small area
    // like E-I") and leave each of the nine colours at least 4 % of the
    // default tree's foliage at 512x512 (canopy render --style regions
    // --regions-preset paper --passes DIR prints the shares).
    L.push_back(layer(kPaper[1], {0.45f, 0.40f}));
    L.back().weight(Slf::Spherical, 0.78f, 0.40f, 0.20f, 0.11f).weight(Slf::Age, 0.31f, 0, 0, 0);
    L.push_back(layer(kPaper[2], {0.30f, 0.25f}));
    L.back().weight(Slf::Age, 0.45f, 0.24f, 0.73f, 0.0f).weight(Slf::Centre, 0.6f, 0.3f, 0, 0);
    L.push_back(layer(kPaper[3], {0.82f, 0.86f}));
    L.back().weight(Slf::Spherical, 0.0f, 0.52f, 1.0f, 0.0f).weight(Slf::View, 0.26f, 0, 0, 0);
    L.push_back(layer(kPaper[4], {0.50f, 0.46f}));
    L.back().weight(Slf::Centre, 0.37f, 0.54f, 0.32f, 0.11f).weight(Slf::Age, 0.31f, 0, 0, 0);
    L.push_back(layer(kPaper[5], {0.72f, 0.78f}));
    L.back().weight(Slf::Spherical, 1.0f, 0.0f, 0.0f, 0.10f).weight(Slf::Centre, 0.43f, 0, 0, 0);
    L.push_back(layer(kPaper[6], {0.42f, 0.36f}));
    L.back().weight(Slf::Spherical, 0.3f, 0.5f, 0.2f, 0.0f).weight(Slf::Diffuse, 0.2f, 0, 0, 0);
    L.push_back(layer(kPaper[7], {0.70f, 0.75f}));
    L.back().weight(Slf::Spherical, 0.6f, 0.4f, 0.1f, 0.0f).weight(Slf::Age, 0.3f, 0.1f, 0, 0);
    L.push_back(layer(kPaper[8], {0.84f, 0.9f}));
    L.back().weight(Slf::Spherical, 0.5f, 0.3f, 0.2f, 0.0f).weight(Slf::Age, 0.25f, 0.1f, 0, 0);
    return o;
}

// Four regions (§3.1): base, shaded side, shiny side, highlight; `soft`
// widens every ramp.
RegionOptions four_colour(float soft, double facing) {
    RegionOptions o;
    o.base_color = {76, 122, 88};
    o.facing_rate = facing;
    auto ramp = [soft](float at, bool inverted) {
        return inverted ? Contrast{at + soft, at - soft} : Contrast{at - soft, at + soft};
    };
    RegionLayer dark;
    dark.name = "Inner Darkness";
    dark.color = {28, 64, 56};
    dark.contrast = ramp(0.5f, true);
    dark.weight(Slf::Centre, 0.6f, 0.3f, 0, 0)
        .weight(Slf::Spherical, 0.5f, 0.2f, 0, 0)
        .weight(Slf::Age, 0.2f, 0, 0, 0);
    RegionLayer shiny;
    shiny.name = "Shiny Side";
    shiny.color = {118, 165, 120};
    shiny.contrast = ramp(0.56f, false);
    shiny.weight(Slf::Spherical, 0.7f, 0.4f, 0.15f, 0).weight(Slf::Age, 0.25f, 0, 0, 0);
    RegionLayer high;
    high.name = "Highlight";
    high.color = {190, 222, 160};
    high.contrast = ramp(0.74f, false);
    high.weight(Slf::Spherical, 0.7f, 0.4f, 0.15f, 0).weight(Slf::Age, 0.25f, 0.1f, 0, 0);
    o.layers = {dark, shiny, high};
    return o;
}

} // namespace

std::span<const PaletteColor> paper_palette() {
    return kPaper;
}

std::span<const std::string_view> region_preset_names() {
    return kNames;
}

Result<RegionOptions> region_preset(std::string_view name) {
    if (name == "paper") return paper();
    if (name == "oil") return four_colour(0.004f, 0.36);
    if (name == "watercolor") return four_colour(0.09f, 0.87);
    std::string known;
    for (auto n : kNames) known += (known.empty() ? "" : ", ") + std::string(n);
    return make_error(ErrorKind::InvalidInput,
                      "unknown regions preset '" + std::string(name) + "' (known: " + known + ")");
}

} // namespace canopy::npr::regions
