// Fuzz target: the rasterizer fed raw triangles (raster/rasterizer.hpp).
//
// Input: byte 0 = vertex count - 1 (1..256 vertices), byte 1 = options
// (bits 0-1 cull, bit 2 orthographic camera, bit 3 draw a sub-rectangle,
// bit 4 draw a triangle subset, bit 5 the scalar reference first, bit 6
// vertex normals = the positions, so shading interpolates them, and uvs =
// their x and y over three materials, two of them textured; bit 7 also a
// multisampled render_phong, 4, 8 or 16 samples by byte 0, whose status and
// bytes must agree across the pools and kernels too), then 12
// bytes per vertex (three raw floats: NaN, Inf, huge, denormal all arrive as
// they are), then one byte per index
// (value mod count+1, so an index can be out of range). The mesh is
// transformed and rasterized at 96x80 with a 1-thread and a 2-thread pool,
// and with the SIMD kernels and the scalar reference: the status and every
// G-buffer byte must be equal. render_phong's image must be rasterize +
// shade_phong's.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "raster/camera.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"

namespace {

using namespace canopy::raster;

struct Out {
    bool ok = false;
    std::string message;
    GBuffer g;
    ImageRGBA8 shaded, fused; // shade_phong of g, render_phong
    bool fused_ok = false;
    ImageRGBA8 msaa; // render_phong at `samples` (when asked)
    bool msaa_ok = false;
    std::string msaa_message;
};

Out draw(const Mesh& mesh, const Camera& cam, const DrawOptions& opt, int threads, int samples) {
    ThreadPool pool(threads);
    ClipMesh clip = transform(mesh, cam, pool);
    Out o;
    canopy::Status s = rasterize(clip, opt, o.g, pool);
    o.ok = s.ok();
    if (!s.ok()) o.message = s.error().message;
    ShadeOptions so;
    so.scalar_reference = opt.scalar_reference;
    if (o.ok) shade_phong(clip, o.g, default_lights(), so, o.shaded, pool);
    o.fused_ok = render_phong(clip, opt, default_lights(), so, o.fused, pool).ok();
    if (samples > 1) {
        DrawOptions ms = opt;
        ms.samples = samples;
        const canopy::Status m = render_phong(clip, ms, default_lights(), so, o.msaa, pool);
        o.msaa_ok = m.ok();
        if (!m.ok()) o.msaa_message = m.error().message;
    }
    return o;
}

template <typename T>
bool same(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 2) return 0;
    size_t nv = size_t(data[0]) + 1;
    uint8_t flags = data[1];
    size_t pos = 2;
    if (size - pos < nv * 12) return 0;
    Mesh mesh;
    mesh.positions.resize(nv);
    std::memcpy(mesh.positions.data(), data + pos, nv * 12);
    pos += nv * 12;
    size_t ni = (size - pos) / 3 * 3;
    if (ni > 3 * 4096) ni = 3 * 4096;
    for (size_t i = 0; i < ni; ++i) mesh.indices.push_back(uint32_t(data[pos + i] % (nv + 1)));
    size_t tris = ni / 3;
    if (flags & 64) {
        // Normals, and uvs from the raw positions (NaN, Inf and huge uvs
        // included) over three materials by triangle: a repeating and a
        // clamped texture and a plain one, so the shading's per-pixel
        // material and texel path meets hostile coordinates.
        mesh.normals = mesh.positions;
        for (const auto& p : mesh.positions) mesh.uvs.emplace_back(p.x, p.y);
        for (int k = 0; k < 2; ++k) {
            Texture t;
            t.width = 3 + 2 * k;
            t.height = 5 - k;
            t.wrap = k == 0 ? Wrap::Repeat : Wrap::Clamp;
            t.rgba.resize(size_t(t.width * t.height * 4));
            for (size_t i = 0; i < t.rgba.size(); ++i)
                t.rgba.mutable_data()[i] = uint8_t(i * 53 + size_t(k) * 7);
            mesh.textures.push_back(std::move(t));
        }
        Material tex0, tex1, plain;
        tex0.texture = 0;
        tex0.two_sided = true;
        tex1.texture = 1;
        tex1.specular = {0.5f, 0.5f, 0.5f};
        plain.specular = {1.0f, 1.0f, 1.0f};
        mesh.materials = {tex0, tex1, plain};
        for (size_t t = 0; t < tris; ++t) mesh.material_ids.push_back(uint16_t(t % 3));
    }
    mesh.object_ids.resize(tris);
    for (size_t t = 0; t < tris; ++t) mesh.object_ids[t] = uint32_t(t + 1);

    Camera cam = (flags & 4) ? look_at_ortho({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 2.0f, 96, 80, 0.1f, 100.0f)
                             : look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 45.0f, 96, 80, 0.1f, 100.0f);
    DrawOptions opt;
    opt.cull = (flags & 3) == 1 ? Cull::Back : (flags & 3) == 2 ? Cull::Front : Cull::None;
    if (flags & 8) opt.region = Rect{7, 5, 70, 66};
    std::vector<uint32_t> subset;
    if (flags & 16) {
        for (size_t t = tris; t-- > 0;)
            if (t % 2 == 0) subset.push_back(uint32_t(t)); // every other triangle, reversed
        opt.triangles = subset;
    }
    if (flags & 32) opt.scalar_reference = true;

    const int samples = (flags & 128) ? 4 << (data[0] % 3) : 1;
    Out a = draw(mesh, cam, opt, 1, samples);
    Out b = draw(mesh, cam, opt, 2, samples);
    DrawOptions other = opt;
    other.scalar_reference = !opt.scalar_reference;
    Out c = draw(mesh, cam, other, 1, samples);
    if (samples > 1) {
        for (const Out* o : {&b, &c})
            if (o->msaa_ok != a.msaa_ok || o->msaa_message != a.msaa_message ||
                (a.msaa_ok && !same(o->msaa.pixels, a.msaa.pixels)))
                std::abort();
        if (a.msaa_ok != a.ok) std::abort(); // the same mesh, the same verdict
    }
    if (a.ok != b.ok || a.message != b.message || a.ok != c.ok || a.message != c.message) std::abort();
    if (a.fused_ok != a.ok || b.fused_ok != b.ok || c.fused_ok != c.ok) std::abort();
    if (!a.ok) return 0;
    for (const Out* o : {&b, &c})
        if (a.g.width != o->g.width || a.g.height != o->g.height || !same(a.g.depth, o->g.depth) ||
            !same(a.g.id, o->g.id) || !same(a.g.prim, o->g.prim) || !same(a.g.b1, o->g.b1) ||
            !same(a.g.b2, o->g.b2))
            std::abort();
    for (const Out* o : {&a, &b, &c})
        if (!same(o->shaded.pixels, o->fused.pixels) || !same(a.shaded.pixels, o->shaded.pixels))
            std::abort();
    for (size_t i = 0; i < a.g.prim.size(); ++i) {
        uint32_t p = a.g.prim[i] & ~kBackFaceBit;
        if (p > tris) std::abort();
    }
    return 0;
}
