// The blob style (Dudley & Grimm): leaf groups as outlined colour washes
// with photoreal detail showing through, composited with the trunk.
#include <algorithm>
#include <optional>

#include "scene/draw.hpp"

namespace canopy::scene {

Result<npr::blobs::BlobOptions> blob_options(const BlobsSpec& spec, const DrawContext& ctx) {
    npr::blobs::BlobOptions o = spec.options;
    if (spec.division_diameter)
        o.division_diameter = *spec.division_diameter;
    else if (ctx.division_diameter > 0.0)
        o.division_diameter = ctx.division_diameter;
    o.background = ctx.background;
    if (Status st = npr::blobs::validate_blob_options(o); !st) return st.error();
    // Ink the colour of the page vanishes where the outline runs over it (a
    // white outline on the default white): said, not refused.
    const glm::vec3 bg(o.background);
    const glm::vec3 gap = glm::abs(o.outline_color - bg);
    if (ctx.warn && std::max(o.outline_width, o.outline_wide_width) > 0.0f && o.outline_mix >= 0.5f &&
        o.background.a > 0.0f && std::max({gap.r, gap.g, gap.b}) < 0.1f)
        ctx.warn("--outline-color is the background's colour: the outlines will not show against it (change "
                 "--outline-color or --background)");
    return o;
}

namespace {

// The options and the groups, made once for a scene drawn again (ctx.cache).
Status blob_setup(const BlobsSpec& spec, const DrawContext& ctx, std::optional<npr::blobs::BlobOptions>& o,
                  std::optional<npr::blobs::BlobScene>& scene) {
    if (o && scene) return {};
    auto opt = blob_options(spec, ctx);
    if (!opt) return opt.error();
    // A mesh from a file is drawn with its own triangles.
    auto built = npr::blobs::build_blob_scene(*ctx.tree, *opt,
                                              {ctx.mesh, ctx.mesh_triangle_leaf, ctx.mesh_triangle_segment});
    if (!built) return built.error();
    o = std::move(*opt);
    scene = std::move(*built);
    return {};
}

} // namespace

Result<npr::blobs::BlobFrame> draw_blobs(const BlobsSpec& spec, const DrawContext& ctx,
                                         npr::blobs::BlobPasses* passes) {
    npr::blobs::BlobFrame frame;
    raster::ImageRGBA8 image;
    if (Status s = draw_blobs_into(spec, ctx, frame, image, passes); !s) return s.error();
    frame.image = std::move(image);
    return frame;
}

Status draw_blobs_into(const BlobsSpec& spec, const DrawContext& ctx, npr::blobs::BlobFrame& frame,
                       raster::ImageRGBA8& out, npr::blobs::BlobPasses* passes) {
    std::optional<npr::blobs::BlobOptions> own_options;
    std::optional<npr::blobs::BlobScene> own_scene;
    auto& o = ctx.cache ? ctx.cache->blob_options : own_options;
    auto& scene = ctx.cache ? ctx.cache->blob_scene : own_scene;
    if (Status s = blob_setup(spec, ctx, o, scene); !s) return s;
    npr::blobs::BlobRenderOptions how;
    how.passes = passes;
    how.budget = ctx.budget;
    how.workspace = ctx.cache ? &ctx.cache->blobs : nullptr;
    how.image = &out;
    how.samples = ctx.samples;
    return npr::blobs::render_blobs_into(*scene, *o, ctx.camera, *ctx.pool, frame, how);
}

} // namespace canopy::scene
