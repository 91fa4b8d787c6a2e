#include "npr/blobs/billboard.hpp"

#include <algorithm>

namespace canopy::npr::blobs {

void clip_to_outline(const raster::ImageRGBA8& combined, const std::vector<uint8_t>& inside,
                     const std::vector<float>& ink, glm::vec3 ink_colour, raster::ImageRGBA8& out,
                     std::vector<int32_t>* span_begin, std::vector<int32_t>* span_end) {
    const int W = combined.width, H = combined.height;
    // Cleared in place (the pixels not drawn below stay 0): a kept image's
    // storage is reused.
    out.width = W;
    out.height = H;
    out.pixels.assign(size_t(std::max(W, 0)) * size_t(std::max(H, 0)) * 4, 0);
    if (span_begin) span_begin->assign(size_t(std::max(H, 0)), 0);
    if (span_end) span_end->assign(size_t(std::max(H, 0)), 0);
    const float oc[3] = {ink_colour.r, ink_colour.g, ink_colour.b};
    const uint8_t ob[3] = {raster::to_u8(oc[0]), raster::to_u8(oc[1]), raster::to_u8(oc[2])};
    float unit[256]; // float(c) / 255.0f, the same division, done once per value
    for (int c = 0; c < 256; ++c) unit[c] = float(c) / 255.0f;
    // Where no ink falls (most of the inside) the mix is to_u8(unit[c] * 1 +
    // oc * 0): one table lookup per byte, the same value.
    uint8_t plain[256];
    for (int c = 0; c < 256; ++c) plain[c] = raster::to_u8(unit[c] * (1.0f - 0.0f) + 0.0f);
    for (int y = 0; y < H; ++y) {
        int first = W, last = -1; // pixels drawn in this row (a superset of alpha > 0)
        for (int x = 0; x < W; ++x) {
            const size_t i = size_t(y) * size_t(W) + size_t(x);
            const float k = ink[i];
            uint8_t* o = &out.pixels[i * 4];
            if (inside[i]) {
                const uint8_t* c = &combined.pixels[i * 4];
                if (k == 0.0f) {
                    o[0] = plain[c[0]];
                    o[1] = plain[c[1]];
                    o[2] = plain[c[2]];
                } else {
                    for (int ch = 0; ch < 3; ++ch)
                        o[ch] = raster::to_u8(unit[c[ch]] * (1.0f - k) + oc[ch] * k);
                }
                o[3] = 255;
            } else if (k > 0.0f) {
                std::copy(ob, ob + 3, o);
                o[3] = raster::to_u8(k);
            } else {
                continue;
            }
            first = std::min(first, x);
            last = x;
        }
        if (span_begin && span_end && last >= first) {
            (*span_begin)[size_t(y)] = first;
            (*span_end)[size_t(y)] = last + 1;
        }
    }
}

void set_spans(Billboard& b) {
    const int W = b.image.width, H = b.image.height;
    b.span_begin.assign(size_t(std::max(H, 0)), 0);
    b.span_end.assign(size_t(std::max(H, 0)), 0);
    for (int y = 0; y < H; ++y) {
        const uint8_t* row = b.image.at(0, y);
        int x0 = 0, x1 = W;
        while (x0 < W && row[size_t(x0) * 4 + 3] == 0) ++x0;
        while (x1 > x0 && row[size_t(x1 - 1) * 4 + 3] == 0) --x1;
        b.span_begin[size_t(y)] = x0;
        b.span_end[size_t(y)] = x1;
    }
}

} // namespace canopy::npr::blobs
