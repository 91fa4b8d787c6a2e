// rasterize + shade_phong fused tile by tile (see shade.hpp).
#include <algorithm>
#include <cstring>

#include "raster/pipeline.hpp"
#include "raster/shade.hpp"
#include "raster/shade_phong.hpp"

namespace canopy::raster {
namespace {

// Shades each covered tile from its tile buffer into the image with
// shade_phong's own row function; empty tiles get the background.
struct PhongSink final : detail::TileSink {
    const detail::PhongPass* pass;
    ImageRGBA8* out;

    void covered(const detail::TileBuffer& t, int x, int y, int w, int h, int) const override {
        detail::shade_rows(*pass, t.prim, t.b1, t.b2, detail::kTileStride, w, h, out->at(x, y),
                           size_t(out->width) * 4);
    }
    void empty(int x, int y, int w, int h, int) const override {
        uint8_t row[limits::kTileSize * 4];
        for (int j = 0; j < w; ++j) std::memcpy(row + size_t(j) * 4, &pass->background, 4);
        for (int r = 0; r < h; ++r) std::memcpy(out->at(x, y + r), row, size_t(w) * 4);
    }
};

} // namespace

Status render_phong(const ClipMesh& cm, const DrawOptions& draw, const LightSet& lights,
                    const ShadeOptions& opt, ImageRGBA8& out, ThreadPool& pool) {
    const uint64_t total =
        draw.triangles.empty() && cm.mesh ? cm.mesh->triangle_count() : draw.triangles.size();
    DrawOptions d = draw;
    d.barycentrics = true; // shading interpolates with them
    if (total > limits::kBatchTriangles || !cm.status.ok() || cm.mesh == nullptr) {
        GBuffer g;
        if (Status s = rasterize(cm, d, g, pool); !s) return s;
        shade_phong(cm, g, lights, opt, out, pool);
        return {};
    }
    const Rect region = draw.region.width == 0 ? Rect{0, 0, cm.camera.width, cm.camera.height} : draw.region;
    if (region.width > 0 && region.height > 0 && region.width <= limits::kMaxTargetSize &&
        region.height <= limits::kMaxTargetSize && (out.width != region.width || out.height != region.height))
        out = ImageRGBA8(region.width, region.height);
    const detail::PhongPass pass = detail::prepare_phong(cm, lights, opt);
    PhongSink sink;
    sink.pass = &pass;
    sink.out = &out;
    return detail::draw_tiles(cm, d, sink, pool);
}

} // namespace canopy::raster
