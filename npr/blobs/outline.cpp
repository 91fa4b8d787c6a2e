#include "npr/blobs/outline.hpp"

#include <algorithm>
#include <cmath>

#include "npr/common/polygon.hpp"

namespace canopy::npr::blobs {

std::vector<float> outline_widths(std::span<const glm::vec2> polygon, const OutlineStyle& style) {
    std::vector<float> out, edge;
    outline_widths(polygon, style, out, edge);
    return out;
}

void outline_widths(std::span<const glm::vec2> polygon, const OutlineStyle& style, std::vector<float>& out,
                    std::vector<float>& edge) {
    const size_t n = polygon.size();
    edge.assign(n, 0.0f);
    out.assign(n, 0.0f);
    if (n < 2) return;
    // Outward normal: with positive signed_area2 (counter-clockwise as seen
    // on the y-down screen) it is (-dy, dx) / |d|.
    const float sign = signed_area2(polygon) >= 0.0 ? 1.0f : -1.0f;
    for (size_t i = 0; i < n; ++i) {
        const glm::vec2 d = polygon[(i + 1) % n] - polygon[i];
        const float len = std::sqrt(d.x * d.x + d.y * d.y);
        float f = 0.0f;
        if (len > 0.0f) {
            const glm::vec2 nrm = glm::vec2(-d.y, d.x) * (sign / len);
            f = std::max(0.0f, nrm.x * style.direction.x + nrm.y * style.direction.y);
        }
        edge[i] = style.thin + (style.wide - style.thin) * f;
    }
    for (size_t i = 0; i < n; ++i) out[i] = (edge[(i + n - 1) % n] + edge[i]) * 0.5f;
}

namespace detail {

void outline_row_scalar(const OutlineEdge& e, const uint8_t* inside, float* ink, int y, int x0, int x1) {
    const float dx = e.bx - e.ax, dy = e.by - e.ay;
    const float len2 = dx * dx + dy * dy;
    const float inv = len2 > 0.0f ? 1.0f / len2 : 0.0f;
    const float qy = float(y) + 0.5f - e.ay;
    for (int x = x0; x < x1; ++x) {
        const float qx = float(x) + 0.5f - e.ax;
        const float t = std::clamp((qx * dx + qy * dy) * inv, 0.0f, 1.0f);
        const float rx = qx - t * dx, ry = qy - t * dy;
        const float d = std::sqrt(rx * rx + ry * ry);
        const float w = e.wa + (e.wb - e.wa) * t;
        const float c = inside[x] ? std::clamp(w + 0.5f - d, 0.0f, 1.0f) : std::clamp(0.5f - d, 0.0f, 1.0f);
        ink[x] = std::max(ink[x], c);
    }
}

} // namespace detail

void outline_ink(std::span<const glm::vec2> polygon, const std::vector<uint8_t>& inside, int width,
                 int height, const OutlineStyle& style, std::vector<float>& ink, bool scalar_reference,
                 OutlineScratch* scratch) {
    ink.assign(size_t(width) * size_t(height) + 16, 0.0f);
    const size_t n = polygon.size();
    if (n < 2 || width <= 0 || height <= 0) {
        ink.resize(size_t(std::max(width, 0)) * size_t(std::max(height, 0)));
        return;
    }
    OutlineScratch own;
    OutlineScratch& sc = scratch ? *scratch : own;
    std::vector<uint8_t>& in_padded = sc.inside;
    in_padded.assign(inside.size() + 16, 0);
    std::copy(inside.begin(), inside.end(), in_padded.begin());
    std::vector<float>& w = sc.widths;
    outline_widths(polygon, style, w, sc.edge);
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n;
        detail::OutlineEdge e{polygon[i].x, polygon[i].y, polygon[j].x, polygon[j].y, w[i], w[j]};
        const float r = std::max(e.wa, e.wb) + 1.0f;
        const int x0 = std::max(0, int(std::floor(std::min(e.ax, e.bx) - r)));
        const int x1 = std::min(width, int(std::ceil(std::max(e.ax, e.bx) + r)) + 1);
        const int y0 = std::max(0, int(std::floor(std::min(e.ay, e.by) - r)));
        const int y1 = std::min(height, int(std::ceil(std::max(e.ay, e.by) + r)) + 1);
        for (int y = y0; y < y1; ++y) {
            const size_t row = size_t(y) * size_t(width);
            if (scalar_reference)
                detail::outline_row_scalar(e, in_padded.data() + row, ink.data() + row, y, x0, x1);
            else
                detail::outline_row_simd(e, in_padded.data() + row, ink.data() + row, y, x0, x1);
        }
    }
    ink.resize(size_t(width) * size_t(height));
}

} // namespace canopy::npr::blobs
