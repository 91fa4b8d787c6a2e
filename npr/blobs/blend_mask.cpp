#include "npr/blobs/blend_mask.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "raster/image.hpp"
#include "raster/limits.hpp"
#include "raster/samples.hpp"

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

// The blob triangle last fetched, so a run of pixels of one triangle reads
// its vertices once.
struct Corners {
    uint32_t prim = 0; // without the back-face bit; 0 = none yet
    glm::vec3 n0{}, n1{}, n2{}, p0{}, p1{}, p2{};
};

// Pixel `m` of the wash row from the blob's G-buffer values there (prim != 0,
// its triangle in range): one definition for both ways of shading.
inline void gather(const raster::Mesh& blob, uint32_t prim, float b1, float b2, bool points, Corners& c,
                   const detail::WashRow& row, int m) {
    const uint32_t p = prim & ~raster::kBackFaceBit;
    if (p != c.prim) {
        c.prim = p;
        const uint32_t* v = &blob.indices[size_t(p - 1u) * 3];
        c.n0 = blob.normals[v[0]];
        c.n1 = blob.normals[v[1]];
        c.n2 = blob.normals[v[2]];
        c.p0 = blob.positions[v[0]];
        c.p1 = blob.positions[v[1]];
        c.p2 = blob.positions[v[2]];
    }
    const float b0 = 1.0f - b1 - b2;
    row.nx[m] = c.n0.x * b0 + c.n1.x * b1 + c.n2.x * b2;
    row.ny[m] = c.n0.y * b0 + c.n1.y * b1 + c.n2.y * b2;
    row.nz[m] = c.n0.z * b0 + c.n1.z * b1 + c.n2.z * b2;
    row.s[m] = (prim & raster::kBackFaceBit) ? -1.0f : 1.0f;
    if (points) {
        row.px[m] = c.p0.x * b0 + c.p1.x * b1 + c.p2.x * b2;
        row.py[m] = c.p0.y * b0 + c.p1.y * b1 + c.p2.y * b2;
        row.pz[m] = c.p0.z * b0 + c.p1.z * b1 + c.p2.z * b2;
    } else {
        row.px[m] = row.py[m] = row.pz[m] = 0.0f;
    }
}

// The lanes past `m` up to the next multiple of 16: harmless values.
inline void pad(const detail::WashRow& row, int m) {
    for (int k = m, end = (m + 15) & ~15; k < end; ++k) {
        row.nx[k] = row.ny[k] = row.px[k] = row.py[k] = row.pz[k] = 0.0f;
        row.nz[k] = row.s[k] = 1.0f;
    }
}

bool any_point(const detail::WashLights& a, const detail::WashLights& b) {
    for (const auto* ls : {&a, &b})
        for (const detail::WashLight& l : ls->lights)
            if (l.point) return true;
    return false;
}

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
    const bool points = any_point(sl, bl);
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
        Corners corners;
        for (int x = gx0; x < gx1; ++x) {
            const size_t i = base + size_t(x), gi = gbase + size_t(x);
            const uint32_t prim = g.prim[gi];
            const uint32_t t = (prim & ~raster::kBackFaceBit) - 1u;
            if (prim == 0 || t >= tris || (only && !only[i])) continue;
            gather(blob, prim, g.b1[gi], g.b2[gi], points, corners, row, m);
            where[size_t(m++)] = x;
        }
        if (m == 0) continue;
        pad(row, m);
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

