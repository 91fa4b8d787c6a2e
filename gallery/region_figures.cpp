// The colour-region figures of `canopy gallery` (gallery/region_figures.hpp).
// The frames are drawn by npr::regions with the options and the camera that
// `canopy render` gives the command line each names; tests/gallery/
// commands_test.cpp runs those lines and holds the figures to their pixels.
#include "gallery/region_figures.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "gallery/landscape.hpp"
#include "gallery/no_throw.hpp"
#include "npr/regions/clusters.hpp"
#include "npr/regions/facing.hpp"
#include "npr/regions/palette.hpp"
#include "npr/regions/render_regions.hpp"
#include "npr/regions/synthesis.hpp"
#include "plant/grow.hpp"
#include "plant/presets.hpp"
#include "raster/dmath.hpp"
#include "raster/gbuffer.hpp"
#include "raster/primitives.hpp"
#include "raster/rasterizer.hpp"
#include "raster/samples.hpp"
#include "raster/shade.hpp"
#include "scene/load_scene.hpp"
#include "scene/render.hpp"
#include "scene/scene.hpp"

namespace canopy::gallery {
namespace {

// The frames as `canopy render` draws them: at the scene's default samples
// per pixel, so each figure is its command's image.
npr::regions::RegionRenderOptions frame_options() {
    npr::regions::RegionRenderOptions ro;
    ro.samples = scene::Scene{}.samples;
    return ro;
}

using npr::regions::RegionLayer;
using npr::regions::RegionOptions;
using npr::regions::Rgb8;
using npr::regions::Slf;

constexpr int kGallerySize = 512;
const uint8_t kCanvas[4] = {238, 233, 220, 255}; // a paper tone under the stills

void on_canvas(raster::ImageRGBA8& img) {
    for (size_t i = 0; i < img.pixels.size(); i += 4) {
        if (img.pixels[i + 3] == 255) continue;
        // A multisampled edge over the canvas, as `canopy render` lays it.
        uint8_t over[4] = {kCanvas[0], kCanvas[1], kCanvas[2], kCanvas[3]};
        raster::blend_over(&img.pixels[i], over);
        std::memcpy(&img.pixels[i], over, 4);
    }
}

// The cluster spheres of one generation, Phong-shaded under the style's
// light (Fig. 5 top): one sphere (centre C, radius R) per cluster.
Result<raster::ImageRGBA8> cluster_spheres(const plant::TreeModel& model, const RegionOptions& o, int level,
                                           const raster::Camera& cam, raster::ThreadPool& pool) {
    const plant::TreeModel faced = npr::regions::face_leaves(model, glm::dvec3(cam.eye), o.facing_rate);
    const plant::Clusters clusters = npr::regions::region_clusters(faced);
    // One material per cluster from a few paint tones, so overlapping spheres stay apart.
    static const glm::vec3 kTones[] = {{0.55f, 0.72f, 0.58f}, {0.80f, 0.70f, 0.45f}, {0.45f, 0.60f, 0.78f},
                                       {0.78f, 0.52f, 0.50f}, {0.62f, 0.55f, 0.78f}, {0.50f, 0.75f, 0.75f},
                                       {0.82f, 0.80f, 0.62f}, {0.60f, 0.66f, 0.42f}};
    raster::Mesh mesh;
    const auto& level_clusters = clusters.levels[size_t(level - 1)];
    for (size_t k = 0; k < level_clusters.size(); ++k) {
        const auto& c = level_clusters[k];
        raster::Mesh sphere = raster::uv_sphere(12, 24, float(c.radius), glm::vec3(c.centre));
        const size_t first = mesh.triangle_count();
        raster::append(mesh, sphere);
        mesh.material_ids.resize(mesh.triangle_count(), 0);
        for (size_t t = first; t < mesh.triangle_count(); ++t) mesh.material_ids[t] = uint16_t(k % 8);
    }
    mesh.materials.resize(8);
    for (size_t k = 0; k < 8; ++k) {
        mesh.materials[k].diffuse = kTones[k];
        mesh.materials[k].specular = glm::vec3(0.25f);
        mesh.materials[k].shininess = 24.0f;
    }
    raster::ClipMesh cm = raster::transform(mesh, cam, pool);
    raster::GBuffer g;
    if (Status s = raster::rasterize(cm, raster::DrawOptions{}, g, pool); !s) return s.error();
    raster::LightSet lights;
    lights.ambient = glm::vec3(0.25f);
    raster::Light key;
    key.vector = glm::vec3(npr::regions::light_direction(o.light_latitude, o.light_longitude,
                                                         o.light_relative_to_camera ? &cam : nullptr));
    key.diffuse = 0.75f;
    key.specular = 0.3f;
    lights.lights = {key};
    raster::ShadeOptions so;
    so.background = glm::vec4(0.0f); // transparent: laid over the tree
    raster::ImageRGBA8 img;
    raster::shade_phong(cm, g, lights, so, img, pool);
    return img;
}

// `over` laid on `under` at `opacity` where it is opaque.
void lay_over(raster::ImageRGBA8& under, const raster::ImageRGBA8& over, float opacity) {
    for (size_t i = 0; i < under.pixels.size() && i < over.pixels.size(); i += 4) {
        const float a = opacity * float(over.pixels[i + 3]) / 255.0f;
        for (size_t k = 0; k < 3; ++k)
            under.pixels[i + k] =
                raster::to_u8((under.pixels[i + k] * (1.0f - a) + over.pixels[i + k] * a) / 255.0f);
    }
}

std::string hex(const Rgb8& c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%02x%02x%02x", c[0], c[1], c[2]);
    return buf;
}

// A swatch strip of the style's paints (the "mapping colours" of Fig. 1's
// lower row): the base, then each layer in order, as wide bands.
raster::ImageRGBA8 swatches(const RegionOptions& o) {
    const int n = int(o.layers.size()) + 1, band = 48;
    raster::ImageRGBA8 img(n * band, 96);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const int k = x / band;
            const Rgb8 c = k == 0 ? o.base_color : o.layers[size_t(k - 1)].color;
            uint8_t* p = img.at(x, y);
            const bool gap = x % band >= band - 4;
            for (int j = 0; j < 3; ++j) p[j] = gap ? kCanvas[j] : c[size_t(j)];
            p[3] = 255;
        }
    return img;
}

Status draw_region_figures(raster::ThreadPool& pool, const FigureSink& sink) {
    const plant::Preset* p = plant::find_preset(plant::kDefaultPreset);
    const plant::Preset* bush_preset = plant::find_preset("bush");
    if (!p || !bush_preset) return make_error(ErrorKind::Internal, "no default or bush preset");
    auto grown = plant::grow_preset(*p);
    if (!grown) return grown.error();
    const plant::TreeModel& tree = grown->model;
    auto bush_grown = plant::grow_preset(*bush_preset);
    if (!bush_grown) return bush_grown.error();
    // Fig. 1's middle tree: the default grammar grown narrower and taller
    // (steeper laterals, longer levels), so the three trees differ.
    std::string narrow_text(p->grammar);
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"#define BA 50", "#define BA 34"},
                                   {"#define LR 0.82", "#define LR 0.88"}}) {
        const size_t at = narrow_text.find(from);
        if (at == std::string::npos) return make_error(ErrorKind::Internal, "broadleaf.l has no " + from);
        narrow_text.replace(at, from.size(), to);
    }
    plant::GrowOptions narrow_opts;
    narrow_opts.turtle = p->turtle;
    auto narrow_grown = plant::grow_tree(narrow_text, "broadleaf-narrow.l", p->view, narrow_opts);
    if (!narrow_grown) return narrow_grown.error();
    // A tree's view from its preset's camera side, turned by `turn` degrees
    // about +y, framing `extra` too (Fig. 5's spheres).
    // Framed as `canopy render` frames a tree (scene::framing_points, the
    // default field of view and margin).
    auto view_of = [&](const plant::TreeModel& m, glm::dvec3 d, double turn,
                       const plant::Bounds* extra = nullptr) {
        std::vector<glm::vec3> pts;
        const float pad = scene::framing_points(m, pts);
        if (extra && !extra->empty)
            for (int k = 0; k < 8; ++k)
                pts.emplace_back(glm::vec3(k & 1 ? extra->max.x : extra->min.x,
                                           k & 2 ? extra->max.y : extra->min.y,
                                           k & 4 ? extra->max.z : extra->min.z));
        glm::dvec3 t = d;
        if (turn != 0.0) { // as `--azimuth` turns the view (scene::load_scene)
            double az, el;
            scene::angles_of(d, az, el);
            t = scene::direction_from(az + turn, el);
        }
        const scene::CameraSpec cs;
        return raster::frame_points(pts, pad, -glm::vec3(t), glm::vec3(0, 1, 0), float(cs.fov), kGallerySize,
                                    kGallerySize, float(cs.margin));
    };
    auto view = [&](double turn) { return view_of(tree, p->camera_direction, turn); };
    const raster::Camera front = view(0.0);
    // Hands one still to the sink: `name` is its file stem, `number` the paper's figure.
    auto write = [&](raster::ImageRGBA8 img, std::string name, std::string number, std::string caption,
                     std::string command = {}, std::vector<Figure::Input> inputs = {}) -> Status {
        Figure fig;
        fig.inputs = std::move(inputs);
        fig.name = std::move(name);
        fig.paper = Paper::Akagi;
        fig.number = std::move(number);
        fig.caption = std::move(caption);
        fig.command = std::move(command);
        fig.images.push_back(std::move(img));
        return sink(std::move(fig));
    };
    auto shot = [&](const RegionOptions& o, const raster::Camera& cam, const std::string& name,
                    const std::string& number, const std::string& caption, const std::string& command,
                    npr::regions::RegionPasses* passes = nullptr) -> Status {
        auto f = npr::regions::render_regions(tree, o, cam, pool, passes, frame_options());
        if (!f) return f.error();
        on_canvas(f->image);
        return write(std::move(f->image), name, number, caption, command);
    };
    // The command of the paper preset's passes, which hold the SLF and mask images.
    const std::string size = std::to_string(kGallerySize) + "x" + std::to_string(kGallerySize);
    auto passes_of = [&](const std::string& preset, const std::string& file) {
        return "canopy render --preset " + preset + " --style regions --regions-preset paper --size " + size +
               " --passes passes/ -o frame.png  # passes/regions_" + file + ".png";
    };
    const std::string canvas = " --background '#eee9dc'";
    auto pass = [](const npr::regions::RegionPasses& ps,
                   const std::string& name) -> const raster::ImageRGBA8* {
        for (const auto& n : ps.images)
            if (n.name == name) return &n.image;
        return nullptr;
    };
