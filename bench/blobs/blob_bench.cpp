// canopy_blob_bench: one blob-style frame of the default tree, stage by
// stage, at 1 and 2 threads; medians over rounds, and the peak resident
// memory of the process.
//   canopy_blob_bench [--size N] [--rounds R] [--preset NAME] [--samples S] [--hashes 0|1]
// (--samples: per pixel of the timed frames, 1, 4, 8 or 16; the hashes are
// always of one-sample frames)
// Last, FNV-1a hashes of the frame's bytes under a few option sets (and of
// every --passes image), so a speed-up can show it left the bytes alone.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/pair_options.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "plant/presets.hpp"
#include "raster/samples.hpp"

using namespace canopy;

static double cpu_seconds() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
           1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

static uint64_t fnv1a(const std::vector<uint8_t>& bytes, uint64_t h = 1469598103934665603ull) {
    for (uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
    return h;
}

static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

int main(int argc, char** argv) {
    int size = 1024, rounds = 15, hashes = 1, samples = 1;
    std::string preset = "broadleaf";
    const char* usage = "usage: canopy_blob_bench [--size N] [--rounds R] [--preset NAME] [--samples "
                        "1|4|8|16] [--hashes 0|1]\n"
                        "  (BENCH_THREADS=1 or 2 in the environment: that thread count alone)\n";
    if (const auto rc = canopy::bench::lone_option(argc, argv, usage)) return *rc;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--size"))
            size = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--rounds"))
            rounds = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--hashes"))
            hashes = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--preset"))
            preset = argv[i + 1];
        else if (!std::strcmp(argv[i], "--samples"))
            samples = std::atoi(argv[i + 1]);
        else {
            std::fprintf(stderr, "canopy_blob_bench: unknown option %s\n%s", argv[i], usage);
            return 2;
        }
    }
    const plant::Preset* p = plant::find_preset(preset);
    if (!p || size < 16 || rounds < 1 || !raster::valid_sample_count(samples)) {
        std::fputs(usage, stderr);
        return 2;
    }
    auto grown = plant::grow_preset(*p);
    if (!grown) return 1;
    const plant::Bounds b = plant::bounds_of(grown->model);
    const raster::Camera cam =
        raster::frame_bounds(glm::vec3(b.min), glm::vec3(b.max), -glm::vec3(p->camera_direction),
                             glm::vec3(0, 1, 0), 35.0f, size, size, 1.05f);
    npr::blobs::BlobOptions o;
    o.division_diameter = p->division_diameter;
    auto t0 = std::chrono::steady_clock::now();
    auto scene = npr::blobs::build_blob_scene(grown->model, o);
    const double scene_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!scene) {
        std::fprintf(stderr, "%s\n", scene.error().to_string().c_str());
        return 1;
    }
    std::printf(
        "blob frame: preset %s, %dx%d, %zu blobs, %zu triangles (%zu structure), %zu vertices; scene build "
        "(group + mesh, once per tree) %.2f ms\n",
        preset.c_str(), size, size, scene->leafy.size(), scene->mesh.mesh.triangle_count(),
        scene->structure_triangles.size(), scene->mesh.mesh.positions.size(), scene_s * 1e3);
    std::printf("medians of %d rounds at %d sample(s) per pixel, ms (stages: thread time summed over blobs; "
                "FRAME wall, CPU process time)\n",
                rounds, samples);
    std::printf("%-8s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s\n", "threads", "structure", "grp-rend",
                "shrink", "spline", "geometry", "shading", "combine", "outline", "attach", "composite",
                "FRAME", "CPU");
    double best[2][2] = {{1e30, 1e30}, {1e30, 1e30}}; // per thread count: the best round's FRAME, CPU
    for (int threads : {1, 2}) {
        if (const char* only = std::getenv("BENCH_THREADS"); only && std::atoi(only) != threads) continue;
        raster::ThreadPool pool(threads);
        std::vector<double> c[12];
        // Kept from round to round, as canopy animate keeps them from frame
        // to frame: a fresh frame's first touch of its pages is not drawing.
        npr::blobs::BlobFrame f;
        npr::blobs::BlobWorkspace workspace;
        raster::ImageRGBA8 image;
        for (int r = 0; r < rounds + 1; ++r) {
            const double cpu0 = cpu_seconds();
            npr::blobs::BlobRenderOptions how;
            how.samples = samples;
            how.workspace = &workspace;
            how.image = &image;
            const Status st = npr::blobs::render_blobs_into(scene.value(), o, cam, pool, f, how);
            const double cpu = cpu_seconds() - cpu0;
            if (!st) return 1;
            if (r == 0) continue; // warm-up
            const auto& t = f.times;
            const double v[11] = {t.structure, t.group_render, t.shrink_wrap, t.spline,
                                  t.geometry,  t.shading,      t.combine,     t.outline,
                                  t.attach,    t.composite,    t.total};
            for (int k = 0; k < 11; ++k) c[k].push_back(v[k] * 1e3);
            c[11].push_back(cpu * 1e3);
            best[threads - 1][0] = std::min(best[threads - 1][0], t.total * 1e3);
            best[threads - 1][1] = std::min(best[threads - 1][1], cpu * 1e3);
        }
        std::printf("%-8d", threads);
        for (int k = 0; k < 12; ++k) std::printf(" %9.2f", median(c[k]));
        std::printf("\n");
    }
    // On a busy machine the best round is the closest to an idle one.
    std::printf("best round, ms:");
    const char* sep = "";
    for (int k = 0; k < 2; ++k) {
        if (best[k][0] >= 1e30) continue; // not run (BENCH_THREADS)
        std::printf("%s %d thread%s FRAME %.2f CPU %.2f", sep, k + 1, k ? "s" : "", best[k][0], best[k][1]);
        sep = ";";
    }
    std::printf("\n");
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("peak resident memory: %.1f MB\n", double(ru.ru_maxrss) / 1024.0);
    if (!hashes) return 0;
    struct Variant {
        const char* name;
        void (*set)(npr::blobs::BlobOptions&);
    };
    const Variant variants[] = {
        {"default", [](npr::blobs::BlobOptions&) {}},
        {"silhouettes", [](npr::blobs::BlobOptions& v) { v.silhouettes = true; }},
        {"scalar-reference", [](npr::blobs::BlobOptions& v) { v.scalar_reference = true; }},
        {"detail-0.4", [](npr::blobs::BlobOptions& v) { v.detail = 0.4f; }},
    };
    raster::ThreadPool two(2);
    for (const Variant& v : variants) {
        npr::blobs::BlobOptions vo = o;
        v.set(vo);
        auto f = npr::blobs::render_blobs(scene.value(), vo, cam, two);
        if (!f) return 1;
        std::printf("frame hash %-16s %016llx\n", v.name, (unsigned long long)fnv1a(f->image.pixels));
    }
    {
        npr::blobs::BlobPasses passes;
        auto f = npr::blobs::render_blobs(scene.value(), o, cam, two, &passes);
        if (!f) return 1;
        uint64_t h = fnv1a(f->image.pixels);
        h = fnv1a(passes.structure.pixels, h);
        for (const auto& g : passes.groups)
            for (const raster::ImageRGBA8* im :
                 {&g.group, &g.shrink, &g.peaks, &g.side, &g.abstract, &g.mask, &g.detail, &g.billboard})
                h = fnv1a(im->pixels, h);
        std::printf("frame hash %-16s %016llx\n", "passes", (unsigned long long)h);
    }
    {
        // Closer in and off centre: the frame edges cut through groups and the trunk.
        const glm::vec3 span = glm::vec3(b.max - b.min);
        const raster::Camera near_cam = raster::frame_bounds(
            glm::vec3(b.min) + span * glm::vec3(0.3f, 0.35f, 0.3f),
            glm::vec3(b.max) - span * glm::vec3(0.25f, 0.3f, 0.3f), -glm::vec3(p->camera_direction),
            glm::vec3(0, 1, 0), 35.0f, size, size * 3 / 4, 0.8f);
        auto f = npr::blobs::render_blobs(scene.value(), o, near_cam, two);
        if (!f) return 1;
        std::printf("frame hash %-16s %016llx\n", "cut-by-edges", (unsigned long long)fnv1a(f->image.pixels));
    }
    return 0;
}
