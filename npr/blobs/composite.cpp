#include "npr/blobs/composite.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <optional>

#include "raster/limits.hpp"
#include "raster/samples.hpp"

namespace canopy::npr::blobs {

namespace {

// The structure hides the billboard at (x, y).
bool hidden(const Billboard& b, const raster::GBuffer* structure, int x, int y) {
    if (!structure) return false;
    const int sx = x - structure->origin_x, sy = y - structure->origin_y;
    return sx >= 0 && sy >= 0 && sx < structure->width && sy < structure->height &&
           !(b.depth < structure->depth[structure->index(sx, sy)]);
}

// Billboard `b`'s alpha at frame pixel (x, y) (0 outside it).
float alpha_at(const Billboard& b, int x, int y) {
    const int bx = x - b.region.x, by = y - b.region.y;
    if (bx < 0 || by < 0 || bx >= b.image.width || by >= b.image.height) return 0.0f;
    return float(b.image.at(bx, by)[3]) / 255.0f;
}

// The cross-fade factor of `b` at (x, y).
float fade_factor(std::span<const Billboard> all, const Billboard& b, int x, int y) {
    float f = 1.0f;
    for (const Billboard::FadeUnder& u : b.fade_under)
        if (u.under < all.size()) f *= 1.0f - alpha_at(all[u.under], x, y) * (1.0f - u.s);
    return f;
}

} // namespace

std::vector<size_t> painter_order(std::span<const Billboard> billboards) {
    std::vector<size_t> order;
    painter_order(billboards, order);
    return order;
}

void painter_order(std::span<const Billboard> billboards, std::vector<size_t>& order) {
    order.resize(billboards.size());
    std::iota(order.begin(), order.end(), size_t(0));
    // A stable sort's order, without its buffer: equal keys by index.
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (billboards[a].depth != billboards[b].depth) return billboards[a].depth > billboards[b].depth;
        if (billboards[a].id != billboards[b].id) return billboards[a].id < billboards[b].id;
        return a < b;
    });
}

// A multisampled draw's depth per pixel into `g` (region pixels): the
// nearest of its covered samples, +inf where none is covered.
struct NearestSample final : raster::TileConsumer {
    raster::GBuffer* g = nullptr;
    bool takes_samples() const override { return true; }
    void consume(const raster::TileView& t) const override { // a tile no triangle touched
        for (int y = 0; y < t.height; ++y)
            std::fill_n(&g->depth[g->index(t.x, t.y + y)], t.width, std::numeric_limits<float>::infinity());
    }
    void consume_samples(std::span<const raster::TileView> v) const override {
        for (int y = 0; y < v[0].height; ++y) {
            float* out = &g->depth[g->index(v[0].x, v[0].y + y)];
            for (int x = 0; x < v[0].width; ++x) {
                float d = std::numeric_limits<float>::infinity();
                const size_t i = size_t(y) * v[0].stride + size_t(x);
                for (const raster::TileView& s : v)
                    if (s.prim[i] != 0 && s.depth[i] < d) d = s.depth[i];
                out[x] = d;
            }
        }
    }
};

Status nearest_sample_depth(const raster::ClipMesh& cm, const raster::DrawOptions& d, raster::GBuffer& g,
                            raster::ThreadPool& pool) {
    NearestSample c;
    c.g = &g;
    return raster::rasterize_tiles(cm, d, c, pool);
}

Status render_over_nothing(const raster::ClipMesh& cm, const raster::DrawOptions& d,
                           const raster::LightSet& lights, const raster::ShadeOptions& so, const char* what,
                           raster::ImageRGBA8& out, raster::ThreadPool& pool) {
    const uint64_t n = d.triangles.empty() ? cm.mesh->triangle_count() : d.triangles.size();
    if (n > raster::limits::kBatchTriangles)
        return make_error(ErrorKind::LimitExceeded,
                          std::string("blobs: multisampled ") + what + " take at most " +
                              std::to_string(raster::limits::kBatchTriangles) + " triangles");
    raster::ShadeOptions clear = so;
    clear.background = glm::vec4(0.0f);
    // Sized here, in its kept storage (render_phong would make a new one).
    out.width = d.region.width;
    out.height = d.region.height;
    out.pixels.resize(size_t(d.region.width) * size_t(d.region.height) * 4);
    return raster::render_phong(cm, d, lights, clear, out, pool);
}