namespace {

// Row buffers for at most one tile's width of pixels, on the stack: the
// tiles of one draw may be consumed on several threads at once.
constexpr int kRun = raster::limits::kTileSize;
struct RunBuffers {
    float f[7][kRun];
    uint8_t b[4][kRun];
    int where[kRun];
    uint8_t A[kRun * 4], M[kRun * 4], D[kRun * 4], O[kRun * 4];
    detail::WashRow row() { return {f[0], f[1], f[2], f[3], f[4], f[5], f[6], b[0], b[1], b[2], b[3]}; }
};
static_assert(kRun % 16 == 0, "the wash row's lanes are padded to 16");

void mix_run(const WashMix& mix, RunBuffers& r, size_t base, int m) {
    if (mix.scalar_reference)
        combine_scalar(r.A, r.M, r.D, mix.amount, r.O, size_t(m) * 4);
    else
        combine_simd(r.A, r.M, r.D, mix.amount, r.O, size_t(m) * 4);
    uint8_t* px = mix.detail->pixels.data();
    for (int k = 0; k < m; ++k) std::memcpy(px + (base + size_t(r.where[k])) * 4, r.O + k * 4, 4);
}

struct MixTiles final : raster::TileConsumer {
    const WashMix* mix = nullptr;
    const raster::Mesh* blob = nullptr;
    const detail::WashLights *scene = nullptr, *blend = nullptr;
    raster::Rect region; // the draw's
    bool points = false;
    void consume(const raster::TileView& t) const override {
        if (!t.prim) return;
        const WashMix& m = *mix;
        const int W = m.out.width;
        const size_t tris = blob->triangle_count();
        const uint8_t* px = m.detail->pixels.data();
        RunBuffers r;
        const detail::WashRow row = r.row();
        // Each row in runs of at most kRun pixels (a tile's width).
        for (int yy = 0; yy < t.height; ++yy)
            for (int x0 = 0; x0 < t.width; x0 += kRun) {
                const int oy = region.y + t.y + yy - m.out.y;
                const int ox0 = region.x + t.x - m.out.x;
                if (oy < 0 || oy >= m.out.height) continue;
                const size_t base = size_t(oy) * size_t(W);
                int n = 0;
                Corners corners;
                for (int xx = x0, x1 = std::min(t.width, x0 + kRun); xx < x1; ++xx) {
                    const int ox = ox0 + xx;
                    if (ox < 0 || ox >= W) continue;
                    const size_t k = size_t(yy) * t.stride + size_t(xx);
                    const uint32_t prim = t.prim[k];
                    const uint32_t tri = (prim & ~raster::kBackFaceBit) - 1u;
                    if (prim == 0 || tri >= tris || m.need[base + size_t(ox)] != 1) continue;
                    gather(*blob, prim, t.b1[k], t.b2[k], points, corners, row, n);
                    r.where[n++] = ox;
                }
                if (n == 0) continue;
                pad(row, n);
                if (m.scalar_reference)
                    detail::wash_row_scalar(*scene, *blend, m.colour, row, n);
                else
                    detail::wash_row_simd(*scene, *blend, m.colour, row, n);
                for (int k = 0; k < n; ++k) {
                    const size_t i = base + size_t(r.where[k]);
                    uint8_t *A = r.A + k * 4, *M = r.M + k * 4, *D = r.D + k * 4;
                    A[0] = row.r[k];
                    A[1] = row.g[k];
                    A[2] = row.b[k];
                    A[3] = 255;
                    M[0] = M[1] = M[2] = row.a[k];
                    M[3] = 255;
                    if (m.detail_alpha) {
                        std::memcpy(D, A, 4);
                        raster::blend_over(px + i * 4, D);
                    } else {
                        std::memcpy(D, m.covered[i] ? px + i * 4 : A, 4);
                    }
                    m.need[i] = 2;
                }
                mix_run(m, r, base, n);
            }
    }
};

} // namespace

Status wash_and_mix(const raster::ClipMesh& blob_clip, const raster::Mesh& blob,
                    const raster::DrawOptions& draw, const WashMix& mix, raster::ThreadPool& pool) {
    if (!mix.scratch || !mix.need || !mix.covered || !mix.detail || !mix.scene || !mix.blend ||
        mix.detail->width != mix.out.width || mix.detail->height != mix.out.height || !draw.barycentrics)
        return make_error(ErrorKind::Internal, "wash_and_mix: incomplete options");
    detail::prepare_wash_lights(*mix.scene, mix.scratch->scene);
    detail::prepare_wash_lights(*mix.blend, mix.scratch->blend);
    MixTiles tiles;
    tiles.mix = &mix;
    tiles.blob = &blob;
    tiles.scene = &mix.scratch->scene;
    tiles.blend = &mix.scratch->blend;
    tiles.region = draw.region.width > 0
                       ? draw.region
                       : raster::Rect{0, 0, blob_clip.camera.width, blob_clip.camera.height};
    tiles.points = any_point(mix.scratch->scene, mix.scratch->blend);
    return raster::rasterize_tiles(blob_clip, draw, tiles, pool);
}

void mix_unshaded(const WashMix& mix, int y, int x0, int x1) {
    const uint8_t bg[4] = {raster::to_u8(mix.colour.r), raster::to_u8(mix.colour.g),
                           raster::to_u8(mix.colour.b), 255};
    const uint8_t* px = mix.detail->pixels.data();
    const size_t base = size_t(y) * size_t(mix.out.width);
    RunBuffers r;
    int n = 0;
    for (int x = x0; x < x1; ++x) {
        const size_t i = base + size_t(x);
        if (mix.need[i] == 2) continue;
        std::memcpy(r.A + n * 4, bg, 4);
        std::memset(r.M + n * 4, 255, 4);
        if (mix.detail_alpha) {
            std::memcpy(r.D + n * 4, bg, 4);
            raster::blend_over(px + i * 4, r.D + n * 4);
        } else {
            std::memcpy(r.D + n * 4, mix.covered[i] ? px + i * 4 : bg, 4);
        }
        r.where[n++] = x;
        if (n == kRun) {
            mix_run(mix, r, base, n);
            n = 0;
        }
    }
    if (n > 0) mix_run(mix, r, base, n);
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
