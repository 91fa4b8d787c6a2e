// Phong shading: gather from the G-buffer, light, write bytes.
#include "raster/shade_phong.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/dmath.hpp"
#include "raster/texture.hpp"

namespace canopy::raster {

LightSet default_lights() {
    LightSet s;
    s.ambient = glm::vec3(0.1f);
    Light l;
    l.vector = glm::vec3(0.5f, 0.5f, 1.0f);
    s.lights.push_back(l);
    return s;
}

namespace detail {
namespace {

// Unit vector, with the SIMD twin's guard against zero length.
void normalize(float& x, float& y, float& z) {
    const float len = std::sqrt((x * x + y * y) + z * z);
    const float inv = 1.0f / (len > 1e-20f ? len : 1e-20f);
    x = x * inv;
    y = y * inv;
    z = z * inv;
}

} // namespace

// The reference lighting of one pixel. The SIMD twin performs exactly these
// operations in exactly this order.
void light_row_scalar(const LightingSetup& ls, ShadeRow& row, int n) {
    for (int i = 0; i < n; ++i) {
        float nx = row.nx[i], ny = row.ny[i], nz = row.nz[i];
        normalize(nx, ny, nz);
        float vx, vy, vz;
        if (ls.orthographic) {
            vx = ls.ex;
            vy = ls.ey;
            vz = ls.ez;
        } else {
            vx = ls.ex - row.px[i];
            vy = ls.ey - row.py[i];
            vz = ls.ez - row.pz[i];
            normalize(vx, vy, vz);
        }
        float r = ls.ambient_r * row.kr[i], g = ls.ambient_g * row.kg[i], b = ls.ambient_b * row.kb[i];
        for (int k = 0; k < ls.count; ++k) {
            const PreparedLight& L = ls.lights[k];
            float lx = L.x, ly = L.y, lz = L.z;
            if (L.point) {
                lx = L.x - row.px[i];
                ly = L.y - row.py[i];
                lz = L.z - row.pz[i];
                normalize(lx, ly, lz);
            }
            float ndl = (nx * lx + ny * ly) + nz * lz;
            float d = ndl > 0.0f ? ndl : 0.0f;
            float two = ndl + ndl;
            float rx = two * nx - lx, ry = two * ny - ly, rz = two * nz - lz;
            float rdv = (rx * vx + ry * vy) + rz * vz;
            rdv = rdv > 0.0f ? rdv : 0.0f;
            float s = ndl > 0.0f ? dmath::powf(rdv, row.shin[i]) : 0.0f;
            float dd = L.diffuse * d, ss = L.specular * s;
            r = r + L.cr * (dd * row.kr[i] + ss * row.sr[i]);
            g = g + L.cg * (dd * row.kg[i] + ss * row.sg[i]);
            b = b + L.cb * (dd * row.kb[i] + ss * row.sb[i]);
        }
        row.r[i] = r;
        row.g[i] = g;
        row.b[i] = b;
    }
}

namespace {

LightingSetup prepare(const Camera& cam, const LightSet& set) {
    LightingSetup ls{};
    ls.ambient_r = set.ambient.r;
    ls.ambient_g = set.ambient.g;
    ls.ambient_b = set.ambient.b;
    ls.orthographic = cam.orthographic;
    if (cam.orthographic) {
        // The view matrix's third row is the eye's backward axis.
        glm::vec3 back(cam.view[0][2], cam.view[1][2], cam.view[2][2]);
        back = glm::normalize(back);
        ls.ex = back.x;
        ls.ey = back.y;
        ls.ez = back.z;
    } else {
        ls.ex = cam.eye.x;
        ls.ey = cam.eye.y;
        ls.ez = cam.eye.z;
    }
    ls.count = int(std::min<size_t>(set.lights.size(), limits::kMaxLights));
    for (int k = 0; k < ls.count; ++k) {
        const Light& l = set.lights[size_t(k)];
        PreparedLight& p = ls.lights[k];
        p.point = l.kind == Light::Kind::Point;
        glm::vec3 v = p.point ? l.vector : glm::normalize(l.vector);
        p.x = v.x;
        p.y = v.y;
        p.z = v.z;
        p.cr = l.color.r;
        p.cg = l.color.g;
        p.cb = l.color.b;
        p.diffuse = l.diffuse;
        p.specular = l.specular;
    }
    return ls;
}

// What a pixel needs from its triangle, fetched once per run of pixels on
// the same triangle (neighbours mostly are).
struct TriangleData {
    uint32_t prim = 0;
    glm::vec3 p[3]{}, n[3]{};
    glm::vec2 t[3]{};
    bool smooth = false, textured = false, flip = false;
    const Material* mat = nullptr;
};

void fetch(const Mesh& mesh, uint32_t prim, TriangleData& d) {
    static const Material kDefault{};
    const uint32_t tri = (prim & ~kBackFaceBit) - 1;
    const uint32_t* idx = &mesh.indices[size_t(tri) * 3];
    d.prim = prim;
    for (int k = 0; k < 3; ++k) d.p[k] = mesh.positions[idx[k]];
    d.smooth = !mesh.normals.empty();
    if (d.smooth)
        for (int k = 0; k < 3; ++k) d.n[k] = mesh.normals[idx[k]];
    d.mat = mesh.materials.empty() ? &kDefault : &mesh.materials[mesh.material_of(tri)];
    d.flip = (prim & kBackFaceBit) != 0 && d.mat->two_sided;
    d.textured = d.mat->texture >= 0 && !mesh.uvs.empty();
    if (d.textured)
        for (int k = 0; k < 3; ++k) d.t[k] = mesh.uvs[idx[k]];
}

// gather_row's reference: slot by slot, the triangle fetched whenever it changes.
void gather_scalar(const Mesh& mesh, const uint32_t* prims, const float* b1s, const float* b2s, int m,
                   const Material* uniform, ShadeRow& row, const int* where) {
    TriangleData d;
    for (int k = 0; k < m; ++k) {
        const int j = where[k];
        const uint32_t prim = prims[j];
        if (prim != d.prim) fetch(mesh, prim, d);
        float b1 = b1s[j], b2 = b2s[j], b0 = (1.0f - b1) - b2;
        const glm::vec3 &p0 = d.p[0], &p1 = d.p[1], &p2 = d.p[2];
        glm::vec3 nrm;
        if (d.smooth) {
            const glm::vec3 &n0 = d.n[0], &n1 = d.n[1], &n2 = d.n[2];
            nrm = glm::vec3((n0.x * b0 + n1.x * b1) + n2.x * b2, (n0.y * b0 + n1.y * b1) + n2.y * b2,
                            (n0.z * b0 + n1.z * b1) + n2.z * b2);
        } else {
            nrm = glm::cross(p1 - p0, p2 - p0);
        }
        if (d.flip) nrm = -nrm;
        row.nx[k] = nrm.x;
        row.ny[k] = nrm.y;
        row.nz[k] = nrm.z;
        row.px[k] = (p0.x * b0 + p1.x * b1) + p2.x * b2;
        row.py[k] = (p0.y * b0 + p1.y * b1) + p2.y * b2;
        row.pz[k] = (p0.z * b0 + p1.z * b1) + p2.z * b2;
        if (uniform) continue;
        const Material& mat = *d.mat;
        glm::vec3 kd = mat.diffuse;
        if (d.textured) {
            const glm::vec2 &t0 = d.t[0], &t1 = d.t[1], &t2 = d.t[2];
            float u = (t0.x * b0 + t1.x * b1) + t2.x * b2;
            float v = (t0.y * b0 + t1.y * b1) + t2.y * b2;
            Texel tx = sample_bilinear(mesh.textures[size_t(mat.texture)], u, v);
            kd = glm::vec3(kd.r * tx.r, kd.g * tx.g, kd.b * tx.b);
        }
        row.kr[k] = kd.r;
        row.kg[k] = kd.g;
        row.kb[k] = kd.b;
        row.sr[k] = mat.specular.r;
        row.sg[k] = mat.specular.g;
        row.sb[k] = mat.specular.b;
        row.shin[k] = mat.shininess;
    }
}

// Fills the row's inputs for the covered pixels among n (at most 64) G-buffer
// entries, compacted: slot k is pixel where[k]. Empty pixels get the
// background as they pass.
// `uniform`: the one untextured material every triangle has, if so (its
// colours are then in the row already, filled once per pass).
int gather_row(const Mesh& mesh, const uint32_t* prims, const float* b1s, const float* b2s, int n,
               const uint8_t* background_row, const Material* uniform, int lanes, uint8_t* out_row,
               ShadeRow& row, InterpTable* table, int* where) {
    // Background everywhere first (covered pixels are overwritten once lit),
    // then the covered pixels listed, so the loop below never branches on
    // empty ones.
    std::memcpy(out_row, background_row, size_t(n) * 4);
    int m = 0;
    for (int j = 0; j < n; ++j) {
        where[m] = j;
        m += prims[j] != 0;
    }
    if (table && !mesh.normals.empty()) {
        // The common case (vertex normals): each group of `lanes` pixels
        // lists its triangles in a table, and the interpolation runs in SIMD
        // (interpolate_simd), table lookups for the per-triangle values; so
        // do the materials and textures (material_simd) unless there is one
        // untextured material, whose colours are in the row already.
        InterpTable& t = *table;
        // First which slots start a new entry, without a branch (neighbours
        // change triangles every few pixels, unpredictably) ...
        uint32_t cur = 0;
        int loc = 0, entries = 0;
        for (int k = 0; k < m; ++k) {
            const int j = where[k];
            const uint32_t prim = prims[j];
            const int group = k & ~(lanes - 1);
            const bool first = k == group;
            const int fresh = first || prim != cur;
            loc = first ? 0 : loc + fresh;
            cur = prim;
            t.entry_at[entries] = group + loc;
            t.entry_prim[entries] = prim;
            entries += fresh;
            t.tix[k] = loc;
            t.b1[k] = b1s[j];
            t.b2[k] = b2s[j];
        }
        // ... then each entry's triangle.
        for (int e = 0; e < entries; ++e) {
            const int at = t.entry_at[e];
            const uint32_t prim = t.entry_prim[e];
            const uint32_t tri = (prim & ~kBackFaceBit) - 1;
            const uint32_t* idx = &mesh.indices[size_t(tri) * 3];
            for (int v = 0; v < 3; ++v) {
                const glm::vec3& p = mesh.positions[idx[v]];
                const glm::vec3& q = mesh.normals[idx[v]];
                t.f[InterpTable::P0x + 3 * v][at] = p.x;
                t.f[InterpTable::P0y + 3 * v][at] = p.y;
                t.f[InterpTable::P0z + 3 * v][at] = p.z;
                t.f[InterpTable::N0x + 3 * v][at] = q.x;
                t.f[InterpTable::N0y + 3 * v][at] = q.y;
                t.f[InterpTable::N0z + 3 * v][at] = q.z;
            }
            const Material& mat = uniform ? *uniform : mesh.materials[mesh.material_of(tri)];
            t.f[InterpTable::Flip][at] = (prim & kBackFaceBit) != 0 && mat.two_sided ? 1.0f : 0.0f;
            if (uniform) continue;
            t.f[InterpTable::Kr][at] = mat.diffuse.r;
            t.f[InterpTable::Kg][at] = mat.diffuse.g;
            t.f[InterpTable::Kb][at] = mat.diffuse.b;
            t.f[InterpTable::Sr][at] = mat.specular.r;
            t.f[InterpTable::Sg][at] = mat.specular.g;
            t.f[InterpTable::Sb][at] = mat.specular.b;
            t.f[InterpTable::Shin][at] = mat.shininess;
            const bool textured = mat.texture >= 0 && !mesh.uvs.empty();
            t.tex[at] = textured ? mat.texture : -1;
            for (int v = 0; v < 3; ++v) {
                const glm::vec2 uv = textured ? mesh.uvs[idx[v]] : glm::vec2(0.0f);
                t.f[InterpTable::U0 + 2 * v][at] = uv.x;
                t.f[InterpTable::V0 + 2 * v][at] = uv.y;
            }
        }
        for (int k = m, end = (m + lanes - 1) & ~(lanes - 1); k < end; ++k) {
            t.tix[k] = 0;
            t.b1[k] = t.b2[k] = 0.0f;
        }
        interpolate_simd(t, row, m);
        if (!uniform) material_simd(t, mesh, row, m);
    } else {
        gather_scalar(mesh, prims, b1s, b2s, m, uniform, row, where);
    }
    // Pad lanes up to the widest vector with harmless values so SIMD never
    // sees garbage (a uniform material's colours are in every lane already);
    // the last exponent again, so a vector of one material keeps one
    // exponent (powf's fast case).
    const float pad_shin = m > 0 ? row.shin[m - 1] : 1.0f;
    for (int k = m, end = (m + 15) & ~15; k < end; ++k) {
        row.nx[k] = row.ny[k] = 0.0f;
        row.nz[k] = 1.0f;
        row.px[k] = row.py[k] = row.pz[k] = 0.0f;
        if (uniform) continue;
        row.kr[k] = row.kg[k] = row.kb[k] = row.sr[k] = row.sg[k] = row.sb[k] = 0.0f;
        row.shin[k] = pad_shin;
    }
    return m;
}

} // namespace
} // namespace detail

namespace detail {

PhongPass prepare_phong(const ClipMesh& cm, const LightSet& lights, const ShadeOptions& opt) {
    PhongPass p;
    p.mesh = cm.mesh;
    p.ls = prepare(cm.camera, lights);
    const uint8_t bg[4] = {to_u8(opt.background.r), to_u8(opt.background.g), to_u8(opt.background.b),
                           to_u8(opt.background.a)};
    std::memcpy(&p.background, bg, 4);
    for (int j = 0; j < 64; ++j) std::memcpy(p.background_row + j * 4, bg, 4);
    static const Material kDefault{};
    const Mesh& mesh = *cm.mesh;
    p.uniform = mesh.materials.empty() ? &kDefault : &mesh.materials[0];
    if (mesh.materials.size() > 1 || (p.uniform->texture >= 0 && !mesh.uvs.empty())) p.uniform = nullptr;
    p.scalar_reference = opt.scalar_reference;
    p.flat = opt.flat_colours;
    p.lanes = interpolate_lanes();
    if (p.lanes > 16 || (p.lanes & (p.lanes - 1)) != 0) p.scalar_reference = true; // no such target yet
    return p;
}

namespace {

// Up to 64 pixels of one row.
void shade_lit_run(const PhongPass& pass, const uint32_t* prim, const float* b1, const float* b2, int w,
                   uint8_t* out, ShadeRow& row, InterpTable& table, int* where);

void shade_run(const PhongPass& pass, const uint32_t* prim, const float* b1, const float* b2, int w,
               uint8_t* out, ShadeRow& row, InterpTable& table, int* where) {
    if (!pass.flat.empty()) {
        // The flat objects' pixels are left out of the lighting (as empty
        // ones), then given their colours.
        uint32_t lit[64];
        uint32_t colour[64];
        bool any = false;
        for (int j = 0; j < w; ++j) {
            lit[j] = prim[j];
            if (prim[j] == 0) continue;
            const uint32_t object = pass.mesh->object_of((prim[j] & ~kBackFaceBit) - 1);
            if (object >= pass.flat.size()) continue;
            colour[j] = pass.flat[object];
            lit[j] = 0;
            any = true;
        }
        if (any) {
            shade_lit_run(pass, lit, b1, b2, w, out, row, table, where);
            for (int j = 0; j < w; ++j)
                if (lit[j] == 0 && prim[j] != 0) std::memcpy(out + size_t(j) * 4, &colour[j], 4);
            return;
        }
    }
    shade_lit_run(pass, prim, b1, b2, w, out, row, table, where);
}

// Up to 64 pixels of one row, every covered one lit.
void shade_lit_run(const PhongPass& pass, const uint32_t* prim, const float* b1, const float* b2, int w,
                   uint8_t* out, ShadeRow& row, InterpTable& table, int* where) {
    {
        const int m = gather_row(*pass.mesh, prim, b1, b2, w, pass.background_row, pass.uniform, pass.lanes,
                                 out, row, pass.scalar_reference ? nullptr : &table, where);
        if (m == 0) return;
        if (pass.scalar_reference) {
            light_row_scalar(pass.ls, row, m);
            for (int k = 0; k < m; ++k) {
                uint8_t* p = out + size_t(where[k]) * 4;
                p[0] = to_u8(row.r[k]);
                p[1] = to_u8(row.g[k]);
                p[2] = to_u8(row.b[k]);
                p[3] = 255;
            }
        } else {
            light_row_simd_rgba(pass.ls, row, m);
            if (m == w) // every pixel covered: slot k is pixel k
                std::memcpy(out, row.rgba, size_t(m) * 4);
            else
                for (int k = 0; k < m; ++k) std::memcpy(out + size_t(where[k]) * 4, &row.rgba[k], 4);
        }
    }
}

} // namespace

void shade_rows(const PhongPass& pass, const uint32_t* prim, const float* b1, const float* b2, size_t stride,
                int n, int rows, uint8_t* out, size_t out_stride) {
    ShadeRow row;
    InterpTable table;
    int where[kShadeRow];
    if (const Material* u = pass.uniform) { // the same colours for every pixel: filled once
        std::fill_n(row.kr, kShadeRow, u->diffuse.r);
        std::fill_n(row.kg, kShadeRow, u->diffuse.g);
        std::fill_n(row.kb, kShadeRow, u->diffuse.b);
        std::fill_n(row.sr, kShadeRow, u->specular.r);
        std::fill_n(row.sg, kShadeRow, u->specular.g);
        std::fill_n(row.sb, kShadeRow, u->specular.b);
        std::fill_n(row.shin, kShadeRow, u->shininess);
    }
    for (int r = 0; r < rows; ++r)
        for (int x0 = 0; x0 < n; x0 += 64) {
            const int w = std::min(64, n - x0);
            const size_t g = size_t(r) * stride + size_t(x0);
            shade_run(pass, prim + g, b1 + g, b2 + g, w, out + size_t(r) * out_stride + size_t(x0) * 4, row,
                      table, where);
        }
}

} // namespace detail

void shade_phong(const ClipMesh& cm, const GBuffer& g, const LightSet& lights, const ShadeOptions& opt,
                 ImageRGBA8& out, ThreadPool& pool) {
    if (out.width != g.width || out.height != g.height) out = ImageRGBA8(g.width, g.height);
    if (cm.mesh == nullptr || !cm.status.ok()) return;
    const detail::PhongPass pass = detail::prepare_phong(cm, lights, opt);
    // Jobs are bands of whole rows, so the G-buffer and the image are read and
    // written front to back.
    constexpr int kBand = 8;
    const uint32_t jobs = uint32_t((g.height + kBand - 1) / kBand);
    pool.run(jobs, [&](uint32_t job, int) {
        const int y0 = int(job) * kBand, y1 = std::min(g.height, y0 + kBand);
        const size_t i = g.index(0, y0);
        detail::shade_rows(pass, &g.prim[i], &g.b1[i], &g.b2[i], size_t(g.width), g.width, y1 - y0,
                           out.at(0, y0), size_t(out.width) * 4);
    });
}

void shade_flat(const GBuffer& g, glm::vec4 color, const ShadeOptions& opt, ImageRGBA8& out) {
    if (out.width != g.width || out.height != g.height) out = ImageRGBA8(g.width, g.height);
    const uint8_t fg[4] = {to_u8(color.r), to_u8(color.g), to_u8(color.b), to_u8(color.a)};
    const uint8_t bg[4] = {to_u8(opt.background.r), to_u8(opt.background.g), to_u8(opt.background.b),
                           to_u8(opt.background.a)};
    for (size_t i = 0; i < g.prim.size(); ++i) std::copy_n(g.prim[i] ? fg : bg, 4, &out.pixels[i * 4]);
}

void shade_ids(const GBuffer& g, const ShadeOptions& opt, ImageRGBA8& out) {
    if (out.width != g.width || out.height != g.height) out = ImageRGBA8(g.width, g.height);
    const uint8_t bg[4] = {to_u8(opt.background.r), to_u8(opt.background.g), to_u8(opt.background.b),
                           to_u8(opt.background.a)};
    for (size_t i = 0; i < g.id.size(); ++i) {
        uint8_t* p = &out.pixels[i * 4];
        if (g.prim[i] == 0) {
            std::copy_n(bg, 4, p);
            continue;
        }
        uint32_t h = g.id[i] * 0x9E3779B1u;
        h ^= h >> 15;
        h *= 0x85EBCA77u;
        h ^= h >> 13;
        p[0] = uint8_t(64 + (h & 0xBF));
        p[1] = uint8_t(64 + ((h >> 8) & 0xBF));
        p[2] = uint8_t(64 + ((h >> 16) & 0xBF));
        p[3] = 255;
    }
}

} // namespace canopy::raster
