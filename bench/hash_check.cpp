// bench/hash_check: `canopy_bench --hash` prints a hash of every G-buffer
// array and of the shaded image for the benchmark's scenes, so a speed-up can
// be checked byte for byte on the very frames it is measured on (compare the
// output before and after a change; the goldens cover only small scenes).
#include "bench/hash_check.hpp"

#include <cstdio>
#include <cstring>

#include "bench/fill_scene.hpp"
#include "bench/sphere.hpp"
#include "raster/gbuffer.hpp"
#include "raster/image.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::bench {
namespace {

// FNV-1a, 64 bits: enough to tell two frames apart, no dependency.
template <typename T>
uint64_t fnv(const std::vector<T>& v) {
    uint64_t h = 1469598103934665603ull;
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    for (size_t i = 0, n = v.size() * sizeof(T); i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

void hash_one(const char* name, const raster::Mesh& mesh, const raster::Camera& cam, int threads,
              raster::Cull cull) {
    raster::ThreadPool pool(threads);
    raster::GBuffer g;
    raster::ImageRGBA8 image(cam.width, cam.height);
    raster::ClipMesh clip = raster::transform(mesh, cam, pool);
    raster::DrawOptions draw;
    draw.cull = cull;
    if (!raster::rasterize(clip, draw, g, pool)) {
        std::printf("%-12s thr %d cull %d: rasterize failed\n", name, threads, int(cull));
        return;
    }
    raster::shade_phong(clip, g, raster::default_lights(), {}, image, pool);
    raster::ImageRGBA8 fused;
    const bool same = raster::render_phong(clip, draw, raster::default_lights(), {}, fused, pool) &&
                      fused.pixels == image.pixels;
    std::printf("%-12s thr %d cull %d: depth %016llx id %016llx prim %016llx b1 %016llx b2 %016llx image "
                "%016llx%s\n",
                name, threads, int(cull), (unsigned long long)fnv(g.depth), (unsigned long long)fnv(g.id),
                (unsigned long long)fnv(g.prim), (unsigned long long)fnv(g.b1), (unsigned long long)fnv(g.b2),
                (unsigned long long)fnv(image.pixels), same ? "" : " render_phong DIFFERS");
}

} // namespace

void print_hashes(int width, int height) {
    const raster::Camera cam = raster::frame_bounds(glm::vec3(-1.0f), glm::vec3(1.0f), {0.0f, 0.0f, -1.0f},
                                                    {0.0f, 1.0f, 0.0f}, 35.0f, width, height);
    // A camera inside the sphere's reach: triangles cross the near plane and get clipped.
    const raster::Camera near =
        raster::look_at({0.3f, 0.2f, 1.2f}, {0, 0, 0}, {0, 1, 0}, 70.0f, width, height, 0.5f, 10.0f);
    for (uint64_t n : {10000ull, 100000ull, 1000000ull}) {
        raster::Mesh mesh = make_uv_sphere(n);
        char name[32];
        std::snprintf(name, sizeof name, "sphere %llu", (unsigned long long)n);
        for (int t : {1, 2}) hash_one(name, mesh, cam, t, raster::Cull::None);
        hash_one(name, mesh, cam, 1, raster::Cull::Front);
        std::snprintf(name, sizeof name, "near %llu", (unsigned long long)n);
        hash_one(name, mesh, near, 1, raster::Cull::None);
    }
    FillScene s = make_fill_scene(100000, width, height, 1);
    for (int t : {1, 2}) hash_one("fill 100k", s.mesh, s.camera, t, raster::Cull::None);
}

} // namespace canopy::bench