Status draw_structure(const raster::ClipMesh& tree, std::span<const uint32_t> triangles, raster::Rect region,
                      const raster::LightSet& lights, glm::vec4 background, bool scalar_reference,
                      raster::GBuffer& g, raster::ImageRGBA8& frame, raster::ThreadPool& pool,
                      raster::WorkBudget* budget, StructureScratch* scratch, int samples,
                      StructureLayer* layer) {
    std::optional<StructureScratch> own;
    StructureScratch& sc = scratch ? *scratch : own.emplace();
    const int W = tree.camera.width, H = tree.camera.height;
    const uint8_t bg[4] = {raster::to_u8(background.r), raster::to_u8(background.g),
                           raster::to_u8(background.b), raster::to_u8(background.a)};
    // One background row, then whole-row copies (no zero fill first).
    std::vector<uint8_t>& row = sc.row;
    row.resize(size_t(std::max(W, 0)) * 4);
    for (size_t i = 0; i < row.size(); i += 4) std::copy(bg, bg + 4, &row[i]);
    frame.width = W;
    frame.height = H;
    frame.pixels.clear();
    frame.pixels.reserve(row.size() * size_t(std::max(H, 0)));
    for (int y = 0; y < H; ++y) frame.pixels.insert(frame.pixels.end(), row.begin(), row.end());
    if (layer) { // nothing yet (its storage kept)
        layer->rect = {};
        layer->image.width = layer->image.height = 0;
        layer->image.pixels.clear();
    }
    if (region.width <= 0) return {};
    raster::DrawOptions d;
    d.triangles = triangles;
    d.scalar_reference = scalar_reference;
    d.region = region;
    d.budget = budget;
    d.scratch = &sc.draw;
    raster::ShadeOptions so;
    so.background = background;
    so.scalar_reference = scalar_reference;
    g.width = region.width;
    g.height = region.height;
    g.origin_x = region.x;
    g.origin_y = region.y;
    g.depth.resize(size_t(region.width) * size_t(region.height)); // every tile writes its own
    g.id.clear();
    g.prim.clear();
    g.b1.clear();
    g.b2.clear();
    if (samples > 1) {
        // The layer (the structure over nothing, its coverage in alpha) and
        // the nearest sample's depth; the frame keeps the background.
        if (!layer) return make_error(ErrorKind::Internal, "draw_structure: samples without a layer");
        d.samples = samples;
        if (Status s = render_over_nothing(tree, d, lights, so, "structure branches", layer->image, pool); !s)
            return s;
        layer->rect = region;
        return nearest_sample_depth(tree, d, g, pool);
    }
    if (triangles.size() > raster::limits::kBatchTriangles) {
        // Too many for one pass of tiles: a G-buffer of the region after all.
        raster::GBuffer full;
        if (Status s = raster::rasterize(tree, d, full, pool); !s) return s;
        raster::ImageRGBA8& part = sc.part;
        raster::shade_phong(tree, full, lights, so, part, pool);
        for (int y = 0; y < part.height; ++y)
            std::copy_n(part.at(0, y), size_t(part.width) * 4, frame.at(region.x, region.y + y));
        g.depth = std::move(full.depth);
        return {};
    }
    // Each tile's colours straight into the frame (the background where
    // nothing is drawn, as the frame already holds) and its depth into `g`.
    struct Merge final : raster::ShadedTileConsumer {
        raster::GBuffer* g;
        raster::ImageRGBA8* frame;
        raster::Rect region;
        void consume(const raster::ShadedTile& t) const override {
            for (int y = 0; y < t.g.height; ++y) {
                float* depth = &g->depth[g->index(t.g.x, t.g.y + y)];
                if (!t.g.prim) {
                    std::fill_n(depth, t.g.width, std::numeric_limits<float>::infinity());
                    continue;
                }
                const size_t row = size_t(y) * t.g.stride;
                std::copy_n(t.g.depth + row, t.g.width, depth);
                std::copy_n(t.rgba + size_t(y) * t.rgba_stride, size_t(t.g.width) * 4,
                            frame->at(region.x + t.g.x, region.y + t.g.y + y));
            }
        }
    } merge;
    merge.g = &g;
    merge.frame = &frame;
    merge.region = region;
    return raster::render_phong_tiles(tree, d, lights, so, merge, pool);
}