#define CANOPY_TRY(expr)                                                                                     \
    do {                                                                                                     \
        if (Status s_ = (expr); !s_) return s_.error();                                                      \
    } while (0)

    auto paper = npr::regions::region_preset("paper");
    if (!paper) return paper.error();

    auto oil = npr::regions::region_preset("oil");
    auto watercolor = npr::regions::region_preset("watercolor");
    if (!oil) return oil.error();
    if (!watercolor) return watercolor.error();

    // Fig. 1: three trees in three styles (their own layer tables), each laid
    // over a painting, at the paper's facing rates (left 0.36, centre 0.87,
    // right 1.0); below, the left result's layers A and B and its paints.
    struct Fig1 {
        const plant::TreeModel* model;
        glm::dvec3 direction;
        const RegionOptions* style;
        double rate;
        Landscape light;
        const char *name, *caption;
        const char *style_flag, *rate_text;
        const char* preset; // the tree's preset; nullptr = grown here
        const char* light_name;
    };
    const Fig1 fig1[] = {
        {&tree, p->camera_direction, &*paper, 0.36, Landscape::Day, "regions_fig1_left",
         "Fig. 1 (left): the default tree, the nine-colour style (Table 2), facing rate 0.36, over a painted "
         "landscape",
         "paper", "0.36", "broadleaf", "day"},
        {&narrow_grown->model, p->camera_direction, &*oil, 0.87, Landscape::Evening, "regions_fig1_centre",
         "Fig. 1 (centre): a narrower tree of the same grammar (BA 34, LR 0.88), the oil style, facing rate "
         "0.87, over an evening landscape",
         "oil", "0.87", nullptr, "evening"},
        {&bush_grown->model, bush_preset->camera_direction, &*watercolor, 1.0, Landscape::Mist,
         "regions_fig1_right",
         "Fig. 1 (right): the bush, the watercolour style, facing rate 1.0, over a misty landscape",
         "watercolor", "1", "bush", "mist"},
    };
    for (const Fig1& f1 : fig1) {
        RegionOptions o = *f1.style;
        o.facing_rate = f1.rate;
        // The painting is the frame's size, as `--painting` makes the
        // output the painting's size (the tree at its centre).
        const raster::ImageRGBA8 painting = paint_landscape(kGallerySize, kGallerySize, f1.light);
        o.background = &painting;
        o.background_x = 0;
        o.background_y = 0;
        npr::regions::RegionPasses ps;
        const bool left = f1.style == &*paper;
        auto f = npr::regions::render_regions(*f1.model, o, view_of(*f1.model, f1.direction, 0.0), pool,
                                              left ? &ps : nullptr, frame_options());
        if (!f) return f.error();
        const std::string painting_file = std::string("landscape_") + f1.light_name + ".png";
        CANOPY_TRY(write(
            std::move(f->image), f1.name, "1", f1.caption,
            f1.preset
                ? "canopy render --preset " + std::string(f1.preset) + " --style regions --regions-preset " +
                      f1.style_flag + " --facing-rate " + f1.rate_text + " --size " + size + " --painting " +
                      painting_file + " -o " + f1.name + ".png"
                : std::string("# the default grammar with #define BA 34 and LR 0.88, the ") + f1.style_flag +
                      " style, --facing-rate " + f1.rate_text + ", over " + painting_file,
            {{painting_file, painting}}));
        if (!left) continue;
        // The lower row: layer B's mask (over A, the ground colour under
        // every leaf) beside the paints, as one figure.
        std::vector<raster::ImageRGBA8> row;
        std::string mask_file;
        for (const auto& n : ps.images)
            if (n.name.rfind("mask_1_", 0) == 0) {
                row.push_back(n.image);
                mask_file = n.name;
            }
        raster::ImageRGBA8 sw = swatches(o);
        row.push_back(std::move(sw));
        CANOPY_TRY(
            write(side_by_side(row), "regions_fig1_lower", "1",
                  "Fig. 1 (lower row): (a) the left result's layer B (" + paper->layers[0].name +
                      "), its mask in grey over A (the ground colour under every leaf); (b) the colours "
                      "mapped, A (ground) then B-I in compositing order",
                  "(a) " + passes_of("broadleaf", mask_file) +
                      " (with --facing-rate 0.36)\n(b) the paints of --regions-preset paper "
                      "(docs/regions.md, Table 2)"));
    }

    // Fig. 3-4: the diffuse SLF, and a layer that paints it.
    {
        RegionOptions o = *paper;
        o.base_color = {40, 70, 52};
        RegionLayer lit;
        lit.name = "Diffuse Light";
        lit.color = {120, 178, 74}; // a leaf green (Fig. 4 maps a green)
        lit.weight(Slf::Diffuse, 1, 0, 0, 0);
        lit.contrast = {0.3f, 0.9f};
        o.layers = {lit};
        npr::regions::RegionPasses ps;
        auto f = npr::regions::render_regions(tree, o, front, pool, &ps, frame_options());
        if (!f) return f.error();
        if (const auto* img = pass(ps, "slf_diffuse"))
            CANOPY_TRY(write(*img, "regions_fig3_diffuse", "3",
                             "Fig. 3: the diffuse SLF (leaf normal . light), grey",
                             passes_of("broadleaf", "slf_diffuse")));
        on_canvas(f->image);
        CANOPY_TRY(write(std::move(f->image), "regions_fig4_diffuse_colour", "4",
                         "Fig. 4: a leaf green mapped to the diffuse SLF (ramp 0.3-0.9) over a dark ground",
                         "canopy render --preset broadleaf --style regions --regions-preset paper --size " +
                             size +
                             " --regions-clear-layers --base-color 284634 --regions-layer "
                             "'Diffuse Light:color=78b24a;diffuse=1,0,0,0;contrast=0.3,0.9'" +
                             canvas + " -o regions_fig4_diffuse_colour.png"));
    }

    // Fig. 5: cluster spheres per generation and the spherical SLF they give.
    {
        npr::regions::RegionPasses ps;
        auto f = npr::regions::render_regions(tree, *paper, front, pool, &ps, frame_options());
        if (!f) return f.error();
        const plant::TreeModel faced =
            npr::regions::face_leaves(tree, glm::dvec3(front.eye), paper->facing_rate);
        const plant::Clusters clusters = npr::regions::region_clusters(faced);
        for (int g = 1; g <= npr::regions::kGenerations; ++g) {
            // Framed to hold the tree and every sphere, the spheres over the tree.
            plant::Bounds spheres;
            for (const auto& c : clusters.levels[size_t(g - 1)]) {
                spheres.add(c.centre - glm::dvec3(c.radius));
                spheres.add(c.centre + glm::dvec3(c.radius));
            }
            const raster::Camera cam = view_of(tree, p->camera_direction, 0.0, &spheres);
            auto under = npr::regions::render_regions(tree, *paper, cam, pool, nullptr, frame_options());
            if (!under) return under.error();
            on_canvas(under->image);
            auto img = cluster_spheres(tree, *paper, g, cam, pool);
            if (!img) return img.error();
            lay_over(under->image, *img, 0.45f);
            const std::string gs = std::to_string(g);
            CANOPY_TRY(
                write(std::move(under->image), "regions_fig5_spheres_g" + gs, "5",
                      "Fig. 5: cluster spheres of generation " + gs +
                          " (centre C, radius R), shaded, over the tree",
                      "# the spheres of npr::regions::region_clusters (generation " + gs +
                          "), shaded and laid at 45 % over the paper-preset frame, framed to hold them"));
            if (const auto* s = pass(ps, "slf_spherical_g" + gs))
                CANOPY_TRY(write(*s, "regions_fig5_spherical_g" + gs, "5",
                                 "Fig. 5: the spherical SLF of generation " + gs + ", grey",
                                 passes_of("broadleaf", "slf_spherical_g" + gs)));
        }
        // Fig. 6: each SLF as grey (generation 2, where clusters show), as
        // one figure of panels.
        std::vector<raster::ImageRGBA8> fig6;
        std::string fig6_commands;
        const char* const fig6_passes[] = {"slf_diffuse", "slf_spherical_g2", "slf_centre_g2", "slf_view_g2"};
        for (const char* n : fig6_passes)
            if (const auto* s = pass(ps, n)) {
                fig6_commands +=
                    std::string("(") + char('a' + fig6.size()) + ") " + passes_of("broadleaf", n) + "\n";
                fig6.push_back(*s);
            }
        {
            // Age on a tree whose leaves have graded path lengths (every leaf of
            // the default tree sits at one of two): the bush, over the whole tree.
            npr::regions::RegionPasses bp;
            auto bf = npr::regions::render_regions(
                bush_grown->model, *paper, view_of(bush_grown->model, bush_preset->camera_direction, 0.0),
                pool, &bp, frame_options());
            if (!bf) return bf.error();
            if (const auto* s = pass(bp, "slf_age_g1")) {
                fig6_commands +=
                    std::string("(") + char('a' + fig6.size()) + ") " + passes_of("bush", "slf_age_g1");
                fig6.push_back(*s);
            }
            CANOPY_TRY(
                write(side_by_side(fig6), "regions_fig6", "6",
                      "Fig. 6: each shading layer function, grey: (a) diffuse, (b) spherical, (c) centre "
                      "distance, (d) view depth, all of generation 2; (e) age, generation 1, on the bush, "
                      "whose leaves have graded path lengths (eq. 7 as printed: light near the root, dark "
                      "far along the branches)",
                      fig6_commands));
        }

        // Fig. 9: the masks of layers B-I and their synthesis over A.
        const auto& pal = npr::regions::paper_palette();
        for (size_t k = 0; k < paper->layers.size(); ++k) {
            const std::string name = "mask_" + std::to_string(k + 1) + "_";
            for (const auto& n : ps.images)
                if (n.name.rfind(name, 0) == 0) {
                    const char id = k + 1 < pal.size() ? pal[k + 1].id : '?';
                    char share[64] = "";
                    if (k + 1 < ps.shares.dominant.size())
                        std::snprintf(share, sizeof share, ", %.1f %% of the foliage",
                                      100.0 * ps.shares.dominant[k + 1]);
                    CANOPY_TRY(
                        write(n.image, "regions_fig9_mask_" + std::string(1, char(id - 'A' + 'a')), "9",
                              std::string("Fig. 9: mask ") + id + " (" + paper->layers[k].name + share + ")",
                              passes_of("broadleaf", n.name)));
                }
        }
        on_canvas(f->image);
        // Each colour's share: the leaves' pixels it dominates.
        std::string shares;
        for (size_t k = 0; k < ps.shares.dominant.size() && k < pal.size(); ++k) {
            char one[32];
            std::snprintf(one, sizeof one, "%s%c %.1f %%", k ? ", " : "", pal[k].id,
                          100.0 * ps.shares.dominant[k]);
            shares += one;
        }
        CANOPY_TRY(write(std::move(f->image), "regions_fig9_synthesis", "9",
                         "Fig. 9: the synthesis, layers B-I over A Ground Color (each colour's share of the "
                         "foliage: " +
                             shares + ")",
                         "canopy render --preset broadleaf --style regions --regions-preset paper --size " +
                             size + canvas + " -o regions_fig9_synthesis.png"));
    }

    // Fig. 7: one region's edge, hard (oil) and soft (watercolour).
    for (int soft = 0; soft < 2; ++soft) {
        RegionOptions o = *paper;
        o.base_color = paper->layers[1].color; // C Inner Area
        RegionLayer l;
        l.name = "Light Side";
        l.color = {178, 225, 212};
        l.weight(Slf::Spherical, 0.7f, 0.4f, 0.15f, 0).weight(Slf::Age, 0.25f, 0, 0, 0);
        l.contrast = soft ? npr::regions::Contrast{0.38f, 0.72f} : npr::regions::Contrast{0.55f, 0.56f};
        o.layers = {l};
        CANOPY_TRY(shot(o, front, soft ? "regions_fig7_soft" : "regions_fig7_hard", "7",
                        soft ? "Fig. 7: soft contrast (points 0.38, 0.72)"
                             : "Fig. 7: hard contrast (points 0.55, 0.56)",
                        "canopy render --preset broadleaf --style regions --regions-preset paper --size " +
                            size + " --regions-clear-layers --base-color " + hex(o.base_color) +
                            " --regions-layer 'Light "
                            "Side:color=b2e1d4;spherical=0.7,0.4,0.15,0;age=0.25,0,0,0;contrast=" +
                            (soft ? "0.38,0.72" : "0.55,0.56") + "'" + canvas + " -o " +
                            (soft ? "regions_fig7_soft" : "regions_fig7_hard") + ".png"));
    }

    // Fig. 10 and 11: Fig. 1's left and right trees from the left, the back
    // and the right, under a light fixed in the world (the front view's), so
    // the back view is lit from behind instead of like the front.
    const std::pair<double, const char*> sides[] = {{-90.0, "left"}, {180.0, "back"}, {90.0, "right"}};
    for (int fig = 10; fig <= 11; ++fig) {
        const Fig1& f1 = fig1[fig == 10 ? 0 : 2];
        RegionOptions o = *f1.style;
        o.facing_rate = f1.rate;
        const raster::Camera at_front = view_of(*f1.model, f1.direction, 0.0);
        const glm::dvec3 l = npr::regions::light_direction(o.light_latitude, o.light_longitude, &at_front);
        o.light_relative_to_camera = false;
        o.light_longitude = dmath::atan2(l.x, l.z) * (180.0 / dmath::kPi);
        for (const auto& [turn, side] : sides) {
            auto f = npr::regions::render_regions(*f1.model, o, view_of(*f1.model, f1.direction, turn), pool,
                                                  nullptr, frame_options());
            if (!f) return f.error();
            on_canvas(f->image);
            // Printed to read back exactly (%.17g).
            double az = 0.0, el = 0.0;
            scene::angles_of(f1.direction, az, el);
            char longitude[40], azimuth[40];
            std::snprintf(longitude, sizeof longitude, "%.17g", o.light_longitude);
            std::snprintf(azimuth, sizeof azimuth, "%.17g", az + turn);
            CANOPY_TRY(write(
                std::move(f->image), "regions_fig" + std::to_string(fig) + "_" + side, std::to_string(fig),
                "Fig. " + std::to_string(fig) + ": Fig. 1's " + (fig == 10 ? "left" : "right") +
                    " tree from the " + side + ", the light fixed in the world",
                "canopy render --preset " + std::string(f1.preset) + " --style regions --regions-preset " +
                    f1.style_flag + " --facing-rate " + f1.rate_text + " --size " + size + " --azimuth " +
                    azimuth + " --world-light --light-longitude " + longitude + canvas + " -o regions_fig" +
                    std::to_string(fig) + "_" + side + ".png"));
        }
    }
    // Not a figure of the paper: why the flat colours want antialiasing.
    // The default tree as `canopy render --style regions` draws it, at one
    // sample per pixel and at four (--samples; raster/samples.hpp): the
    // leaves' edges and the thin twigs, stepped and broken at one sample,
    // come out smooth and whole.
    {
        std::vector<raster::ImageRGBA8> panels;
        std::string commands;
        for (int samples : {1, 4}) {
            scene::Scene sc;
            sc.style = scene::Style::Regions;
            sc.width = sc.height = 384;
            sc.samples = samples;
            auto loaded = scene::load_scene(sc);
            if (!loaded) return loaded.error();
            scene::RenderOptions ro;
            ro.pool = &pool;
            auto img = scene::render(sc, **loaded, ro);
            if (!img) return img.error();
            panels.push_back(std::move(*img));
            const char panel = samples == 1 ? 'a' : 'b';
            commands += std::string(samples == 1 ? "" : "\n") + "(" + panel +
                        ") canopy render --style regions --size 384x384" + " --samples " +
                        std::to_string(samples) + " -o regions_antialiasing_" + panel + ".png";
        }
        CANOPY_TRY(write(side_by_side(panels), "regions_antialiasing", "",
                         "Antialiasing (not a figure of the paper): the flat colours at one sample per pixel "
                         "(a) and at four (b), each triangle shaded once per pixel, the samples averaged in "
                         "integers",
                         commands));
    }
#undef CANOPY_TRY
    return {};
}

} // namespace

Status region_figures(raster::ThreadPool& pool, const FigureSink& sink) {
    return detail::no_throw("the gallery's colour-region figures",
                            [&] { return draw_region_figures(pool, sink); });
}

} // namespace canopy::gallery
