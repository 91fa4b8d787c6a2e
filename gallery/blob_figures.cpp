// The stills of Dudley & Grimm's figures (gallery/blob_figures.hpp), moved
// from cli/style_blobs.cpp's write_blob_gallery with the same pixels: each
// image once written to DIR/NAME.png is now handed to the sink as NAME.
#include "gallery/blob_figures.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "gallery/no_throw.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "plant/presets.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"

namespace canopy::gallery {
namespace {

using npr::blobs::BlobOptions;

Status still(const FigureSink& sink, std::string name, const char* number, std::string caption,
             raster::ImageRGBA8 image) {
    Figure f;
    f.name = std::move(name);
    f.paper = Paper::DudleyGrimm;
    f.number = number;
    f.caption = std::move(caption);
    f.images.push_back(std::move(image));
    return sink(std::move(f));
}

Status draw_blob_figures(raster::ThreadPool& pool, const FigureSink& sink) {
    constexpr int kSize = 512;
    struct Tree {
        plant::GrownTree grown;
        raster::Camera camera;
        double division;
    };
    auto grow = [&](const char* name) -> Result<Tree> {
        const plant::Preset* p = plant::find_preset(name);
        if (!p) return make_error(ErrorKind::Internal, std::string("no preset ") + name);
        auto g = plant::grow_preset(*p);
        if (!g) return g.error();
        const plant::Bounds b = plant::bounds_of(g->model);
        raster::Camera cam =
            raster::frame_bounds(glm::vec3(b.min), glm::vec3(b.max), -glm::vec3(p->camera_direction),
                                 glm::vec3(0, 1, 0), 35.0f, kSize, kSize, 1.05f);
        return Tree{std::move(g.value()), cam, p->division_diameter};
    };
    auto tree = grow("broadleaf");
    if (!tree) return tree.error();
    auto shot = [&](const Tree& t, BlobOptions o, const std::string& file, const char* number,
                    const std::string& caption, npr::blobs::BlobPasses* passes = nullptr) -> Status {
        o.division_diameter = t.division;
        auto f = npr::blobs::render_blobs(t.grown.model, o, t.camera, pool, passes);
        if (!f) return f.error();
        return still(sink, file, number, caption, std::move(f->image));
    };
    BlobOptions base;
    BlobOptions edges = base;
    edges.silhouettes = true;
    // Fig. 3: the detail pass itself (every group's leaves, photoreal, in
    // painter's order over the trunk), without and with edges, and the
    // textures it uses; not the blended frame.
    auto detail_pass = [&](BlobOptions o, const std::string& file, const std::string& caption) -> Status {
        o.division_diameter = tree->division;
        npr::blobs::BlobPasses ps;
        auto f = npr::blobs::render_blobs(tree->grown.model, o, tree->camera, pool, &ps);
        if (!f) return f.error();
        raster::ImageRGBA8 img = ps.structure;
        if (img.width != f->image.width || img.height != f->image.height)
            img = raster::ImageRGBA8(f->image.width, f->image.height);
        for (const npr::blobs::BlobInfo& b : f->blobs)
            for (const npr::blobs::BlobGroupPasses& g : ps.groups) {
                if (g.id != b.id || g.detail.width != g.region.width || g.detail.height != g.region.height)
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
        return still(sink, file, "3", caption, std::move(img));
    };
    if (Status s = detail_pass(base, "blobs_fig3_edges_off",
                               "Fig. 3: the detail pass, every group's leaves photoreal, without edges");
        !s)
        return s;
    if (Status s =
            detail_pass(edges, "blobs_fig3_edges_on", "Fig. 3: the detail pass with black silhouette edges");
        !s)
        return s;
    {
        BlobOptions o = base;
        o.division_diameter = tree->division;
        auto scene = npr::blobs::build_blob_scene(tree->grown.model, o);
        if (!scene) return scene.error();
        const raster::Mesh& m = scene->mesh.mesh;
        const std::pair<uint16_t, const char*> kinds[] = {{plant::kLeafMaterial, "leaf"},
                                                          {plant::kBarkMaterial, "bark"}};
        for (const auto& [mat, kind] : kinds) {
            if (mat >= m.materials.size()) continue;
            const int t = m.materials[mat].texture;
            if (t < 0 || size_t(t) >= m.textures.size()) continue;
            const raster::Texture& tx = m.textures[size_t(t)];
            raster::ImageRGBA8 img(tx.width, tx.height);
            img.pixels = tx.rgba;
            if (Status st = still(sink, std::string("blobs_fig3_texture_") + kind, "3",
                                  std::string("Fig. 3: the ") + kind + " texture the detail pass uses",
                                  std::move(img));
                !st)
                return st;
        }
    }
    npr::blobs::BlobPasses passes;
    if (Status s = shot(*tree, base, "blobs_fig4_frame", "4", "Fig. 4: the frame the blob stages come from",
                        &passes);
        !s)
        return s;
    if (!passes.groups.empty()) {
        // The largest blob's stages a-h.
        size_t best = 0;
        for (size_t i = 0; i < passes.groups.size(); ++i)
            if (passes.groups[i].region.width * passes.groups[i].region.height >
                passes.groups[best].region.width * passes.groups[best].region.height)
                best = i;
        const auto& g = passes.groups[best];
        // a) the group rendered (Phong under the scene lights, in flat material colours), not its id
        // silhouette; g) is the same leaves photoreal.
        raster::ImageRGBA8 rendered;
        {
            BlobOptions o = base;
            o.division_diameter = tree->division;
            auto scene = npr::blobs::build_blob_scene(tree->grown.model, o);
            if (!scene) return scene.error();
            size_t k = 0;
            while (k < scene->leafy.size() && scene->grouping.groups[scene->leafy[k]].id != g.id) ++k;
            if (k == scene->leafy.size())
                return make_error(ErrorKind::Internal, "gallery: Fig. 4's group is gone");
            raster::Mesh plain = scene->mesh.mesh;
            // Each material in its texture's mean colour (the scene's leaf and bark colours).
            for (size_t mi = 0; mi < plain.materials.size(); ++mi) {
                plain.materials[mi].texture = -1;
                if (mi == plant::kLeafMaterial) plain.materials[mi].diffuse = scene->leaf_colour;
                if (mi == plant::kBarkMaterial) plain.materials[mi].diffuse = scene->bark_colour;
            }
            const raster::ClipMesh cm = raster::transform(plain, tree->camera, pool);
            raster::GBuffer gb;
            if (Status st = npr::blobs::group_render(cm, scene->triangles[k], g.region, gb, pool); !st)
                return st;
            raster::ShadeOptions so;
            so.background = glm::vec4(1.0f, 1.0f, 1.0f, 0.0f);
            raster::shade_phong(cm, gb, o.scene_lights, so, rendered, pool);
        }
        const std::pair<const char*, const raster::ImageRGBA8*> st[] = {
            {"a) render leaf group", &rendered},
            {"b) shrink-wrap in the image plane", &g.shrink},
            {"c) regional centres, screen-aligned mesh", &g.peaks},
            {"d) blob mesh from the side", &g.side},
            {"e) blob mesh, average leaf colour, scene lights", &g.abstract},
            {"f) blob mesh, blend lights (alpha mask)", &g.mask},
            {"g) the leaves, photoreal", &g.detail},
            {"h) final blob billboard", &g.billboard}};
        for (int i = 0; i < 8; ++i) {
            if (Status s = still(sink, std::string("blobs_fig4") + char('a' + i), "4",
                                 std::string("Fig. 4") + st[i].first, *st[i].second);
                !s)
                return s;
        }
    }
    auto bush = grow("bush");
    if (!bush) return bush.error();
    if (Status s = shot(*bush, base, "blobs_fig7_bush", "7", "Fig. 7: bush rendering"); !s) return s;
    for (int n : {10, 20, 30}) {
        BlobOptions o = base;
        o.control_points = n;
        if (Status s = shot(*tree, o, "blobs_fig8_" + std::to_string(n) + "_points", "8",
                            "Fig. 8: " + std::to_string(n) + " control points");
            !s)
            return s;
    }
    {
        // Fig. 9: the default light (right and up) and its mirror image;
        // the captions give how far apart the two frames are.
        BlobOptions above = base, below = base;
        below.blend_light.direction.x = -above.blend_light.direction.x;
        below.blend_light.direction.y = -above.blend_light.direction.y;
        above.division_diameter = below.division_diameter = tree->division;
        auto a = npr::blobs::render_blobs(tree->grown.model, above, tree->camera, pool);
        if (!a) return a.error();
        auto b = npr::blobs::render_blobs(tree->grown.model, below, tree->camera, pool);
        if (!b) return b.error();
        // Mean |a - b| over R, G, B of the pixels either frame draws (not
        // the background, which the corner pixel shows).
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
        char diff[96];
        std::snprintf(diff, sizeof diff,
                      " (the two differ by %.1f/255 on average over the tree's %zu pixels)",
                      drawn ? sum / double(drawn) : 0.0, drawn);
        if (Status s =
                still(sink, "blobs_fig9_above_right", "9",
                      std::string("Fig. 9a: blend light above and right of the viewer (the default)") + diff,
                      std::move(a->image));
            !s)
            return s;
        if (Status s = still(sink, "blobs_fig9_below_left", "9",
                             std::string("Fig. 9b: blend light below and left of the viewer") + diff,
                             std::move(b->image));
            !s)
            return s;
    }
    const std::pair<float, const char*> tones[] = {
        {-1.0f, "black"}, {0.0f, "the leaf average"}, {1.0f, "white"}};
    for (int i = 0; i < 3; ++i) {
        BlobOptions o = edges;
        o.silhouette_tone = tones[i].first;
        if (i == 2) o.outline_color = glm::vec3(1.0f);
        if (Status s = shot(*tree, o, "blobs_fig10_" + std::to_string(i + 1), "10",
                            std::string("Fig. 10: silhouettes in ") + tones[i].second +
                                (i == 2 ? ", white outline" : ", black outline"));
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
