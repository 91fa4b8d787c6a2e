// Triangle setup: snapped vertices to integer edge functions and planes,
// with geometric clipping for the rare triangle that needs it.
#include <algorithm>
#include <cmath>

#include "raster/pipeline.hpp"

namespace canopy::raster::detail {
namespace {

struct SetupVertex {
    int64_t x, y;         // region sub-pixels
    float z, inv_w, u, v; // depth, 1/w, b1/w, b2/w
};

// Floor division by the sub-pixel scale: an arithmetic shift (C++20 defines
// >> on negative values as floor), far cheaper than a division.
int64_t floor_subpixel(int64_t a) {
    return a >> limits::kSubpixelBits;
}

// Sets up `t` from three snapped vertices; false when the triangle covers no
// pixel centre's box, has no area or is culled.
bool emit(const SetupVertex (&vin)[3], uint32_t tri, const Mesh& mesh, const DrawOptions& opt,
          const Rect& region, TriSetup& t) {
    int64_t area =
        (vin[1].x - vin[0].x) * (vin[2].y - vin[0].y) - (vin[1].y - vin[0].y) * (vin[2].x - vin[0].x);
    if (area == 0) return false;
    // In y-down coordinates this area is negative for a triangle that looks
    // counter-clockwise on screen: GL's front face. Setup then makes every
    // triangle positive (clockwise-looking) so one top-left rule serves all.
    bool front = area < 0;
    if ((opt.cull == Cull::Back && !front) || (opt.cull == Cull::Front && front)) return false;
    const SetupVertex* v[3] = {&vin[0], &vin[1], &vin[2]};
    if (area < 0) {
        std::swap(v[1], v[2]);
        area = -area;
    }
    int64_t minx = std::min({v[0]->x, v[1]->x, v[2]->x}), maxx = std::max({v[0]->x, v[1]->x, v[2]->x});
    int64_t miny = std::min({v[0]->y, v[1]->y, v[2]->y}), maxy = std::max({v[0]->y, v[1]->y, v[2]->y});
    const int64_t half = limits::kSubpixel / 2;
    // Pixels whose centre (px*256 + 128) lies within the box.
    int64_t x0 = floor_subpixel(minx - half + limits::kSubpixel - 1);
    int64_t x1 = floor_subpixel(maxx - half);
    int64_t y0 = floor_subpixel(miny - half + limits::kSubpixel - 1);
    int64_t y1 = floor_subpixel(maxy - half);
    const PixelBox w = writable_box(opt, region);
    x0 = std::max<int64_t>(x0, w.x0);
    y0 = std::max<int64_t>(y0, w.y0);
    x1 = std::min<int64_t>(x1, w.x1);
    y1 = std::min<int64_t>(y1, w.y1);
    if (x0 > x1 || y0 > y1) return false;

    for (int k = 0; k < 3; ++k) {
        const SetupVertex& a = *v[(k + 1) % 3];
        const SetupVertex& b = *v[(k + 2) % 3];
        int64_t dx = b.x - a.x, dy = b.y - a.y;
        t.a[k] = int32_t(-dy);
        t.b[k] = int32_t(dx);
        t.c[k] = dy * a.x - dx * a.y;
        bool top = dy == 0 && dx > 0;
        bool left = dy < 0;
        t.t[k] = (top || left) ? 0 : 1;
    }
    t.x0 = int32_t(x0);
    t.y0 = int32_t(y0);
    t.x1 = int32_t(x1);
    t.y1 = int32_t(y1);
    t.inv_area = 1.0f / float(area);
    t.z[0] = v[0]->z;
    t.z[1] = v[1]->z - v[0]->z;
    t.z[2] = v[2]->z - v[0]->z;
    t.w[0] = v[0]->inv_w;
    t.w[1] = v[1]->inv_w - v[0]->inv_w;
    t.w[2] = v[2]->inv_w - v[0]->inv_w;
    t.u[0] = v[0]->u;
    t.u[1] = v[1]->u - v[0]->u;
    t.u[2] = v[2]->u - v[0]->u;
    t.v[0] = v[0]->v;
    t.v[1] = v[1]->v - v[0]->v;
    t.v[2] = v[2]->v - v[0]->v;
    t.prim = (tri + 1) | (front ? 0u : kBackFaceBit);
    t.object = mesh.object_of(tri);
    t.material = mesh.material_of(tri);
    t.cutout = 0;
    if (!mesh.materials.empty()) {
        const Material& m = mesh.materials[t.material];
        t.cutout = (m.alpha_cutoff > 0.0f && m.texture >= 0 && !mesh.uvs.empty()) ? 1 : 0;
    }
    t.simd = fits_int32(t) ? 1 : 0;
    return true;
}

// A clip-space polygon vertex, with its barycentrics in the original triangle.
struct ClipVertex {
    double x, y, z, w, b1, b2;
};

bool less(const ClipVertex& p, const ClipVertex& q) {
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return p.w < q.w;
}

// Signed distance to clip plane `k` (inside >= 0).
double plane_distance(const ClipVertex& p, int k, double gx, double gy) {
    switch (k) {
    case 0:
        return p.z + p.w;
    case 1:
        return p.w - p.z;
    case 2:
        return p.x + gx * p.w;
    case 3:
        return gx * p.w - p.x;
    case 4:
        return p.y + gy * p.w;
    default:
        return gy * p.w - p.y;
    }
}

// Where edge pq crosses the plane, computed from the lesser endpoint so two
// triangles sharing the edge get the very same point.
ClipVertex intersect(const ClipVertex& p, double dp, const ClipVertex& q, double dq) {
    const ClipVertex *a = &p, *b = &q;
    double da = dp, db = dq;
    if (less(q, p)) {
        std::swap(a, b);
        std::swap(da, db);
    }
    double s = da / (da - db);
    return {a->x + (b->x - a->x) * s, a->y + (b->y - a->y) * s,    a->z + (b->z - a->z) * s,
            a->w + (b->w - a->w) * s, a->b1 + (b->b1 - a->b1) * s, a->b2 + (b->b2 - a->b2) * s};
}

} // namespace

ClipMesh::Screen project_vertex(double x, double y, double z, double w, int width, int height);

namespace {

SetupVertex unclipped_vertex(const ClipMesh::Screen& s, int i, int64_t ox, int64_t oy) {
    return {s.x - ox, s.y - oy, s.z, s.inv_w, i == 1 ? s.inv_w : 0.0f, i == 2 ? s.inv_w : 0.0f};
}

// Clips the triangle (Sutherland-Hodgman against the planes some vertex is
// outside of) and appends the setups of the resulting fan.
[[gnu::noinline]] void setup_clipped(const ClipMesh& cm, uint32_t tri, const DrawOptions& opt,
                                     const Rect& region, int64_t ox, int64_t oy, std::vector<TriSetup>& out) {
    const Mesh& mesh = *cm.mesh;
    const uint32_t* idx = &mesh.indices[size_t(tri) * 3];
    ClipVertex poly[2][12];
    int n = 3;
    for (int i = 0; i < 3; ++i) {
        const glm::vec4& c = cm.clip[idx[i]];
        poly[0][i] = {c.x, c.y, c.z, c.w, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0};
    }
    const double gx = 1.0 + 2.0 * limits::kGuardBand / double(cm.camera.width);
    const double gy = 1.0 + 2.0 * limits::kGuardBand / double(cm.camera.height);
    int cur = 0;
    for (int k = 0; k < 6 && n >= 3; ++k) {
        double d[12];
        bool outside = false;
        for (int i = 0; i < n; ++i) {
            d[i] = plane_distance(poly[cur][i], k, gx, gy);
            outside |= d[i] < 0.0;
        }
        if (!outside) continue;
        int m = 0;
        for (int i = 0; i < n; ++i) {
            int j = (i + 1) % n;
            if (d[i] >= 0.0) poly[cur ^ 1][m++] = poly[cur][i];
            if ((d[i] >= 0.0) != (d[j] >= 0.0))
                poly[cur ^ 1][m++] = intersect(poly[cur][i], d[i], poly[cur][j], d[j]);
        }
        cur ^= 1;
        n = m;
    }
    if (n < 3) return;
    SetupVertex sv[12];
    for (int i = 0; i < n; ++i) {
        const ClipVertex& p = poly[cur][i];
        ClipMesh::Screen q = project_vertex(p.x, p.y, p.z, p.w, cm.camera.width, cm.camera.height);
        if (q.outcode & kOutNonFinite) return;
        sv[i] = {q.x - ox, q.y - oy, q.z, q.inv_w, float(p.b1) * q.inv_w, float(p.b2) * q.inv_w};
    }
    for (int i = 1; i + 1 < n; ++i) {
        SetupVertex v[3] = {sv[0], sv[i], sv[i + 1]};
        TriSetup t;
        if (emit(v, tri, mesh, opt, region, t)) out.push_back(t);
    }
}

} // namespace

bool setup_unclipped(const ClipMesh& cm, uint32_t tri, const DrawOptions& opt, const Rect& region, int64_t ox,
                     int64_t oy, TriSetup& t) {
    const uint32_t* idx = &cm.mesh->indices[size_t(tri) * 3];
    SetupVertex v[3];
    for (int i = 0; i < 3; ++i) v[i] = unclipped_vertex(cm.screen[idx[i]], i, ox, oy);
    return emit(v, tri, *cm.mesh, opt, region, t);
}

void bin_clipped(const ClipMesh& cm, uint32_t tri, const DrawOptions& opt, const Rect& region, int64_t ox,
                 int64_t oy, std::vector<TriSetup>& clipped) {
    setup_clipped(cm, tri, opt, region, ox, oy, clipped);
}

} // namespace canopy::raster::detail
