// The stills of Dudley & Grimm's figures (gallery/blob_figures.hpp). Every
// frame is drawn through scene::render from a scene::Scene, as `canopy
// render` draws it (the same framing, the same defaults), and carries the
// command line that makes the same pixels; a stage image names the
// `--passes` file it is. A figure the paper prints as panels (a), (b), ...
// is one image of its panels side by side, one command per panel.
#include "gallery/blob_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gallery/no_throw.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "plant/presets.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"
#include "scene/load_scene.hpp"
#include "scene/render.hpp"

namespace canopy::gallery {
namespace {

constexpr int kSize = 512;

// A blob frame of a preset, and the flags that give the same scene to
// `canopy render` (after the preset, style and size).
struct Shot {
    scene::Scene scene;
    std::string flags;
};

Shot shot_of(const char* preset) {
    Shot s;
    s.scene.tree.preset = preset;
    s.scene.style = scene::Style::Blobs;
    s.scene.width = s.scene.height = kSize;
    s.flags = std::string("--preset ") + preset + " --style blobs --size " + std::to_string(kSize) + "x" +
              std::to_string(kSize);
    return s;
}

std::string command(const Shot& s, const std::string& file) {
    return "canopy render " + s.flags + " -o " + file + ".png";
}

std::string passes_command(const Shot& s, const std::string& how) {
    return "canopy render " + s.flags + " --passes passes/ -o frame.png  # " + how;
}

struct Drawn {
    std::unique_ptr<scene::LoadedScene> loaded;
    raster::ImageRGBA8 image;
};

Result<Drawn> draw(const Shot& s, raster::ThreadPool& pool, npr::blobs::BlobPasses* passes = nullptr) {
    auto loaded = scene::load_scene(s.scene);
    if (!loaded) return loaded.error();
    scene::RenderOptions ro;
    ro.pool = &pool;
    ro.blob_passes = passes;
    auto image = scene::render(s.scene, **loaded, ro);
    if (!image) return image.error();
    return Drawn{std::move(loaded.value()), std::move(image.value())};
}

Status still(const FigureSink& sink, std::string name, const char* number, std::string caption,
             std::string command, raster::ImageRGBA8 image) {
    Figure f;
    f.name = std::move(name);
    f.paper = Paper::DudleyGrimm;
    f.number = number;
    f.caption = std::move(caption);
    f.command = std::move(command);
    f.images.push_back(std::move(image));
    return sink(std::move(f));
}

// One figure of panels: each shot drawn, side by side, one command line each.
Status panels(raster::ThreadPool& pool, const FigureSink& sink, const std::string& name, const char* number,
              const std::string& caption, const std::vector<Shot>& shots,
              std::vector<raster::ImageRGBA8>* images = nullptr) {
    std::vector<raster::ImageRGBA8> own;
    std::vector<raster::ImageRGBA8>& drawn = images ? *images : own;
    drawn.clear();
    std::string commands;
    for (size_t i = 0; i < shots.size(); ++i) {
        auto d = draw(shots[i], pool);
        if (!d) return d.error();
        drawn.push_back(std::move(d->image));
        if (i) commands += "\n";
        commands += std::string("(") + char('a' + i) + ") " +
                    command(shots[i], name + "_" + std::string(1, char('a' + i)));
    }
    return still(sink, name, number, caption, commands, side_by_side(drawn));
}

Status draw_blob_figures(raster::ThreadPool& pool, const FigureSink& sink) {
    const Shot tree = shot_of("broadleaf");
    Shot edges = tree;
    edges.scene.blobs.options.silhouettes = true;
    edges.flags += " --silhouettes";

    // Fig. 3, as the paper prints it: the textures used (left), the detail
    // pass without edges (centre) and with them (right). The detail pass is
    // every group's leaves photoreal (the --passes g_detail images), laid
    // over the trunk in painter's order; not the blended frame.
    {
        std::vector<raster::ImageRGBA8> parts;
        {
            npr::blobs::BlobOptions o = tree.scene.blobs.options;
            auto loaded = scene::load_scene(tree.scene);
            if (!loaded) return loaded.error();
            o.division_diameter = (*loaded)->draw().division_diameter;
            auto bs = npr::blobs::build_blob_scene((*loaded)->tree(), o);
            if (!bs) return bs.error();
            const raster::Mesh& m = bs->mesh.mesh;
            // The leaf texture above the bark texture, in one panel.
            std::vector<const raster::Texture*> tex;
            for (uint16_t mat : {plant::kLeafMaterial, plant::kBarkMaterial}) {
                if (mat >= m.materials.size()) continue;
                const int t = m.materials[mat].texture;
                if (t >= 0 && size_t(t) < m.textures.size()) tex.push_back(&m.textures[size_t(t)]);
            }
            int w = 0, h = 0;
            for (const raster::Texture* t : tex) {
                w = std::max(w, t->width);
                h += t->height + (h ? 8 : 0);
            }
            raster::ImageRGBA8 panel(std::max(w, 1), std::max(h, 1));
            std::fill(panel.pixels.begin(), panel.pixels.end(), uint8_t(255));
            int y0 = 0;
            for (const raster::Texture* t : tex) {
                for (int y = 0; y < t->height; ++y)
                    std::memcpy(panel.at(0, y0 + y), &t->rgba[size_t(y) * size_t(t->width) * 4],
                                size_t(t->width) * 4);
                y0 += t->height + 8;
            }
            parts.push_back(std::move(panel));
        }
        // One sample per pixel: the detail passes are laid over the trunk
        // where they are not the white they are flattened on, which an
        // antialiased edge would blur into a pale rim.
        Shot one = tree, one_edges = edges;
        for (Shot* s : {&one, &one_edges}) {
            s->scene.samples = 1;
            s->flags += " --samples 1";
        }
        for (const Shot* s : {static_cast<const Shot*>(&one), static_cast<const Shot*>(&one_edges)}) {
            // Drawn by the blob style itself, for its frame's blob list:
            // the painter's order the detail images are laid down in.
            auto loaded = scene::load_scene(s->scene);
            if (!loaded) return loaded.error();
            npr::blobs::BlobOptions o = s->scene.blobs.options;
            o.division_diameter = (*loaded)->draw().division_diameter;
            o.background = s->scene.background;
            npr::blobs::BlobPasses ps;
            auto f = npr::blobs::render_blobs((*loaded)->tree(), o, (*loaded)->camera, pool, &ps);
            if (!f) return f.error();
            raster::ImageRGBA8 img = ps.structure;
            if (img.width != f->image.width || img.height != f->image.height)
                img = raster::ImageRGBA8(f->image.width, f->image.height);
            for (const npr::blobs::BlobInfo& bi : f->blobs)
                for (const npr::blobs::BlobGroupPasses& g : ps.groups) {
                    if (g.id != bi.id || g.detail.width != g.region.width ||
                        g.detail.height != g.region.height)
                        continue;
                    for (int y = 0; y < g.region.height; ++y)
                        for (int x = 0; x < g.region.width; ++x) {
                            const int fx = g.region.x + x, fy = g.region.y + y;
                            if (fx < 0 || fy < 0 || fx >= img.width || fy >= img.height) continue;
                            // The pass is flattened on white for viewing: pure white is no leaf.
                            const uint8_t* sp = g.detail.at(x, y);
                            if (sp[0] == 255 && sp[1] == 255 && sp[2] == 255) continue;
                            std::memcpy(img.at(fx, fy), sp, 4);
                        }
                }
            parts.push_back(std::move(img));
        }
        const std::string how = "every passes/blob*_g_detail.png over passes/structure.png, back to front";
        if (Status s = still(sink, "blobs_fig3", "3",
                             "Fig. 3: (left) the leaf and bark textures the detail pass uses; (centre) the "
                             "detail pass, every group's leaves photoreal, without edges; (right) with "
                             "black silhouette edges",
                             "(a) the built-in textures: the detail pass samples them (plant/texture)\n(b) " +
                                 passes_command(one, how) + "\n(c) " + passes_command(one_edges, how),
                             side_by_side(parts));
            !s)
            return s;
    }

    // Fig. 4: the frame, then the largest blob's stages a-h.
    npr::blobs::BlobPasses passes;
    auto frame = draw(tree, pool, &passes);
    if (!frame) return frame.error();
    if (Status s = still(sink, "blobs_fig4_frame", "4", "Fig. 4: the frame the blob stages come from",
                         command(tree, "blobs_fig4_frame"), frame->image);
        !s)
        return s;
    if (!passes.groups.empty()) {
        size_t best = 0;
        for (size_t i = 0; i < passes.groups.size(); ++i)
            if (passes.groups[i].region.width * passes.groups[i].region.height >
                passes.groups[best].region.width * passes.groups[best].region.height)
                best = i;
        const auto& g = passes.groups[best];
        char id[16];
        std::snprintf(id, sizeof id, "blob%03u", g.id);
        const struct {
            const char* caption;
            const raster::ImageRGBA8* image;
            const char* file; // in the passes folder
        } st[] = {{"a) render leaf group", &g.group, "a_group"},
                  {"b) shrink-wrap in the image plane", &g.shrink, "b_shrink_wrap"},
                  {"c) regional centres, screen-aligned mesh", &g.peaks, "c_peaks"},
                  {"d) blob mesh from the side", &g.side, "d_side"},
                  {"e) blob mesh, average leaf colour, scene lights", &g.abstract, "e_abstract"},
                  {"f) blob mesh, blend lights (alpha mask)", &g.mask, "f_mask"},
                  {"g) the leaves, photoreal", &g.detail, "g_detail"},
                  {"h) final blob billboard", &g.billboard, "h_billboard"}};
        for (int i = 0; i < 8; ++i) {
            const std::string how = std::string("passes/") + id + "_" + st[i].file + ".png";
            if (Status s =
                    still(sink, std::string("blobs_fig4") + char('a' + i), "4",
                          std::string("Fig. 4") + st[i].caption, passes_command(tree, how), *st[i].image);
                !s)
                return s;
        }
    }

    // Fig. 7: the bush.
    {
        const Shot bush = shot_of("bush");
        auto f = draw(bush, pool);
        if (!f) return f.error();
        if (Status s = still(sink, "blobs_fig7_bush", "7", "Fig. 7: bush rendering",
                             command(bush, "blobs_fig7_bush"), std::move(f->image));
            !s)
            return s;
    }

    // Fig. 8: (a) 10, (b) 20 (the default), (c) 30 control points.
    {
        std::vector<Shot> shots;
        for (int n : {10, 20, 30}) {
            Shot s = tree;
            s.scene.blobs.options.control_points = n;
            s.flags += " --control-points " + std::to_string(n);
            shots.push_back(std::move(s));
        }
        if (Status s = panels(pool, sink, "blobs_fig8", "8",
                              "Fig. 8: the number of control points in the outlines: (a) 10, (b) 20 (the "
                              "default), (c) 30",
                              shots);
            !s)
            return s;
    }

    // Fig. 9: (a) the default blend light (right and up of the viewer) and
    // (b) its mirror image; the caption gives how far apart the two are.
    {
        Shot above = tree, below = tree;
        const glm::vec3 d = above.scene.blobs.options.blend_light.direction;
        below.scene.blobs.options.blend_light.direction = glm::vec3(-d.x, -d.y, d.z);
        char flag[96];
        std::snprintf(flag, sizeof flag, " --blend-light=%g,%g,%g", double(-d.x), double(-d.y), double(d.z));
        below.flags += flag;
        std::vector<raster::ImageRGBA8> two;
        // Mean |a - b| over R, G, B of the pixels either frame draws (not
        // the background, which the corner pixel shows).
        auto a = draw(above, pool);
        if (!a) return a.error();
        auto b = draw(below, pool);
        if (!b) return b.error();
        double sum = 0.0;
        size_t drawn = 0;
        const auto& pa = a->image.pixels;
        const auto& pb = b->image.pixels;
        const auto background = [&](const std::vector<uint8_t>& p, size_t i) {
            return std::memcmp(&p[i], &pa[0], 4) == 0;
        };
        for (size_t i = 0; i < pa.size(); i += 4) {
            if (background(pa, i) && background(pb, i)) continue;
            ++drawn;
            for (size_t c = 0; c < 3; ++c) sum += std::abs(int(pa[i + c]) - int(pb[i + c])) / 3.0;
        }
        char diff[128];
        std::snprintf(diff, sizeof diff,
                      " (the two differ by %.1f/255 on average over the tree's %zu pixels)",
                      drawn ? sum / double(drawn) : 0.0, drawn);
        two.push_back(std::move(a->image));
        two.push_back(std::move(b->image));
        if (Status s =
                still(sink, "blobs_fig9", "9",
                      std::string("Fig. 9: the blending light (a) above and to the right of the viewer (the "
                                  "default), (b) below and to the left") +
                          diff,
                      "(a) " + command(above, "blobs_fig9_a") + "\n(b) " + command(below, "blobs_fig9_b"),
                      side_by_side(two));
            !s)
            return s;
    }

    // Fig. 10: three silhouette styles.
    {
        std::vector<Shot> shots;
        const std::pair<float, const char*> tones[] = {{-1.0f, "-1"}, {0.0f, "0"}, {1.0f, "1"}};
        for (int i = 0; i < 3; ++i) {
            Shot s = edges;
            s.scene.blobs.options.silhouette_tone = tones[i].first;
            s.flags += std::string(" --silhouette-tone ") + tones[i].second;
            if (i == 2) {
                // White ink on a white page would not show: a blue-grey page.
                s.scene.blobs.options.outline_color = glm::vec3(1.0f);
                s.scene.background =
                    glm::vec4(float(0x9f) / 255.0f, float(0xb4) / 255.0f, float(0xc8) / 255.0f, 1.0f);
                s.flags += " --outline-color white --background '#9fb4c8'";
            }
            shots.push_back(std::move(s));
        }
        if (Status s = panels(pool, sink, "blobs_fig10", "10",
                              "Fig. 10: the silhouette style: edges in (a) black, (b) the leaf average, both "
                              "with black outlines, (c) white with a white outline, on a blue-grey page",
                              shots);
            !s)
            return s;
    }
    return {};
}

} // namespace

Status blob_figures(raster::ThreadPool& pool, const FigureSink& sink) {
    return detail::no_throw("the gallery's blob figures", [&] { return draw_blob_figures(pool, sink); });
}

} // namespace canopy::gallery
