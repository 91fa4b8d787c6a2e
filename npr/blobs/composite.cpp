#include "npr/blobs/composite.hpp"

#include <algorithm>
#include <numeric>

namespace canopy::npr::blobs {

std::vector<size_t> painter_order(std::span<const Billboard> billboards) {
    std::vector<size_t> order(billboards.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (billboards[a].depth != billboards[b].depth) return billboards[a].depth > billboards[b].depth;
        return billboards[a].id < billboards[b].id;
    });
    return order;
}

Status draw_structure(const raster::ClipMesh& tree, std::span<const uint32_t> triangles, raster::Rect region,
                      const raster::LightSet& lights, glm::vec4 background, bool scalar_reference,
                      raster::GBuffer& g, raster::ImageRGBA8& frame, raster::ThreadPool& pool,
                      raster::WorkBudget* budget) {
    const int W = tree.camera.width, H = tree.camera.height;
    const uint8_t bg[4] = {raster::to_u8(background.r), raster::to_u8(background.g),
                           raster::to_u8(background.b), raster::to_u8(background.a)};
    // One background row, then whole-row copies (no zero fill first).
    std::vector<uint8_t> row(size_t(std::max(W, 0)) * 4);
    for (size_t i = 0; i < row.size(); i += 4) std::copy(bg, bg + 4, &row[i]);
    frame.width = W;
    frame.height = H;
    frame.pixels.clear();
    frame.pixels.reserve(row.size() * size_t(std::max(H, 0)));
    for (int y = 0; y < H; ++y) frame.pixels.insert(frame.pixels.end(), row.begin(), row.end());
    if (region.width <= 0) return {};
    raster::DrawOptions d;
    d.triangles = triangles;
    d.scalar_reference = scalar_reference;
    d.region = region;
    d.budget = budget;
    if (Status s = raster::rasterize(tree, d, g, pool); !s) return s;
    raster::ShadeOptions so;
    so.background = background;
    so.scalar_reference = scalar_reference;
    raster::ImageRGBA8 part;
    raster::shade_phong(tree, g, lights, so, part, pool);
    for (int y = 0; y < part.height; ++y)
        std::copy_n(part.at(0, y), size_t(part.width) * 4, frame.at(region.x, region.y + y));
    return {};
}

void composite(std::span<const Billboard> billboards, std::span<const size_t> order,
               const raster::GBuffer* structure, raster::ImageRGBA8& frame, raster::ThreadPool& pool) {
    constexpr int kBand = 16;
    const uint32_t bands = uint32_t((frame.height + kBand - 1) / kBand);
    pool.run(bands, [&](uint32_t band, int) {
        const int y0 = int(band) * kBand, y1 = std::min(frame.height, y0 + kBand);
        for (size_t k : order) {
            const Billboard& b = billboards[k];
            const int by0 = std::max(y0, b.region.y), by1 = std::min(y1, b.region.y + b.region.height);
            const bool spans =
                b.span_begin.size() == size_t(b.image.height) && b.span_end.size() == size_t(b.image.height);
            for (int y = by0; y < by1; ++y) {
                int bx0 = std::max(0, b.region.x), bx1 = std::min(frame.width, b.region.x + b.region.width);
                if (spans) { // the row's pixels with alpha > 0 lie in its span
                    const size_t r = size_t(y - b.region.y);
                    bx0 = std::max(bx0, b.region.x + b.span_begin[r]);
                    bx1 = std::min(bx1, b.region.x + b.span_end[r]);
                }
                for (int x = bx0; x < bx1; ++x) {
                    const uint8_t* s = b.image.at(x - b.region.x, y - b.region.y);
                    if (s[3] == 0) continue;
                    if (structure) {
                        const int sx = x - structure->origin_x, sy = y - structure->origin_y;
                        if (sx >= 0 && sy >= 0 && sx < structure->width && sy < structure->height &&
                            !(b.depth < structure->depth[structure->index(sx, sy)]))
                            continue;
                    }
                    uint8_t* d = frame.at(x, y);
                    if (s[3] == 255) {
                        std::copy(s, s + 4, d);
                        continue;
                    }
                    const float a = float(s[3]) / 255.0f;
                    for (int c = 0; c < 3; ++c)
                        d[c] = raster::to_u8((float(s[c]) * a + float(d[c]) * (1.0f - a)) / 255.0f);
                    d[3] = raster::to_u8(a + float(d[3]) / 255.0f * (1.0f - a));
                }
            }
        }
    });
}

} // namespace canopy::npr::blobs
