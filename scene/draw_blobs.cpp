// The blob style (Dudley & Grimm): leaf groups as outlined colour washes
// with photoreal detail showing through, composited with the trunk.
#include <algorithm>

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

Result<npr::blobs::BlobFrame> draw_blobs(const BlobsSpec& spec, const DrawContext& ctx,
                                         npr::blobs::BlobPasses* passes) {
    auto o = blob_options(spec, ctx);
    if (!o) return o.error();
    // A mesh from a file is drawn with its own triangles.
    auto scene = npr::blobs::build_blob_scene(*ctx.tree, *o,
                                              {ctx.mesh, ctx.mesh_triangle_leaf, ctx.mesh_triangle_segment});
    if (!scene) return scene.error();
    return npr::blobs::render_blobs(*scene, *o, ctx.camera, *ctx.pool, passes, ctx.budget);
}

} // namespace canopy::scene
