// rasterize + shade_phong fused tile by tile (see shade.hpp).
#include <algorithm>
#include <bit>
#include <cstring>
#include <string>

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
    // Multisampled: per row, each pixel's distinct triangles among its
    // samples (in sample order) are shaded once, at the barycentrics of the
    // first sample that holds each, and the resolve averages the samples'
    // colours (empty samples count the background) in integers, rounded
    // (raster::SampleSum: alpha-weighted, so transparent backgrounds work).
    //
    // Sample 0 holds its own triangle first, so the row is shaded from
    // sample 0 straight into the image, as a one-sample tile is: that is
    // the final colour of every pixel whose samples agree (most of them),
    // and the colour of sample 0's triangle (or the background) in the
    // others. Only the other triangles of those are gathered and shaded.
    void covered_samples(const detail::TileBuffer* const* t, int samples, int x, int y, int w, int h,
                         int) const override {
        constexpr int kMax = limits::kTileSize * limits::kMaxSamples;
        uint32_t prim[kMax];
        float b1[kMax], b2[kMax];
        uint32_t count[kMax];
        alignas(64) uint8_t rgba[kMax * 4];
        int first[limits::kTileSize + 1], where[limits::kTileSize];
        uint32_t held0[limits::kTileSize]; // samples holding sample 0's triangle (or nothing)
        uint8_t bg[4];
        std::memcpy(bg, &pass->background, 4);
        for (int r = 0; r < h; ++r) {
            const size_t row = size_t(r) * detail::kTileStride;
            uint8_t* dst = out->at(x, y + r);
            detail::shade_rows(*pass, t[0]->prim + row, t[0]->b1 + row, t[0]->b2 + row, detail::kTileStride,
                               w, 1, dst, size_t(w) * 4);
            // The pixels whose samples differ, found for the whole row at once.
            const uint32_t* p0_row = t[0]->prim + row;
            int n = 0, m = 0;
            for (uint64_t differ = detail::differing_samples(t, samples, row, w); differ != 0;
                 differ &= differ - 1) {
                const int px = std::countr_zero(differ);
                const size_t i = row + size_t(px);
                const uint32_t p0 = p0_row[px];
                where[m] = px;
                first[m] = n;
                uint32_t same = 1;
                for (int k = 1; k < samples; ++k) {
                    const uint32_t p = t[k]->prim[i];
                    if (p == p0) {
                        ++same;
                        continue;
                    }
                    if (p == 0) continue;
                    int e = first[m];
                    while (e < n && prim[e] != p) ++e;
                    if (e < n) {
                        ++count[e];
                        continue;
                    }
                    prim[n] = p;
                    b1[n] = t[k]->b1[i];
                    b2[n] = t[k]->b2[i];
                    count[n] = 1;
                    ++n;
                }
                held0[m] = same;
                ++m;
            }
            if (m == 0) continue;
            first[m] = n;
            if (n > 0) detail::shade_rows(*pass, prim, b1, b2, size_t(n), n, 1, rgba, size_t(n) * 4);
            for (int j = 0; j < m; ++j) {
                uint8_t* px = dst + size_t(where[j]) * 4;
                raster::SampleSum sum;
                // Sample 0's colour as shaded above: its triangle's, or the
                // background's when it is empty (then `held0` counts the
                // empty samples and the rest are all covered).
                sum.add(px, held0[j]);
                uint32_t covered = held0[j];
                for (int e = first[j]; e < first[j + 1]; ++e) {
                    covered += count[e];
                    sum.add(rgba + size_t(e) * 4, count[e]);
                }
                if (p0_row[where[j]] != 0) sum.add(bg, uint32_t(samples) - covered);
                sum.resolve(uint32_t(samples), px);
            }
        }
    }
    void empty(int x, int y, int w, int h, int) const override {
        uint8_t row[limits::kTileSize * 4];
        for (int j = 0; j < w; ++j) std::memcpy(row + size_t(j) * 4, &pass->background, 4);
        for (int r = 0; r < h; ++r) std::memcpy(out->at(x, y + r), row, size_t(w) * 4);
    }
};

// Shades each covered tile into a tile of colours and hands both on.
struct ShadedSink final : detail::TileSink {
    const detail::PhongPass* pass;
    const ShadedTileConsumer* consumer;

    void covered(const detail::TileBuffer& t, int x, int y, int w, int h, int worker) const override {
        alignas(64) uint8_t rgba[limits::kTileSize * limits::kTileSize * 4];
        const size_t stride = size_t(limits::kTileSize) * 4;
        detail::shade_rows(*pass, t.prim, t.b1, t.b2, detail::kTileStride, w, h, rgba, stride);
        ShadedTile v;
        v.g.x = x;
        v.g.y = y;
        v.g.width = w;
        v.g.height = h;
        v.g.stride = detail::kTileStride;
        v.g.depth = t.depth;
        v.g.id = t.id;
        v.g.prim = t.prim;
        v.g.b1 = t.b1;
        v.g.b2 = t.b2;
        v.g.worker = worker;
        v.rgba = rgba;
        v.rgba_stride = stride;
        consumer->consume(v);
    }
    void empty(int x, int y, int w, int h, int worker) const override {
        ShadedTile v;
        v.g.x = x;
        v.g.y = y;
        v.g.width = w;
        v.g.height = h;
        v.g.worker = worker;
        consumer->consume(v);
    }
};

} // namespace

Status render_phong_tiles(const ClipMesh& cm, const DrawOptions& draw, const LightSet& lights,
                          const ShadeOptions& opt, const ShadedTileConsumer& consumer, ThreadPool& pool) {
    const uint64_t total =
        draw.triangles.empty() && cm.mesh ? cm.mesh->triangle_count() : draw.triangles.size();
    if (total > limits::kBatchTriangles)
        return make_error(ErrorKind::LimitExceeded, "render_phong_tiles: more triangles than one batch");
    if (draw.samples != 1)
        return make_error(ErrorKind::InvalidInput, "render_phong_tiles: one sample per pixel only");
    if (!cm.status.ok()) return cm.status;
    if (cm.mesh == nullptr) return make_error(ErrorKind::Internal, "render_phong_tiles: no mesh");
    DrawOptions d = draw;
    d.barycentrics = true; // shading interpolates with them
    const detail::PhongPass pass = detail::prepare_phong(cm, lights, opt);
    ShadedSink sink;
    sink.pass = &pass;
    sink.consumer = &consumer;
    return detail::draw_tiles(cm, d, sink, pool);
}

Status render_phong(const ClipMesh& cm, const DrawOptions& draw, const LightSet& lights,
                    const ShadeOptions& opt, ImageRGBA8& out, ThreadPool& pool) {
    const uint64_t total =
        draw.triangles.empty() && cm.mesh ? cm.mesh->triangle_count() : draw.triangles.size();
    DrawOptions d = draw;
    d.barycentrics = true; // shading interpolates with them
    if (total > limits::kBatchTriangles || !cm.status.ok() || cm.mesh == nullptr) {
        if (draw.samples != 1 && total > limits::kBatchTriangles)
            return make_error(ErrorKind::LimitExceeded, "render_phong: multisampling takes at most " +
                                                            std::to_string(limits::kBatchTriangles) +
                                                            " triangles (one batch), not " +
                                                            std::to_string(total));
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
