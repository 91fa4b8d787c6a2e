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

Result<raster::ImageRGBA8> draw_photo(const PhotoOptions& options, const DrawContext& ctx,
                                      const plant::TreeMesh* premeshed) {
    std::optional<plant::TreeMesh> tm;
    if (!ctx.mesh && !premeshed) {
        auto m = photo_mesh(options, *ctx.tree);
        if (!m) return m.error();
        tm = std::move(*m);
        premeshed = &*tm;
    }
    raster::ClipMesh cm = raster::transform(ctx.mesh ? *ctx.mesh : premeshed->mesh, ctx.camera, *ctx.pool);
    raster::ImageRGBA8 img;
    raster::ShadeOptions so;
    so.background = ctx.background;
    raster::DrawOptions draw;
    draw.budget = ctx.budget;
    if (Status st = raster::render_phong(cm, draw, options.lights, so, img, *ctx.pool); !st)
        return st.error();
    return img;
}

} // namespace canopy::scene
