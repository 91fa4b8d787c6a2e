#include "npr/blobs/blend_mask.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "raster/image.hpp"

namespace canopy::npr::blobs {

raster::LightSet blend_lights(const BlendLight& light, const raster::Camera& camera) {
    raster::LightSet ls;
    ls.ambient = glm::vec3(light.ambient * light.strength);
    raster::Light l;
    l.kind = raster::Light::Kind::Directional;
    // View space -> world: the transpose of the view rotation.
    const glm::mat3 rot = glm::transpose(glm::mat3(camera.view));
    l.vector = rot * light.direction;
    l.color = glm::vec3(light.strength);
    l.diffuse = light.diffuse;
    l.specular = 0.0f;
    ls.lights.push_back(l);
    return ls;
}

namespace {

// A light with what does not change over the pixels worked out once (the
// same float operations as per pixel, so the same values).
struct PreparedLight {
    bool point = false;
    glm::vec3 d{0.0f};  // directional: the vector toward the light
    float len = 0.0f;   // directional: its length
    glm::vec3 dc{0.0f}; // diffuse share times colour, per channel
};

struct PreparedSet {
    glm::vec3 ambient{0.0f};
    std::vector<PreparedLight> lights;
};

float length3(glm::vec3 d) {
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

PreparedSet prepare(const raster::LightSet& ls) {
    PreparedSet p;
    p.ambient = ls.ambient;
    for (const raster::Light& l : ls.lights) {
        PreparedLight q;
        q.point = l.kind == raster::Light::Kind::Point;
        q.d = l.vector;
        q.len = length3(l.vector);
        for (int c = 0; c < 3; ++c) q.dc[c] = l.diffuse * l.color[c];
        p.lights.push_back(q);
    }
    return p;
}

// sum over channels `channels` of ambient + sum_l diffuse_l * colour_l * max(0, n . l)
template <int Channels>
void light_terms(const PreparedSet& ls, glm::vec3 n, glm::vec3 p, float* sum) {
    for (int c = 0; c < Channels; ++c) sum[c] = ls.ambient[c];
    for (const PreparedLight& l : ls.lights) {
        glm::vec3 d = l.d;
        float len = l.len;
        if (l.point) {
            d = l.d - p;
            len = length3(d);
        }
        if (!(len > 0.0f)) continue;
        const float nl = (n.x * d.x + n.y * d.y + n.z * d.z) / len;
        if (nl > 0.0f)
            for (int c = 0; c < Channels; ++c) sum[c] += l.dc[c] * nl;
    }
}

void reshape(raster::ImageRGBA8& im, int w, int h) {
    im.width = w;
    im.height = h;
    im.pixels.resize(size_t(w) * size_t(h) * 4);
}

} // namespace

void shade_wash_and_mask(const raster::Mesh& blob, const raster::GBuffer& g, glm::vec3 colour,
                         const raster::LightSet& scene, const raster::LightSet& blend,
                         raster::ImageRGBA8& wash, raster::ImageRGBA8& mask, const uint8_t* only) {
    reshape(wash, g.width, g.height);
    reshape(mask, g.width, g.height);
    const PreparedSet sl = prepare(scene), bl = prepare(blend);
    const uint8_t bg[4] = {raster::to_u8(colour.r), raster::to_u8(colour.g), raster::to_u8(colour.b), 255};
    const size_t n = size_t(g.width) * size_t(g.height);
    const size_t tris = blob.triangle_count();
    for (size_t i = 0; i < n; ++i) {
        uint8_t* w = &wash.pixels[i * 4];
        uint8_t* m = &mask.pixels[i * 4];
        const uint32_t prim = g.prim[i];
        const uint32_t t = (prim & ~raster::kBackFaceBit) - 1u;
        if (prim == 0 || t >= tris || (only && !only[i])) {
            std::copy(bg, bg + 4, w);
            std::fill(m, m + 4, uint8_t(255));
            continue;
        }
        const uint32_t* v = &blob.indices[size_t(t) * 3];
        const float b1 = g.b1[i], b2 = g.b2[i], b0 = 1.0f - b1 - b2;
        glm::vec3 nn = blob.normals[v[0]] * b0 + blob.normals[v[1]] * b1 + blob.normals[v[2]] * b2;
        const float len = std::sqrt(nn.x * nn.x + nn.y * nn.y + nn.z * nn.z);
        nn = len > 0.0f ? nn / len : glm::vec3(0.0f, 0.0f, 1.0f);
        if (prim & raster::kBackFaceBit) nn = -nn;
        const glm::vec3 p = blob.positions[v[0]] * b0 + blob.positions[v[1]] * b1 + blob.positions[v[2]] * b2;
        float lw[3], lm[1];
        light_terms<3>(sl, nn, p, lw);
        light_terms<1>(bl, nn, p, lm);
        for (int c = 0; c < 3; ++c) w[c] = raster::to_u8(colour[c] * lw[c]);
        w[3] = 255;
        const uint8_t a = raster::to_u8(lm[0]);
        m[0] = m[1] = m[2] = a;
        m[3] = 255;
    }
}

void combine_scalar(const uint8_t* abstract, const uint8_t* mask, const uint8_t* detail, float amount,
                    uint8_t* out, size_t bytes) {
    const float k = 1.0f / 255.0f;
    for (size_t i = 0; i < bytes; ++i) {
        const float a = 1.0f - amount * (1.0f - float(mask[i]) * k);
        out[i] = raster::to_u8(float(abstract[i]) * k * a + float(detail[i]) * k * (1.0f - a));
    }
}

} // namespace canopy::npr::blobs
