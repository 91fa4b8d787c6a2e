#include "npr/regions/synthesis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>

#include "npr/regions/limits.hpp"
#include "raster/image.hpp"

namespace canopy::npr::regions {

float layer_value(const RegionLayer& layer, const SlfTable& slfs, size_t leaf) {
    float sum = 0.0f, wsum = 0.0f;
    for (int s = 0; s < kSlfCount; ++s)
        for (int g = 0; g < kGenerations; ++g) {
            float w = layer.weights[size_t(s)][size_t(g)];
            if (w == 0.0f) continue;
            sum += w * slfs.values[size_t(s)][size_t(g)][leaf];
            wsum += w;
        }
    return wsum > 0.0f ? sum / wsum : 0.0f;
}

float layer_mask(const RegionLayer& layer, const SlfTable& slfs, size_t leaf) {
    return apply_contrast(layer_value(layer, slfs, leaf), layer.contrast) * layer.opacity;
}

glm::vec3 composite(Rgb8 base, std::span<const RegionLayer> layers, std::span<const float> masks) {
    glm::vec3 c(base[0] / 255.0f, base[1] / 255.0f, base[2] / 255.0f);
    for (size_t k = 0; k < layers.size() && k < masks.size(); ++k) {
        const float a = masks[k];
        if (a == 0.0f) continue;
        const Rgb8& p = layers[k].color;
        const glm::vec3 col(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f);
        c = glm::vec3(c.x * (1.0f - a) + col.x * a, c.y * (1.0f - a) + col.y * a,
                      c.z * (1.0f - a) + col.z * a);
    }
    return c;
}

uint32_t pack_rgba(glm::vec3 rgb, float alpha) {
    const uint8_t b[4] = {raster::to_u8(rgb.x), raster::to_u8(rgb.y), raster::to_u8(rgb.z),
                          raster::to_u8(alpha)};
    uint32_t v;
    std::memcpy(&v, b, 4);
    return v;
}

uint32_t pack_grey(float v) {
    return pack_rgba(glm::vec3(v), 1.0f);
}

void leaf_colours(const RegionOptions& options, const SlfTable& slfs, std::vector<uint32_t>& out,
                  std::vector<std::vector<float>>* masks_out) {
    // validate_layers bounds the count; beyond it (never validated) the
    // extra layers are left out rather than written past the array.
    const size_t nl = std::min(options.layers.size(), limits::kMaxLayers);
    out.resize(slfs.leaves);
    std::array<float, limits::kMaxLayers> masks{};
    if (masks_out) masks_out->assign(nl, std::vector<float>(slfs.leaves, 0.0f));
    const std::span<const RegionLayer> layers(options.layers.data(), nl);
    for (size_t i = 0; i < slfs.leaves; ++i) {
        for (size_t k = 0; k < nl; ++k) {
            masks[k] = layer_mask(options.layers[k], slfs, i);
            if (masks_out) (*masks_out)[k][i] = masks[k];
        }
        out[i] = pack_rgba(composite(options.base_color, layers, std::span<const float>(masks.data(), nl)));
    }
}

std::vector<uint32_t> leaf_colours(const RegionOptions& options, const SlfTable& slfs,
                                   std::vector<std::vector<float>>* masks_out) {
    std::vector<uint32_t> out;
    leaf_colours(options, slfs, out, masks_out);
    return out;
}

std::vector<uint8_t> dominant_layers(const std::vector<std::vector<float>>& masks, size_t leaves) {
    std::vector<uint8_t> out(leaves, 0);
    for (size_t i = 0; i < leaves; ++i) {
        // From the top layer down: what is left showing through.
        float through = 1.0f, best = -1.0f;
        uint8_t pick = 0;
        for (size_t k = masks.size(); k-- > 0;) {
            const float a = masks[k][i];
            const float share = a * through;
            if (share >= best) {
                best = share;
                pick = uint8_t(k + 1);
            }
            through *= 1.0f - a;
        }
        if (through >= best) pick = 0;
        out[i] = pick;
    }
    return out;
}

PaintShares paint_shares(const std::vector<std::vector<float>>& masks,
                         const std::vector<uint32_t>& leaf_pixels) {
    const size_t paints = masks.size() + 1, nl = leaf_pixels.size();
    PaintShares s;
    s.covers.assign(paints, 0.0);
    s.dominant.assign(paints, 0.0);
    const std::vector<uint8_t> dom = dominant_layers(masks, nl);
    double total = 0.0;
    for (size_t i = 0; i < nl; ++i) {
        const double px = leaf_pixels[i];
        if (px == 0.0) continue;
        total += px;
        double through = 1.0;
        for (size_t k = masks.size(); k-- > 0;) {
            const double a = masks[k][i];
            s.covers[k + 1] += px * a * through;
            through *= 1.0 - a;
        }
        s.covers[0] += px * through;
        s.dominant[dom[i]] += px;
    }
    if (total > 0.0)
        for (size_t k = 0; k < paints; ++k) {
            s.covers[k] /= total;
            s.dominant[k] /= total;
        }
    return s;
}

Status validate_layers(std::span<const RegionLayer> layers) {
    if (layers.size() > limits::kMaxLayers)
        return make_error(ErrorKind::LimitExceeded, "regions: " + std::to_string(layers.size()) +
                                                        " layers, at most " +
                                                        std::to_string(limits::kMaxLayers) + " allowed");
    for (size_t k = 0; k < layers.size(); ++k) {
        const RegionLayer& l = layers[k];
        // Built only for a message: a valid layer costs no allocation.
        const auto where = [&] { return "regions: layer " + std::to_string(k + 1) + " ('" + l.name + "')"; };
        for (int s = 0; s < kSlfCount; ++s)
            for (int g = 0; g < kGenerations; ++g) {
                float w = l.weights[size_t(s)][size_t(g)];
                if (!std::isfinite(w) || w < 0.0f)
                    return make_error(ErrorKind::InvalidInput,
                                      where() + ": " + std::string(slf_name(Slf(s))) + " weight W" +
                                          std::to_string(g + 1) + " must be a finite number >= 0, got " +
                                          std::to_string(w));
            }
        if (!std::isfinite(l.contrast.min_point) || !std::isfinite(l.contrast.max_point))
            return make_error(ErrorKind::InvalidInput, where() + ": contrast points must be finite");
        if (!(l.opacity >= 0.0f && l.opacity <= 1.0f))
            return make_error(ErrorKind::InvalidInput,
                              where() + ": opacity must be in [0, 1], got " + std::to_string(l.opacity));
    }
    return {};
}

} // namespace canopy::npr::regions
