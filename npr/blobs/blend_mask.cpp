#include "npr/blobs/blend_mask.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "raster/image.hpp"

namespace canopy::npr::blobs {

raster::LightSet blend_lights(const BlendLight& light, const raster::Camera& camera) {
    raster::LightSet ls;
    blend_lights(light, camera, ls);
    return ls;
}

void blend_lights(const BlendLight& light, const raster::Camera& camera, raster::LightSet& ls) {
    ls.lights.clear();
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
}

namespace detail {

namespace {
float length3(float x, float y, float z) {
    return std::sqrt(x * x + y * y + z * z);
}
} // namespace

WashLights prepare_wash_lights(const raster::LightSet& set) {
    WashLights p;
    prepare_wash_lights(set, p);
    return p;
}

void prepare_wash_lights(const raster::LightSet& set, WashLights& p) {
    p.lights.clear();
    for (int c = 0; c < 3; ++c) p.ambient[c] = set.ambient[c];
    for (const raster::Light& l : set.lights) {
        WashLight q;
        q.point = l.kind == raster::Light::Kind::Point;
        q.x = l.vector.x;
        q.y = l.vector.y;
        q.z = l.vector.z;
        q.len = length3(q.x, q.y, q.z);
        for (int c = 0; c < 3; ++c) q.dc[c] = l.diffuse * l.color[c];
        p.lights.push_back(q);
    }
}

namespace {
template <int Channels>
void light_terms(const WashLights& ls, float nx, float ny, float nz, float px, float py, float pz,
                 float* sum) {
    for (int c = 0; c < Channels; ++c) sum[c] = ls.ambient[c];
    for (const WashLight& l : ls.lights) {
        float dx = l.x, dy = l.y, dz = l.z, len = l.len;
        if (l.point) {
            dx = l.x - px;
            dy = l.y - py;
            dz = l.z - pz;
            len = length3(dx, dy, dz);
        }
        if (!(len > 0.0f)) continue;
        const float nl = (nx * dx + ny * dy + nz * dz) / len;
        if (nl > 0.0f)
            for (int c = 0; c < Channels; ++c) sum[c] += l.dc[c] * nl;
    }
}
} // namespace

void wash_row_scalar(const WashLights& scene, const WashLights& blend, glm::vec3 colour, const WashRow& row,
                     int n) {
    for (int i = 0; i < n; ++i) {
        float nx = row.nx[i], ny = row.ny[i], nz = row.nz[i];
        const float len = length3(nx, ny, nz);
        if (len > 0.0f) {
            nx = nx / len;
            ny = ny / len;
            nz = nz / len;
        } else {
            nx = 0.0f;
            ny = 0.0f;
            nz = 1.0f;
        }
        nx = nx * row.s[i];
        ny = ny * row.s[i];
        nz = nz * row.s[i];
        float lw[3], lm[1];
        light_terms<3>(scene, nx, ny, nz, row.px[i], row.py[i], row.pz[i], lw);
        light_terms<1>(blend, nx, ny, nz, row.px[i], row.py[i], row.pz[i], lm);
        row.r[i] = raster::to_u8(colour.r * lw[0]);
        row.g[i] = raster::to_u8(colour.g * lw[1]);
        row.b[i] = raster::to_u8(colour.b * lw[2]);
        row.a[i] = raster::to_u8(lm[0]);
    }
}

} // namespace detail

namespace {
void reshape(raster::ImageRGBA8& im, int w, int h) {
    im.width = w;
    im.height = h;
    im.pixels.resize(size_t(w) * size_t(h) * 4);
}
} // namespace

void shade_wash_and_mask(const raster::Mesh& blob, const raster::GBuffer& g, glm::vec3 colour,
                         const raster::LightSet& scene, const raster::LightSet& blend,
                         raster::ImageRGBA8& wash, raster::ImageRGBA8& mask, const WashOptions& options) {
    const raster::Rect out =
        options.out.width > 0 ? options.out : raster::Rect{g.origin_x, g.origin_y, g.width, g.height};
    const int W = out.width, H = out.height;
    reshape(wash, W, H);
    reshape(mask, W, H);
    const uint8_t* only = options.only;
    WashScratch own;
    WashScratch& sc = options.scratch ? *options.scratch : own;
    detail::prepare_wash_lights(scene, sc.scene);
    detail::prepare_wash_lights(blend, sc.blend);
    const detail::WashLights &sl = sc.scene, &bl = sc.blend;
    bool points = false;
    for (const auto* ls : {&sl, &bl})
        for (const detail::WashLight& l : ls->lights) points = points || l.point;
    const uint8_t bg[4] = {raster::to_u8(colour.r), raster::to_u8(colour.g), raster::to_u8(colour.b), 255};
    uint32_t bg4;
    std::memcpy(&bg4, bg, 4);
    auto empty = [&](size_t i0, size_t i1) { // output pixels [i0, i1)
        uint8_t* w = wash.pixels.data();
        for (size_t i = i0; i < i1; ++i) std::memcpy(w + i * 4, &bg4, 4);
        std::fill(mask.pixels.begin() + ptrdiff_t(i0 * 4), mask.pixels.begin() + ptrdiff_t(i1 * 4),
                  uint8_t(255));
    };
    const size_t tris = blob.triangle_count();
    // g's pixels in the output: columns [gx0, gx1), rows [gy0, gy1).
    const int dx = g.origin_x - out.x, dy = g.origin_y - out.y;
    const int gx0 = std::clamp(dx, 0, W), gx1 = std::clamp(dx + g.width, 0, W);
    const int gy0 = std::clamp(dy, 0, H), gy1 = std::clamp(dy + g.height, 0, H);
    // Row buffers: 7 float and 4 byte arrays of the row's length rounded up to 16.
    const size_t cap = (size_t(std::max(W, 0)) + 15) & ~size_t(15);
    std::vector<float>& fbuf = sc.floats;
    std::vector<uint8_t>& bbuf = sc.bytes;
    std::vector<int>& where = sc.where;
    fbuf.assign(cap * 7, 0.0f);
    bbuf.assign(cap * 4, 0);
    where.assign(cap, 0);
    detail::WashRow row{fbuf.data(),           fbuf.data() + cap,     fbuf.data() + cap * 2,
                        fbuf.data() + cap * 3, fbuf.data() + cap * 4, fbuf.data() + cap * 5,
                        fbuf.data() + cap * 6, bbuf.data(),           bbuf.data() + cap,
                        bbuf.data() + cap * 2, bbuf.data() + cap * 3};
    for (int y = 0; y < H; ++y) {
        const size_t base = size_t(y) * size_t(W);
        empty(base, base + size_t(W)); // then the shaded pixels over it
        if (y < gy0 || y >= gy1 || gx0 >= gx1) continue;
        const size_t gbase = size_t(y - dy) * size_t(g.width) - size_t(dx);
        int m = 0;
        uint32_t last = 0;
        glm::vec3 n0{}, n1{}, n2{}, p0{}, p1{}, p2{};
        for (int x = gx0; x < gx1; ++x) {
            const size_t i = base + size_t(x), gi = gbase + size_t(x);
            const uint32_t prim = g.prim[gi];
            const uint32_t t = (prim & ~raster::kBackFaceBit) - 1u;
            if (prim == 0 || t >= tris || (only && !only[i])) continue;
            if ((prim & ~raster::kBackFaceBit) != last) {
                last = prim & ~raster::kBackFaceBit;
                const uint32_t* v = &blob.indices[size_t(t) * 3];
                n0 = blob.normals[v[0]];
                n1 = blob.normals[v[1]];
                n2 = blob.normals[v[2]];
                p0 = blob.positions[v[0]];
                p1 = blob.positions[v[1]];
                p2 = blob.positions[v[2]];
            }
            const float b1 = g.b1[gi], b2 = g.b2[gi], b0 = 1.0f - b1 - b2;
            row.nx[m] = n0.x * b0 + n1.x * b1 + n2.x * b2;
            row.ny[m] = n0.y * b0 + n1.y * b1 + n2.y * b2;
            row.nz[m] = n0.z * b0 + n1.z * b1 + n2.z * b2;
            row.s[m] = (prim & raster::kBackFaceBit) ? -1.0f : 1.0f;
            if (points) {
                row.px[m] = p0.x * b0 + p1.x * b1 + p2.x * b2;
                row.py[m] = p0.y * b0 + p1.y * b1 + p2.y * b2;
                row.pz[m] = p0.z * b0 + p1.z * b1 + p2.z * b2;
            } else {
                row.px[m] = row.py[m] = row.pz[m] = 0.0f;
            }
            where[size_t(m++)] = x;
        }
        if (m == 0) continue;
        for (int k = m, end = (m + 15) & ~15; k < end; ++k) {
            row.nx[k] = row.ny[k] = row.px[k] = row.py[k] = row.pz[k] = 0.0f;
            row.nz[k] = row.s[k] = 1.0f;
        }
        if (options.scalar_reference)
            detail::wash_row_scalar(sl, bl, colour, row, m);
        else
            detail::wash_row_simd(sl, bl, colour, row, m);
        for (int k = 0; k < m; ++k) {
            const size_t i = base + size_t(where[size_t(k)]);
            uint8_t* w = &wash.pixels[i * 4];
            uint8_t* a = &mask.pixels[i * 4];
            w[0] = row.r[k];
            w[1] = row.g[k];
            w[2] = row.b[k];
            w[3] = 255;
            a[0] = a[1] = a[2] = row.a[k];
            a[3] = 255;
        }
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
