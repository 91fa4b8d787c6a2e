#include "bench/ours.hpp"

#include "bench/timing.hpp"
#include "raster/gbuffer.hpp"
#include "raster/image.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::bench {

Result<OursRun> ours_draw(const raster::Mesh& mesh, const raster::Camera& camera, bool shade, int threads,
                          int frames, std::vector<uint8_t>* rgba, int samples) {
    raster::ThreadPool pool(threads);
    raster::GBuffer g;
    raster::ImageRGBA8 image(camera.width, camera.height);
    const raster::LightSet lights = raster::default_lights();
    raster::DrawOptions draw;
    draw.samples = shade ? samples : 1;
    const raster::ShadeOptions shading;
    raster::ClipMesh clip; // kept between frames, as the G-buffer
    OursRun run;
    for (int f = -1; f < frames; ++f) { // frame -1: the untimed warm-up (first-touch of the buffers)
        double c0 = process_cpu_ms();
        auto t0 = Clock::now();
        raster::transform(mesh, camera, pool, clip);
        auto t1 = Clock::now();
        Status st = shade ? raster::render_phong(clip, draw, lights, shading, image, pool)
                          : raster::rasterize(clip, draw, g, pool);
        auto t2 = Clock::now();
        if (!st) return st.error();
        double c1 = process_cpu_ms();
        if (f < 0) continue;
        run.transform_ms.push_back(ms_between(t0, t1));
        run.draw_ms.push_back(ms_between(t1, t2));
        run.total_ms.push_back(ms_between(t0, t2));
        run.cpu_ms.push_back(c1 - c0);
    }
    // The background is transparent: a pixel is covered iff it is opaque.
    if (shade)
        for (size_t i = 3; i < image.pixels.size(); i += 4) run.covered += image.pixels[i] != 0;
    else
        for (uint32_t p : g.prim) run.covered += p != 0;
    if (rgba && shade) *rgba = image.pixels;
    return run;
}

} // namespace canopy::bench
