#include "npr/blobs/detail.hpp"

#include <algorithm>

namespace canopy::npr::blobs {

glm::vec3 silhouette_colour(glm::vec3 leaf_average, float tone) {
    tone = std::clamp(tone, -1.0f, 1.0f);
    if (tone < 0.0f) return leaf_average * (1.0f + tone);
    return leaf_average + (glm::vec3(1.0f) - leaf_average) * tone;
}

void draw_silhouettes(const raster::GBuffer& g, const std::vector<plant::MeshElement>& elements,
                      glm::vec3 colour, raster::ImageRGBA8& image) {
    draw_silhouettes(g.prim.data(), g.width, g.height, elements, colour, image);
}

void draw_silhouettes(const uint32_t* prim, int width, int height,
                      const std::vector<plant::MeshElement>& elements, glm::vec3 colour,
                      raster::ImageRGBA8& image) {
    auto leaf_at = [&](int x, int y) -> int64_t {
        if (x < 0 || y < 0 || x >= width || y >= height) return -1;
        const uint32_t p = prim[size_t(y) * size_t(width) + size_t(x)] & ~raster::kBackFaceBit;
        if (p == 0 || p - 1 >= elements.size()) return -1;
        const auto& e = elements[p - 1];
        return int64_t(e.index) * 2 + (e.kind == plant::MeshElement::Leaf ? 1 : 0);
    };
    const uint8_t c[4] = {raster::to_u8(colour.r), raster::to_u8(colour.g), raster::to_u8(colour.b), 255};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int64_t me = leaf_at(x, y);
            if (me < 0) continue;
            if (leaf_at(x - 1, y) != me || leaf_at(x + 1, y) != me || leaf_at(x, y - 1) != me ||
                leaf_at(x, y + 1) != me)
                std::copy(c, c + 4, image.at(x, y));
        }
}

} // namespace canopy::npr::blobs
