#include "npr/blobs/billboard.hpp"

#include <algorithm>

namespace canopy::npr::blobs {

void clip_to_outline(const raster::ImageRGBA8& combined, const std::vector<uint8_t>& inside,
                     const std::vector<float>& ink, glm::vec3 ink_colour, raster::ImageRGBA8& out,
                     std::vector<int32_t>* span_begin, std::vector<int32_t>* span_end, raster::Rect* crop,
                     const std::vector<uint8_t>* cover, int samples) {
    const int W = combined.width, H = combined.height;
    const uint8_t full = uint8_t(samples);
    // Whether pixel i is drawn as inside (or, multisampled, partly).
    const auto in = [&](size_t i) { return cover ? (*cover)[i] != 0 : inside[i] != 0; };
    // The box written: the whole image, or the pixels drawn (inside, or under ink).
    int cx = 0, cy = 0, cw = std::max(W, 0), ch = std::max(H, 0);
    if (crop) {
        int x0 = W, x1 = -1, y0 = H, y1 = -1;
        for (int y = 0; y < H; ++y) {
            const size_t row = size_t(y) * size_t(W);
            int a = 0, b = W;
            while (a < W && !in(row + size_t(a)) && !(ink[row + size_t(a)] > 0.0f)) ++a;
            if (a == W) continue;
            while (b > a && !in(row + size_t(b - 1)) && !(ink[row + size_t(b - 1)] > 0.0f)) --b;
            x0 = std::min(x0, a);
            x1 = std::max(x1, b);
            y0 = std::min(y0, y);
            y1 = y + 1;
        }
        if (x1 < 0) x0 = x1 = y0 = y1 = 0;
        cx = x0;
        cy = y0;
        cw = x1 - x0;
        ch = y1 - y0;
        *crop = raster::Rect{cx, cy, cw, ch};
    }
    // Cleared in place (the pixels not drawn below stay 0): a kept image's
    // storage is reused.
    out.width = cw;
    out.height = ch;
    out.pixels.assign(size_t(cw) * size_t(ch) * 4, 0);
    if (span_begin) span_begin->assign(size_t(ch), 0);
    if (span_end) span_end->assign(size_t(ch), 0);
    const float oc[3] = {ink_colour.r, ink_colour.g, ink_colour.b};
    const uint8_t ob[3] = {raster::to_u8(oc[0]), raster::to_u8(oc[1]), raster::to_u8(oc[2])};
    float unit[256]; // float(c) / 255.0f, the same division, done once per value
    for (int c = 0; c < 256; ++c) unit[c] = float(c) / 255.0f;
    // Where no ink falls (most of the inside) the mix is to_u8(unit[c] * 1 +
    // oc * 0): one table lookup per byte, the same value.
    uint8_t plain[256];
    for (int c = 0; c < 256; ++c) plain[c] = raster::to_u8(unit[c] * (1.0f - 0.0f) + 0.0f);
    for (int oy = 0; oy < ch; ++oy) {
        const int y = cy + oy;
        int first = cw, last = -1; // pixels drawn in this row (a superset of alpha > 0)
        for (int ox = 0; ox < cw; ++ox) {
            const size_t i = size_t(y) * size_t(W) + size_t(cx + ox);
            const float k = ink[i];
            uint8_t* o = &out.pixels[(size_t(oy) * size_t(cw) + size_t(ox)) * 4];
            if (cover && (*cover)[i] != 0 && (*cover)[i] != full) {
                // Partly covered: the ink (alpha k) over the mix at coverage f.
                const float f = float((*cover)[i]) / float(samples);
                const uint8_t* c = &combined.pixels[i * 4];
                const float a = k + f * (1.0f - k);
                for (int chn = 0; chn < 3; ++chn)
                    o[chn] = raster::to_u8((oc[chn] * k + unit[c[chn]] * (f * (1.0f - k))) / a);
                o[3] = raster::to_u8(a);
            } else if (cover ? (*cover)[i] == full : inside[i] != 0) {
                const uint8_t* c = &combined.pixels[i * 4];
                if (k == 0.0f) {
                    o[0] = plain[c[0]];
                    o[1] = plain[c[1]];
                    o[2] = plain[c[2]];
                } else {
                    for (int chn = 0; chn < 3; ++chn)
                        o[chn] = raster::to_u8(unit[c[chn]] * (1.0f - k) + oc[chn] * k);
                }
                o[3] = 255;
            } else if (k > 0.0f) {
                std::copy(ob, ob + 3, o);
                o[3] = raster::to_u8(k);
            } else {
                continue;
            }
            first = std::min(first, ox);
            last = ox;
        }
        if (span_begin && span_end && last >= first) {
            (*span_begin)[size_t(oy)] = first;
            (*span_end)[size_t(oy)] = last + 1;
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
