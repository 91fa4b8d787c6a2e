// The colour-region style (Akagi et al.): flat paint regions per leaf from
// the five shading layer functions (npr/regions), over the background or a
// painting.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include "io/image_io.hpp"
#include "npr/regions/palette.hpp"
#include "raster/samples.hpp"
#include "scene/draw.hpp"

namespace canopy::scene {
namespace {

// Largest painting side after painting_scale (bounds the output's memory).
constexpr int kMaxPaintingSide = 16384;

// Bilinear resample by `scale` (pixel centres), deterministic plain float.
raster::ImageRGBA8 scaled(const raster::ImageRGBA8& src, double scale) {
    const int w = std::max(1, int(src.width * scale + 0.5)), h = std::max(1, int(src.height * scale + 0.5));
    raster::ImageRGBA8 out(w, h);
    const float sx = float(src.width) / float(w), sy = float(src.height) / float(h);
    for (int y = 0; y < h; ++y) {
        const float fy = std::clamp((float(y) + 0.5f) * sy - 0.5f, 0.0f, float(src.height - 1));
        const int y0 = int(fy), y1 = std::min(y0 + 1, src.height - 1);
        const float ty = fy - float(y0);
        for (int x = 0; x < w; ++x) {
            const float fx = std::clamp((float(x) + 0.5f) * sx - 0.5f, 0.0f, float(src.width - 1));
            const int x0 = int(fx), x1 = std::min(x0 + 1, src.width - 1);
            const float tx = fx - float(x0);
            for (int c = 0; c < 4; ++c) {
                const float top = src.at(x0, y0)[c] * (1 - tx) + src.at(x1, y0)[c] * tx;
                const float bot = src.at(x0, y1)[c] * (1 - tx) + src.at(x1, y1)[c] * tx;
                out.at(x, y)[c] = uint8_t(std::clamp(top * (1 - ty) + bot * ty + 0.5f, 0.0f, 255.0f));
            }
        }
    }
    return out;
}

} // namespace

npr::regions::RegionOptions RegionsSpec::default_region_options() {
    auto o = npr::regions::region_preset("oil");
    return o ? *o : npr::regions::RegionOptions{};
}

Result<npr::regions::RegionFrame> draw_regions(const RegionsSpec& spec, const DrawContext& ctx,
                                               npr::regions::RegionPasses* passes,
                                               const RegionExtras& extras) {
    // The options as drawn, and the painting as read (and scaled): made once
    // for a scene drawn again (ctx.cache), whose copy would allocate.
    std::optional<npr::regions::RegionOptions> own_options;
    std::optional<raster::ImageRGBA8> own_painting;
    auto& options = ctx.cache ? ctx.cache->region_options : own_options;
    auto& painting = ctx.cache ? ctx.cache->painting : own_painting;
    if (!options) {
        npr::regions::RegionOptions o = spec.options;
        if (ctx.mesh && !spec.facing_rate_set) o.facing_rate = 0.0;
        if (spec.painting_image || !spec.painting.empty()) {
            raster::ImageRGBA8 p;
            if (spec.painting_image) {
                p = *spec.painting_image;
            } else {
                auto img = io::read_image(spec.painting);
                if (!img) return img.error();
                p = std::move(*img);
            }
            if (spec.painting_scale != 1.0) {
                if (p.width * spec.painting_scale > kMaxPaintingSide ||
                    p.height * spec.painting_scale > kMaxPaintingSide)
                    return make_error(ErrorKind::InvalidInput,
                                      "--painting-scale: the scaled painting would exceed " +
                                          std::to_string(kMaxPaintingSide) + " pixels a side");
                p = scaled(p, spec.painting_scale);
            }
            painting = std::move(p);
            o.background = &*painting;
            o.background_x = int(spec.tree_x * painting->width) - ctx.camera.width / 2;
            o.background_y = int(spec.tree_y * painting->height) - ctx.camera.height / 2;
        }
        options = std::move(o);
    }
    const npr::regions::RegionOptions& o = *options;
    // A mesh from a file is painted with its own triangles.
    npr::regions::SourceMesh source{ctx.mesh, ctx.mesh_triangle_leaf};
    npr::regions::RegionRenderOptions ro;
    ro.budget = ctx.budget;
    ro.samples = ctx.samples;
    ro.shading_tree = extras.shading_tree;
    ro.gbuffer = extras.gbuffer;
    ro.shading = extras.shading;
    ro.trace_leaves = extras.trace_leaves;
    ro.image = extras.image;
    const auto frame = [&]() -> Result<npr::regions::RegionFrame> {
        if (!ctx.cache || extras.shading_tree || extras.shading)
            return npr::regions::render_regions(*ctx.tree, o, ctx.camera, *ctx.pool, source, passes, ro);
        // A repeated frame of one scene: the geometry (facing, clusters,
        // mesh) is the camera's, made once.
        auto& geo = ctx.cache->region_geometry;
        if (!geo) {
            auto g = npr::regions::prepare_region_geometry(*ctx.tree, o, ctx.camera, source, nullptr, nullptr,
                                                           ctx.pool);
            if (!g) return g.error();
            geo = std::move(*g);
        }
        ro.scratch = &ctx.cache->regions;
        return npr::regions::render_regions(*geo, o, ctx.camera, *ctx.pool, passes, ro);
    };
    auto f = frame();
    if (!f) return f.error();
    if (f->cut_pixels > 0 && ctx.warn && !(extras.warned && extras.warned->exchange(true))) {
        char m[256];
        std::snprintf(m, sizeof m,
                      "--painting: %zu pixels of the tree fall outside the %dx%d painting and are cut off "
                      "(enlarge it with --painting-scale, or place the tree with --tree-x/--tree-y)",
                      f->cut_pixels, painting->width, painting->height);
        ctx.warn(m);
    }
    if (!o.background && ctx.background.a > 0.0f) {
        // The background colour (white unless given, as every style) under the tree.
        const uint8_t bg[4] = {raster::to_u8(ctx.background.r), raster::to_u8(ctx.background.g),
                               raster::to_u8(ctx.background.b), 255};
        auto& px = (extras.image ? *extras.image : f->image).pixels;
        for (size_t i = 0; i < px.size(); i += 4) {
            const uint32_t a = px[i + 3];
            if (a == 255) continue;
            if (a == 0) {
                for (int k = 0; k < 4; ++k) px[i + size_t(k)] = bg[k];
                continue;
            }
            uint8_t over[4] = {bg[0], bg[1], bg[2], bg[3]}; // a multisampled edge over the background
            raster::blend_over(&px[i], over);
            std::memcpy(&px[i], over, 4);
        }
    }
    return f;
}

} // namespace canopy::scene
