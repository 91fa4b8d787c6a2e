#include "bench/ours.hpp"

#include "bench/timing.hpp"
#include "raster/gbuffer.hpp"
#include "raster/image.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::bench {

Result<OursRun> ours_draw(const raster::Mesh& mesh, const raster::Camera& camera, bool shade, int threads,
                          int frames, std::vector<uint8_t>* rgba) {
    raster::ThreadPool pool(threads);
    raster::GBuffer g;
    raster::ImageRGBA8 image(camera.width, camera.height);
    const raster::LightSet lights = raster::default_lights();
    const raster::DrawOptions draw;
    const raster::ShadeOptions shading;
    raster::ClipMesh clip; // kept between frames, as the G-buffer
    OursRun run;
    for (int f = -1; f < frames; ++f) { // frame -1: the untimed warm-up (first-touch of the buffers)
        double c0 = process_cpu_ms();
        auto t0 = Clock::now();
        raster::transform(mesh, camera, pool, clip);
        auto t1 = Clock::now();
        Status st = raster::rasterize(clip, draw, g, pool);
        auto t2 = Clock::now();
        if (!st) return st.error();
        if (shade) raster::shade_phong(clip, g, lights, shading, image, pool);
        auto t3 = Clock::now();
        double c1 = process_cpu_ms();
        if (f < 0) continue;
        run.transform_ms.push_back(ms_between(t0, t1));
        run.raster_ms.push_back(ms_between(t1, t2));
        run.shade_ms.push_back(ms_between(t2, t3));
        run.total_ms.push_back(ms_between(t0, t3));
        run.cpu_ms.push_back(c1 - c0);
    }
    for (uint32_t p : g.prim) run.covered += p != 0;
    if (rgba && shade) *rgba = image.pixels;
    return run;
}

} // namespace canopy::bench