void composite(std::span<const Billboard> billboards, std::span<const size_t> order,
               const raster::GBuffer* structure, raster::ImageRGBA8& frame, raster::ThreadPool& pool,
               const StructureLayer* layer) {
    constexpr int kBand = 16;
    const uint32_t bands = uint32_t((frame.height + kBand - 1) / kBand);
    // The layer's pixel at frame (x, y), or nullptr where it draws nothing.
    const auto layer_at = [&](int x, int y) -> const uint8_t* {
        if (!layer) return nullptr;
        const int lx = x - layer->rect.x, ly = y - layer->rect.y;
        if (lx < 0 || ly < 0 || lx >= layer->image.width || ly >= layer->image.height) return nullptr;
        const uint8_t* p = layer->image.at(lx, ly);
        return p[3] != 0 ? p : nullptr;
    };
    pool.run(bands, [&](uint32_t band, int) {
        const int y0 = int(band) * kBand, y1 = std::min(frame.height, y0 + kBand);
        // With a layer, two passes over the billboards: those the structure
        // hides at a pixel, where its layer lets them show; then the layer;
        // then those in front of it. Without one, the hidden are skipped.
        for (int pass = layer ? 0 : 1; pass < 2; ++pass) {
            if (pass == 1 && layer)
                for (int y = std::max(y0, layer->rect.y);
                     y < std::min(y1, layer->rect.y + layer->rect.height); ++y)
                    for (int x = std::max(0, layer->rect.x);
                         x < std::min(frame.width, layer->rect.x + layer->rect.width); ++x)
                        if (const uint8_t* p = layer_at(x, y)) raster::over_straight(p, frame.at(x, y));
            for (size_t k : order) {
                const Billboard& b = billboards[k];
                const int by0 = std::max(y0, b.region.y), by1 = std::min(y1, b.region.y + b.region.height);
                const bool spans = b.span_begin.size() == size_t(b.image.height) &&
                                   b.span_end.size() == size_t(b.image.height);
                for (int y = by0; y < by1; ++y) {
                    int bx0 = std::max(0, b.region.x),
                        bx1 = std::min(frame.width, b.region.x + b.region.width);
                    if (spans) { // the row's pixels with alpha > 0 lie in its span
                        const size_t r = size_t(y - b.region.y);
                        bx0 = std::max(bx0, b.region.x + b.span_begin[r]);
                        bx1 = std::min(bx1, b.region.x + b.span_end[r]);
                    }
                    for (int x = bx0; x < bx1; ++x) {
                        const uint8_t* s = b.image.at(x - b.region.x, y - b.region.y);
                        if (s[3] == 0) continue;
                        const bool under = hidden(b, structure, x, y);
                        if (under != (pass == 0)) continue;
                        if (under) { // shows only where the layer is not opaque
                            const uint8_t* p = layer_at(x, y);
                            if (p && p[3] == 255) continue;
                        }
                        uint8_t* d = frame.at(x, y);
                        float a;
                        if (b.fade_under.empty()) {
                            if (s[3] == 255) {
                                std::copy(s, s + 4, d);
                                continue;
                            }
                            a = float(s[3]) / 255.0f;
                        } else {
                            a = float(s[3]) / 255.0f * fade_factor(billboards, b, x, y);
                        }
                        for (int c = 0; c < 3; ++c)
                            d[c] = raster::to_u8((float(s[c]) * a + float(d[c]) * (1.0f - a)) / 255.0f);
                        d[3] = raster::to_u8(a + float(d[3]) / 255.0f * (1.0f - a));
                    }
                }
            }
        }
    });
}

void trace_composite(std::span<const Billboard> billboards, std::span<const size_t> order,
                     const raster::GBuffer* structure, int width, int height, CompositeTrace& t,
                     raster::ThreadPool& pool) {
    const size_t n = size_t(std::max(width, 0)) * size_t(std::max(height, 0));
    t.width = width;
    t.height = height;
    for (int k = 0; k < 2; ++k) {
        t.owner[k].assign(n, 0);
        t.share[k].assign(n, 0.0f);
    }
    t.depth.assign(n, std::numeric_limits<float>::infinity());
    const uint32_t rows = uint32_t(std::max(height, 0));
    pool.run(rows, [&](uint32_t yy, int) {
        const int y = int(yy);
        for (int x = 0; x < width; ++x) {
            // Up to three layers kept while walking (the third is dropped at the end).
            uint32_t id[3] = {0, 0, 0};
            float w[3] = {0, 0, 0}, dep[3] = {0, 0, 0};
            int m = 0;
            if (structure) {
                const int sx = x - structure->origin_x, sy = y - structure->origin_y;
                if (sx >= 0 && sy >= 0 && sx < structure->width && sy < structure->height) {
                    const float d = structure->depth[structure->index(sx, sy)];
                    if (d < std::numeric_limits<float>::infinity()) {
                        id[0] = kStructureOwner;
                        w[0] = 1.0f;
                        dep[0] = d;
                        m = 1;
                    }
                }
            }
            for (size_t k : order) {
                const Billboard& b = billboards[k];
                float a = alpha_at(b, x, y);
                if (a == 0.0f || hidden(b, structure, x, y)) continue;
                if (!b.fade_under.empty()) a *= fade_factor(billboards, b, x, y);
                for (int i = 0; i < m; ++i) w[i] *= 1.0f - a;
                // Insert by share (descending), keeping at most three.
                int at = m < 3 ? m : 2;
                if (m == 3 && !(a > w[2])) continue;
                id[at] = b.id;
                w[at] = a;
                dep[at] = b.centre_depth;
                m = std::min(m + 1, 3);
                for (int i = at; i > 0 && w[i] > w[i - 1]; --i) {
                    std::swap(id[i], id[i - 1]);
                    std::swap(w[i], w[i - 1]);
                    std::swap(dep[i], dep[i - 1]);
                }
                // Resort after the scaling above (shares only shrank, order kept).
            }
            const size_t i = size_t(y) * size_t(width) + size_t(x);
            for (int k = 0; k < 2 && k < m; ++k) {
                t.owner[k][i] = id[k];
                t.share[k][i] = w[k];
            }
            if (m > 0) t.depth[i] = dep[0];
        }
    });
}

} // namespace canopy::npr::blobs
