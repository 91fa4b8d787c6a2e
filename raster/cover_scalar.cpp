// The scalar reference for covering pixels: the definition every SIMD target
// must match byte for byte.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "raster/pipeline.hpp"
#include "raster/texture.hpp"

namespace canopy::raster::detail {

float sample_alpha(const Texture& tex, float u, float v) {
    return sample_bilinear(tex, u, v).a;
}

namespace {

// Coverage of an alpha-cutout material: the texture at the pixel's uv.
bool cutout_passes(const Mesh& mesh, const TriSetup& t, float b1, float b2) {
    const Material& m = mesh.materials[t.material];
    const uint32_t tri = (t.prim & ~kBackFaceBit) - 1;
    const uint32_t* idx = &mesh.indices[size_t(tri) * 3];
    float b0 = (1.0f - b1) - b2;
    const glm::vec2 &t0 = mesh.uvs[idx[0]], &t1 = mesh.uvs[idx[1]], &t2 = mesh.uvs[idx[2]];
    float u = (t0.x * b0 + t1.x * b1) + t2.x * b2;
    float v = (t0.y * b0 + t1.y * b1) + t2.y * b2;
    return sample_alpha(mesh.textures[size_t(m.texture)], u, v) >= m.alpha_cutoff;
}

} // namespace

void cover_scalar(const TriSetup& t, const CoverContext& ctx, TileBuffer& tile) {
    const int xa = std::max(t.x0, ctx.tile_x), xb = std::min(t.x1, ctx.tile_x + ctx.width - 1);
    const int ya = std::max(t.y0, ctx.tile_y), yb = std::min(t.y1, ctx.tile_y + ctx.height - 1);
    for (int y = ya; y <= yb; ++y) {
        const int64_t Y = int64_t(y) * limits::kSubpixel + limits::kSubpixel / 2;
        for (int x = xa; x <= xb; ++x) {
            const int64_t X = int64_t(x) * limits::kSubpixel + limits::kSubpixel / 2;
            const int64_t e0 = t.a[0] * X + t.b[0] * Y + t.c[0];
            const int64_t e1 = t.a[1] * X + t.b[1] * Y + t.c[1];
            const int64_t e2 = t.a[2] * X + t.b[2] * Y + t.c[2];
            if (e0 < t.t[0] || e1 < t.t[1] || e2 < t.t[2]) continue;
            const float l1 = float(e1) * t.inv_area;
            const float l2 = float(e2) * t.inv_area;
            const float z = (t.z[0] + l1 * t.z[1]) + l2 * t.z[2];
            const size_t i = size_t(y - ctx.tile_y) * kTileStride + size_t(x - ctx.tile_x);
            if (!(z < tile.depth[i])) continue;
            if (!ctx.bary && !t.cutout) {
                tile.depth[i] = z;
                tile.id[i] = t.object;
                tile.prim[i] = t.prim;
                continue;
            }
            const float iw = (t.w[0] + l1 * t.w[1]) + l2 * t.w[2];
            const float bu = (t.u[0] + l1 * t.u[1]) + l2 * t.u[2];
            const float bv = (t.v[0] + l1 * t.v[1]) + l2 * t.v[2];
            const float b1 = bu / iw, b2 = bv / iw;
            if (t.cutout && !cutout_passes(*ctx.mesh, t, b1, b2)) continue;
            tile.depth[i] = z;
            tile.id[i] = t.object;
            tile.prim[i] = t.prim;
            if (!ctx.bary) continue;
            tile.b1[i] = b1;
            tile.b2[i] = b2;
        }
    }
}

bool fits_int32(const TriSetup& t) {
    // Boxes of a few pixels cost more to set up as vectors than to walk.
    if ((t.x1 - t.x0 + 1) * (t.y1 - t.y0 + 1) <= 4) return false;
    const int64_t xs[2] = {int64_t(t.x0) * limits::kSubpixel + limits::kSubpixel / 2,
                           int64_t(t.x1) * limits::kSubpixel + limits::kSubpixel / 2};
    const int64_t ys[2] = {int64_t(t.y0) * limits::kSubpixel + limits::kSubpixel / 2,
                           int64_t(t.y1) * limits::kSubpixel + limits::kSubpixel / 2};
    // Lanes may run up to 16 pixels past the right edge before being masked.
    const int64_t room = int64_t(1) << 30;
    for (int k = 0; k < 3; ++k) {
        int64_t overrun = std::llabs(int64_t(t.a[k])) * limits::kSubpixel * 16;
        if (overrun >= room) return false;
        for (int64_t X : xs)
            for (int64_t Y : ys)
                if (std::llabs(t.a[k] * X + t.b[k] * Y + t.c[k]) + overrun >= room) return false;
    }
    return true;
}

} // namespace canopy::raster::detail
