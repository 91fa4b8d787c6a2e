// The photoreal style: the tree's mesh under Phong lights, textured.
#include <optional>

#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"
#include "scene/draw.hpp"

namespace canopy::scene {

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

Result<plant::TreeMesh> photo_mesh(const PhotoOptions& options, const plant::TreeModel& tree) {
    plant::MeshOptions mo;
    mo.sides = options.sides;
    mo.leaf_thickness = options.leaf_thickness;
    return plant::mesh_tree(tree, mo);
}

Status draw_photo_into(const PhotoOptions& options, const DrawContext& ctx, raster::ImageRGBA8& out,
                       const plant::TreeMesh* premeshed) {
    std::optional<plant::TreeMesh> tm;
    if (!ctx.mesh && !premeshed) {
        std::optional<plant::TreeMesh>& keep = ctx.cache ? ctx.cache->photo_mesh : tm;
        if (!keep) {
            auto m = photo_mesh(options, *ctx.tree);
            if (!m) return m.error();
            keep = std::move(*m);
        }
        premeshed = &*keep;
    }
    std::optional<raster::ClipMesh> own;
    raster::ClipMesh& cm = ctx.cache ? ctx.cache->clip : own.emplace();
    raster::transform(ctx.mesh ? *ctx.mesh : premeshed->mesh, ctx.camera, *ctx.pool, cm);
    raster::ShadeOptions so;
    so.background = ctx.background;
    raster::DrawOptions draw;
    draw.budget = ctx.budget;
    draw.samples = ctx.samples;
    if (ctx.cache) draw.scratch = &ctx.cache->draw;
    return raster::render_phong(cm, draw, options.lights, so, out, *ctx.pool);
}

Result<raster::ImageRGBA8> draw_photo(const PhotoOptions& options, const DrawContext& ctx,
                                      const plant::TreeMesh* premeshed) {
    raster::ImageRGBA8 img;
    if (Status st = draw_photo_into(options, ctx, img, premeshed); !st) return st.error();
    return img;
}

} // namespace canopy::scene
