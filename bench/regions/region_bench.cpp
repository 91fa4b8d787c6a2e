// canopy_region_bench: one colour-region frame of the default tree at
// 1024x1024 (oil preset), 1 and 2 threads, median of N runs (default 15):
//   full      render_regions(model, ...): facing, clusters, mesh, raster, colours
//   prepared  render_regions(geometry, ...): the mesh prepared once (the eye
//             and facing rate fixed), then per frame SLFs, colours, transform,
//             raster, lookup and branches
//   reused    prepared, with a G-buffer kept from frame to frame (which a plain
//             frame no longer draws into: it is resolved tile by tile)
//   full Nx, prep Nx  the same at N samples per pixel (--samples)
//   prepare   prepare_region_geometry alone (facing, clusters, meshing)
//   prepare/s the same with the shot's shading made once (canopy animate's way)
//   shading   prepare_region_shading alone (clusters, spherical sums, centre, age)
//   slf light, colours, transform, raster: stages of a prepared frame
// Wall-clock medians; the first run of each is dropped (caches, allocator).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "npr/regions/palette.hpp"
#include "npr/regions/render_regions.hpp"
#include "npr/regions/slf.hpp"
#include "npr/regions/synthesis.hpp"
#include "plant/presets.hpp"
#include "raster/gbuffer.hpp"
#include "raster/rasterizer.hpp"

using namespace canopy;

namespace {

struct Stats {
    double median = 0, min = 0, max = 0, cpu = 0; // wall ms; cpu = median process CPU ms (all threads)
};

double cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

template <typename Fn>
Stats measure(int runs, Fn fn) {
    std::vector<double> ms, cpu;
    for (int r = 0; r < runs + 1; ++r) {
        const double c0 = cpu_ms();
        auto a = std::chrono::steady_clock::now();
        if (!fn()) std::exit(1);
        double d = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
        if (r > 0) ms.push_back(d), cpu.push_back(cpu_ms() - c0);
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu.begin(), cpu.end());
    return {ms[ms.size() / 2], ms.front(), ms.back(), cpu[cpu.size() / 2]};
}

void print(const char* what, int threads, Stats s, int runs) {
    std::printf("  %-9s %d thread(s): median %6.2f ms (min %6.2f, max %6.2f; CPU %6.2f ms; %d runs)\n", what,
                threads, s.median, s.min, s.max, s.cpu, runs);
}

} // namespace

int main(int argc, char** argv) {
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
    const plant::Preset* p = plant::find_preset(plant::kDefaultPreset);
    auto t = plant::grow_preset(*p);
    if (!t) return std::fprintf(stderr, "%s\n", t.error().to_string().c_str()), 1;
    auto b = plant::bounds_of(t->model);
    raster::Camera cam = raster::frame_bounds(glm::vec3(b.min), glm::vec3(b.max),
                                              glm::vec3(p->camera_direction), {0, 1, 0}, 35.0f, 1024, 1024);
    auto o = npr::regions::region_preset("oil");
    auto geo = npr::regions::prepare_region_geometry(t->model, *o, cam);
    if (!geo) return std::fprintf(stderr, "%s\n", geo.error().to_string().c_str()), 1;
    std::printf("regions 1024x1024, oil, %zu leaves, %zu triangles\n", t->model.leaves.size(),
                geo->mesh.triangle_count());
    auto fail = [](const Error& e) {
        std::fprintf(stderr, "%s\n", e.to_string().c_str());
        return false;
    };
    for (int threads : {1, 2}) {
        raster::ThreadPool pool(threads);
        print("full", threads,
              measure(runs,
                      [&] {
                          auto f = npr::regions::render_regions(t->model, *o, cam, pool);
                          return f ? true : fail(f.error());
                      }),
              runs);
        print("prepared", threads,
              measure(runs,
                      [&] {
                          auto f = npr::regions::render_regions(*geo, *o, cam, pool);
                          return f ? true : fail(f.error());
                      }),
              runs);
        // Multisampled (raster/samples.hpp), side by side with the above.
        for (int samples : {4, 16}) {
            npr::regions::RegionRenderOptions ms;
            ms.samples = samples;
            const std::string full = "full " + std::to_string(samples) + "x";
            const std::string prep = "prep " + std::to_string(samples) + "x";
            print(full.c_str(), threads,
                  measure(runs,
                          [&] {
                              auto f = npr::regions::render_regions(t->model, *o, cam, pool, nullptr, ms);
                              return f ? true : fail(f.error());
                          }),
                  runs);
            print(prep.c_str(), threads,
                  measure(runs,
                          [&] {
                              auto f = npr::regions::render_regions(*geo, *o, cam, pool, nullptr, ms);
                              return f ? true : fail(f.error());
                          }),
                  runs);
        }
        raster::GBuffer scratch;
        npr::regions::RegionRenderOptions reuse;
        reuse.gbuffer = &scratch;
        print("reused", threads,
              measure(runs,
                      [&] {
                          auto f = npr::regions::render_regions(*geo, *o, cam, pool, nullptr, reuse);
                          return f ? true : fail(f.error());
                      }),
              runs);
        print("prepare", threads,
              measure(runs,
                      [&] {
                          auto g = npr::regions::prepare_region_geometry(t->model, *o, cam);
                          return g ? true : fail(g.error());
                      }),
              runs);
        // As canopy animate prepares a frame: the SLFs' clusters and
        // spherical sums made once for the shot (prepare_region_shading).
        auto shading = npr::regions::prepare_region_shading(t->model);
        if (!shading) return fail(shading.error()), 1;
        print("prepare/s", threads,
              measure(runs,
                      [&] {
                          auto g = npr::regions::prepare_region_geometry(t->model, *o, cam, {}, nullptr,
                                                                         &*shading);
                          return g ? true : fail(g.error());
                      }),
              runs);
        print("shading", threads,
              measure(runs,
                      [&] {
                          auto s = npr::regions::prepare_region_shading(t->model);
                          return s ? true : fail(s.error());
                      }),
              runs);
        // Stages of a prepared frame.
        const glm::dvec3 light = npr::regions::light_direction(o->light_latitude, o->light_longitude, &cam);
        npr::regions::SlfTable slfs;
        print("slf light", threads,
              measure(runs,
                      [&] {
                          slfs = npr::regions::slfs_for_light(geo->slf_basis, light);
                          return true;
                      }),
              runs);
        print("colours", threads,
              measure(runs, [&] { return !npr::regions::leaf_colours(*o, slfs).empty(); }), runs);
        raster::ClipMesh cm;
        print("transform", threads,
              measure(runs,
                      [&] {
                          cm = raster::transform(geo->mesh, cam, pool);
                          return true;
                      }),
              runs);
        raster::GBuffer g;
        print("raster", threads, measure(runs, [&] { return raster::rasterize(cm, {}, g, pool).ok(); }),
              runs);
    }
    return 0;
}
