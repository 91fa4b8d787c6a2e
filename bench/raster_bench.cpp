// bench/raster_bench: Canopy's rasterizer side by side with Mesa's llvmpipe.
//
// One run measures both renderers on the same machine at the same time, on
// the same meshes through the same camera matrices, and prints medians and
// the ratio llvmpipe / ours (above 1: we are faster). See docs/benchmarks.md
// for what is measured and why it is fair. Never part of ctest: timings are
// not tests.
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bench/fill_scene.hpp"
#include "bench/frame_compare.hpp"
#include "bench/hash_check.hpp"
#include "bench/llvmpipe.hpp"
#include "bench/ours.hpp"
#include "bench/peer_process.hpp"
#include "bench/sphere.hpp"
#include "bench/timing.hpp"
#include "raster/camera.hpp"
#include "raster/samples.hpp"

using namespace canopy;
using namespace canopy::bench;

namespace {

struct Options {
    bool quick = false;
    bool peer = true;
    bool hash = false;
    std::vector<uint64_t> sizes = {10000, 100000, 1000000};
    std::vector<int> threads = {1, 2};
    std::vector<int> samples = {1}; // per pixel, sphere table (raster/samples.hpp)
    int frames = 0;                 // 0 = by size
    int rounds = 0;                 // ours and llvmpipe alternate this many times; 0 = 3, or 1 with --quick
    int width = 1024, height = 1024;
    uint32_t fill_triangles = 100000;
    double fill_min_area = 10.0, fill_max_area = 500.0; // pixels
    uint64_t seed = 1;
    std::string dump; // folder for PPM images, empty = none
};

const char* kUsage = R"(usage: canopy_bench [options]
  --quick            few frames and a small fill test (a smoke test, not a measurement)
  --sizes LIST       sphere sizes in triangles, e.g. 10k,100k,1M (default)
  --threads LIST     thread counts, e.g. 1,2 (default)
  --samples LIST     samples per pixel of the sphere frames, e.g. 1,4 (default 1): ours resolve as
                     they shade, llvmpipe draws into a multisampled FBO and blits it
  --frames N         timed frames per round (default 5; 3 from 500k triangles; fill test 3)
  --rounds N         ours and llvmpipe take turns N times, medians over all (default 3)
  --resolution WxH   frame size (default 1024x1024)
  --fill N           triangles in the fill-rate test (default 100000; 0 = skip it)
  --fill-area A-B    triangle areas of the fill-rate test in pixels (default 10-500)
  --seed N           seed of the fill-rate scene (default 1)
  --no-peer          measure Canopy only, no llvmpipe
  --dump DIR         write each 1-thread sphere frame of both renderers as PPM to DIR
  --hash             print hashes of our G-buffers and images of the bench scenes, and exit
)";

bool parse_count(const std::string& s, uint64_t* out) {
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || !(v > 0.0)) return false;
    std::string suffix(end);
    if (suffix == "k" || suffix == "K") {
        v *= 1e3;
    } else if (suffix == "m" || suffix == "M") {
        v *= 1e6;
    } else if (!suffix.empty()) {
        return false;
    }
    if (v > 4e9) return false;
    *out = uint64_t(v + 0.5);
    return true;
}

template <typename T>
bool parse_list(const std::string& s, std::vector<T>* out) {
    out->clear();
    size_t at = 0;
    while (at <= s.size()) {
        size_t comma = s.find(',', at);
        if (comma == std::string::npos) comma = s.size();
        uint64_t v;
        if (!parse_count(s.substr(at, comma - at), &v)) return false;
        out->push_back(T(v));
        at = comma + 1;
    }
    return !out->empty();
}

// Returns false (after printing why) when the arguments are wrong.
bool parse_args(int argc, char** argv, Options* o) {
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&](std::string* v) {
            if (i + 1 >= argc) return false;
            *v = argv[++i];
            return true;
        };
        std::string v;
        uint64_t n = 0;
        bool ok = true;
        if (a == "--quick") {
            o->quick = true;
        } else if (a == "--hash") {
            o->hash = true;
        } else if (a == "--no-peer") {
            o->peer = false;
        } else if (a == "--sizes") {
            ok = value(&v) && parse_list(v, &o->sizes);
            for (uint64_t n_tris : o->sizes) ok = ok && n_tris <= 50000000; // ~3 GB of mesh and buffers
        } else if (a == "--threads") {
            ok = value(&v) && parse_list(v, &o->threads);
            for (int t : o->threads) ok = ok && t >= 1 && t <= 256;
        } else if (a == "--samples") {
            ok = value(&v) && parse_list(v, &o->samples);
            for (int k : o->samples) ok = ok && raster::valid_sample_count(k);
        } else if (a == "--frames") {
            ok = value(&v) && parse_count(v, &n) && n <= 10000;
            o->frames = int(n);
        } else if (a == "--rounds") {
            ok = value(&v) && parse_count(v, &n) && n <= 1000;
            o->rounds = int(n);
        } else if (a == "--fill") {
            ok = value(&v) && (v == "0" || (parse_count(v, &n) && n <= 100000000));
            o->fill_triangles = v == "0" ? 0 : uint32_t(n);
        } else if (a == "--fill-area") {
            ok = value(&v) && std::sscanf(v.c_str(), "%lf-%lf", &o->fill_min_area, &o->fill_max_area) == 2 &&
                 o->fill_min_area >= 0.5 && o->fill_max_area >= o->fill_min_area;
        } else if (a == "--seed") {
            ok = value(&v) && (v == "0" || parse_count(v, &o->seed));
            if (v == "0") o->seed = 0;
        } else if (a == "--resolution") {
            ok = value(&v) && std::sscanf(v.c_str(), "%dx%d", &o->width, &o->height) == 2 && o->width > 0 &&
                 o->height > 0 && o->width <= 16384 && o->height <= 16384;
        } else if (a == "--dump") {
            ok = value(&v);
            o->dump = v;
        } else if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        } else {
            std::fprintf(stderr, "canopy_bench: unknown option '%s'\n%s", a.c_str(), kUsage);
            return false;
        }
        if (!ok) {
            std::fprintf(stderr, "canopy_bench: bad or missing value for %s\n%s", a.c_str(), kUsage);
            return false;
        }
    }
    if (o->fill_max_area > 0.25 * double(o->width) * double(o->height)) {
        std::fprintf(stderr, "canopy_bench: --fill-area: triangles larger than a quarter of the frame\n");
        return false;
    }
    return true;
}

raster::Camera sphere_camera(int w, int h) {
    return raster::frame_bounds(glm::vec3(-1.0f), glm::vec3(1.0f), {0.0f, 0.0f, -1.0f}, {0.0f, 1.0f, 0.0f},
                                35.0f, w, h);
}

// Pixels a perfect unit sphere covers through `cam` (a circle on the axis):
// a yardstick for both renderers' coverage.
double expected_sphere_pixels(const raster::Camera& cam) {
    double d = glm::length(glm::dvec3(cam.eye));
    double t = (1.0 / d) / std::sqrt(1.0 - 1.0 / (d * d)); // tan(asin(1/d))
    double r = 0.5 * double(cam.height) * double(cam.proj[1][1]) * t;
    return 3.14159265358979323846 * r * r;
}

// The child: `--peer-child sphere N W H FRAMES SAMPLES [PPM]` or `--peer-child fill N W H FRAMES SEED MIN
// MAX`.
int peer_child_main(int argc, char** argv) {
    if (argc < 7)
        return write_peer_report(make_error(ErrorKind::InvalidInput, "bad child arguments"), stdout);
    std::string kind = argv[2];
    uint64_t n = std::strtoull(argv[3], nullptr, 10);
    int w = std::atoi(argv[4]), h = std::atoi(argv[5]), frames = std::atoi(argv[6]);
    if (kind == "sphere") {
        raster::Mesh mesh = make_uv_sphere(n);
        std::vector<uint8_t> rgba;
        if (argc < 8)
            return write_peer_report(make_error(ErrorKind::InvalidInput, "bad child arguments"), stdout);
        const int samples = std::atoi(argv[7]);
        bool dump = argc > 8;
        auto run = llvmpipe_draw(mesh, sphere_camera(w, h), PeerShading::Phong, PhongRig{}, frames,
                                 dump ? &rgba : nullptr, samples);
        if (run && dump && !write_ppm(argv[8], w, h, rgba))
            std::fprintf(stderr, "canopy_bench: cannot write %s\n", argv[8]);
        return write_peer_report(run, stdout);
    }
    if (kind == "fill" && argc > 9) {
        FillScene s = make_fill_scene(uint32_t(n), w, h, std::strtoull(argv[7], nullptr, 10),
                                      std::strtod(argv[8], nullptr), std::strtod(argv[9], nullptr));
        return write_peer_report(llvmpipe_draw(s.mesh, s.camera, PeerShading::Flat, PhongRig{}, frames),
                                 stdout);
    }
    return write_peer_report(make_error(ErrorKind::InvalidInput, "bad child arguments"), stdout);
}

// A double as text that reads back to the same value (the child must build the same scene).
std::string exact(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

int frames_for(const Options& o, uint64_t triangles) {
    if (o.frames > 0) return o.frames;
    if (o.quick) return triangles >= 500000 ? 2 : 3;
    return triangles >= 500000 ? 3 : 5;
}

std::string human(uint64_t n) {
    char b[32];
    if (n >= 1000000) {
        std::snprintf(b, sizeof b, "%.2fM", double(n) / 1e6);
    } else if (n >= 1000) {
        std::snprintf(b, sizeof b, "%.1fk", double(n) / 1e3);
    } else {
        std::snprintf(b, sizeof b, "%llu", static_cast<unsigned long long>(n));
    }
    return b;
}

// llvmpipe's thread count for our `threads`: with LP_NUM_THREADS=0 it
// rasterizes on the calling thread alone, as our ThreadPool(1) does.
int lp_threads_for(int threads) {
    return threads == 1 ? 0 : threads;
}

struct Failures {
    int count = 0;
    void note(const char* fmt, const std::string& what) {
        std::fprintf(stderr, fmt, what.c_str());
        ++count;
    }
};

// Appends `next` to `into` (the first error wins).
void merge(Result<OursRun>& into, Result<OursRun> next) {
    if (!into || !next) {
        if (into) into = next.error();
        return;
    }
    for (auto [a, b] : {std::pair{&into->total_ms, &next->total_ms},
                        {&into->transform_ms, &next->transform_ms},
                        {&into->draw_ms, &next->draw_ms},
                        {&into->cpu_ms, &next->cpu_ms}})
        a->insert(a->end(), b->begin(), b->end());
    into->covered = next->covered;
}

void merge(Result<PeerRun>& into, Result<PeerRun> next) {
    if (!into || !next) {
        if (into) into = next.error();
        return;
    }
    into->frame_ms.insert(into->frame_ms.end(), next->frame_ms.begin(), next->frame_ms.end());
    into->cpu_ms.insert(into->cpu_ms.end(), next->cpu_ms.begin(), next->cpu_ms.end());
    into->covered = next->covered;
    into->renderer = next->renderer;
}

// Ours and llvmpipe, alternately, `rounds` times: a change in the machine's
// load falls on both. `peer_args(round)` gives the child's arguments.
struct Pair {
    Result<OursRun> ours = OursRun{};
    Result<PeerRun> peer = PeerRun{};
};

template <typename OursFn, typename ArgsFn>
Pair measure_pair(const Options& o, int threads, OursFn ours_round, ArgsFn peer_args) {
    Pair p;
    if (!o.peer) p.peer = make_error(ErrorKind::Unsupported, "--no-peer");
    for (int r = 0; r < o.rounds; ++r) {
        merge(p.ours, ours_round(r));
        if (o.peer) merge(p.peer, run_peer_child(peer_args(r), lp_threads_for(threads)));
    }
    return p;
}

void sphere_table(const Options& o, Failures* fail, std::string* renderer) {
    std::printf("\n== Phong-lit UV sphere, %dx%d, per frame (medians) ==\n", o.width, o.height);
    std::printf("%9s %3s %3s %6s | %8s %8s %6s | %8s %8s %6s | %7s %7s | %8s %8s %6s\n", "triangles", "spp",
                "thr", "frames", "ours ms", "llvmp ms", "ratio", "ours cpu", "llvm cpu", "ratio", "xform",
                "draw", "cov ours", "cov llvm", "diff%");
    std::vector<std::string> image_notes;
    for (uint64_t size : o.sizes) {
        raster::Mesh mesh = make_uv_sphere(size);
        raster::Camera cam = sphere_camera(o.width, o.height);
        uint64_t tris = mesh.triangle_count();
        int frames = frames_for(o, tris);
        for (int spp : o.samples)
            for (int t : o.threads) {
                bool dump = !o.dump.empty() && t == o.threads.front();
                std::string base = o.dump + "/sphere_" + std::to_string(tris) +
                                   (spp > 1 ? "_" + std::to_string(spp) + "x" : "");
                std::vector<uint8_t> rgba;
                Pair p = measure_pair(
                    o, t,
                    [&](int r) {
                        return ours_draw(mesh, cam, true, t, frames, dump && r == 0 ? &rgba : nullptr, spp);
                    },
                    [&](int r) {
                        std::vector<std::string> args = {"--peer-child",           "sphere",
                                                         std::to_string(size),     std::to_string(o.width),
                                                         std::to_string(o.height), std::to_string(frames),
                                                         std::to_string(spp)};
                        if (dump && r == 0) args.push_back(base + "_llvmpipe.ppm");
                        return args;
                    });
                const Result<OursRun>& ours = p.ours;
                const Result<PeerRun>& peer = p.peer;
                if (ours && dump && !write_ppm(base + "_ours.ppm", o.width, o.height, rgba))
                    fail->note("canopy_bench: cannot write %s\n", base + "_ours.ppm");
                if (!ours) fail->note("canopy_bench: ours: %s\n", ours.error().to_string());
                if (!peer && o.peer) fail->note("canopy_bench: llvmpipe: %s\n", peer.error().to_string());
                char c_ours[16] = "-", c_peer[16] = "-", c_ratio[16] = "-", cpu_o[16] = "-", cpu_p[16] = "-",
                     cpu_r[16] = "-", c_x[16] = "-", c_r[16] = "-", cov_o[16] = "-", cov_p[16] = "-",
                     c_diff[16] = "-";
                if (ours) {
                    std::snprintf(c_ours, 16, "%.2f", median(ours->total_ms));
                    std::snprintf(cpu_o, 16, "%.2f", median(ours->cpu_ms));
                    std::snprintf(c_x, 16, "%.2f", median(ours->transform_ms));
                    std::snprintf(c_r, 16, "%.2f", median(ours->draw_ms));
                    std::snprintf(cov_o, 16, "%llu", static_cast<unsigned long long>(ours->covered));
                }
                if (peer) {
                    *renderer = peer->renderer;
                    std::snprintf(c_peer, 16, "%.2f", median(peer->frame_ms));
                    std::snprintf(cpu_p, 16, "%.2f", median(peer->cpu_ms));
                    std::snprintf(cov_p, 16, "%llu", static_cast<unsigned long long>(peer->covered));
                    if (peer->covered == 0)
                        fail->note("canopy_bench: llvmpipe drew nothing at %s triangles\n", human(tris));
                }
                if (ours && peer) {
                    std::snprintf(c_ratio, 16, "%.2f", median(peer->frame_ms) / median(ours->total_ms));
                    std::snprintf(cpu_r, 16, "%.2f", median(peer->cpu_ms) / median(ours->cpu_ms));
                    double diff =
                        100.0 * (double(ours->covered) - double(peer->covered)) / double(peer->covered);
                    std::snprintf(c_diff, 16, "%+.2f", diff);
                    if (std::fabs(diff) > 1.0) fail->note("canopy_bench: coverage differs by %s%%\n", c_diff);
                }
                if (ours && peer && dump)
                    image_notes.push_back(compare_frames(base + "_llvmpipe.ppm", o.width, o.height, rgba));
                std::printf("%9s %3d %3d %6d | %8s %8s %6s | %8s %8s %6s | %7s %7s | %8s %8s %6s\n",
                            human(tris).c_str(), spp, t, frames * o.rounds, c_ours, c_peer, c_ratio, cpu_o,
                            cpu_p, cpu_r, c_x, c_r, cov_o, cov_p, c_diff);
                std::fflush(stdout);
            }
    }
    std::printf("(wall-clock ms, then process CPU ms (all threads) per frame; ratio = llvmpipe / ours;\n"
                " xform, draw: our frame call by call, draw = render_phong (rasterize + shade per tile);\n"
                " cov: covered pixels, a perfect sphere covers %.0f)\n",
                expected_sphere_pixels(sphere_camera(o.width, o.height)));
    for (const std::string& note : image_notes) std::printf("%s\n", note.c_str());
}

void fill_table(const Options& o, Failures* fail) {
    uint32_t count = o.quick ? std::min<uint32_t>(o.fill_triangles, 20000) : o.fill_triangles;
    if (count == 0) return;
    FillScene s = make_fill_scene(count, o.width, o.height, o.seed, o.fill_min_area, o.fill_max_area);
    int frames = o.frames > 0 ? o.frames : 3;
    std::printf(
        "\n== Fill rate: %u random triangles, area %g-%g px (sum %.0f px = %.1f frames), %dx%d, seed %llu "
        "(medians of %d frames) ==\n",
        count, o.fill_min_area, o.fill_max_area, s.total_area,
        s.total_area / (double(o.width) * double(o.height)), o.width, o.height,
        static_cast<unsigned long long>(o.seed), frames * o.rounds);
    std::printf("%-9s %3s %9s %9s %8s %9s %10s\n", "renderer", "thr", "ms", "Mtris/s", "Gpix/s", "cpu ms",
                "covered");
    for (int t : o.threads) {
        auto row = [&](const char* who, double ms, double cpu, uint64_t covered) {
            std::printf("%-9s %3d %9.2f %9.2f %8.3f %9.2f %10llu\n", who, t, ms, double(count) / ms / 1e3,
                        s.total_area / ms / 1e6, cpu, static_cast<unsigned long long>(covered));
        };
        Pair p = measure_pair(
            o, t, [&](int) { return ours_draw(s.mesh, s.camera, false, t, frames); },
            [&](int) {
                return std::vector<std::string>{"--peer-child",           "fill",
                                                std::to_string(count),    std::to_string(o.width),
                                                std::to_string(o.height), std::to_string(frames),
                                                std::to_string(o.seed),   exact(o.fill_min_area),
                                                exact(o.fill_max_area)};
            });
        if (p.ours) {
            row("ours", median(p.ours->total_ms), median(p.ours->cpu_ms), p.ours->covered);
        } else {
            fail->note("canopy_bench: ours: %s\n", p.ours.error().to_string());
        }
        if (p.peer) {
            row("llvmpipe", median(p.peer->frame_ms), median(p.peer->cpu_ms), p.peer->covered);
        } else if (o.peer) {
            fail->note("canopy_bench: llvmpipe: %s\n", p.peer.error().to_string());
        }
        std::fflush(stdout);
    }
    std::printf(
        "(ours: transform + rasterize to the G-buffer; llvmpipe: draw with a one-colour shader + glFinish;\n"
        " Gpix/s counts the triangles' total area, overdraw included)\n");
}

std::string load_average() {
    std::FILE* f = std::fopen("/proc/loadavg", "r");
    if (!f) return "unknown";
    char b[128] = {0};
    if (!std::fgets(b, sizeof b, f)) b[0] = 0;
    std::fclose(f);
    std::string s(b);
    size_t cut = 0;
    for (int k = 0; k < 3 && cut != std::string::npos; ++k) cut = s.find(' ', cut + 1);
    return cut == std::string::npos ? s : s.substr(0, cut);
}

} // namespace

int main(int argc, char** argv) {
    // glibc would otherwise trim the heap and unmap big blocks after every
    // frame, and every frame would pay their page faults again.
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);

    if (argc > 1 && std::strcmp(argv[1], "--peer-child") == 0) return peer_child_main(argc, argv);

    Options o;
    if (!parse_args(argc, argv, &o)) return 2;
    if (o.hash) {
        print_hashes(o.width, o.height);
        return 0;
    }
    if (o.rounds == 0) o.rounds = o.quick ? 1 : 3;
    if (o.peer && !llvmpipe_built()) {
        std::printf("peer: llvmpipe absent (built without OSMesa); measuring Canopy only\n");
        o.peer = false;
    }
    std::printf(
        "canopy_bench: ours = transform + render_phong on a ThreadPool; peer = Mesa llvmpipe via "
        "OSMesa,\nLP_NUM_THREADS=0 against our 1 thread, =N against our N; ratio = llvmpipe ms / ours ms "
        "(> 1: ours faster)%s\n",
        o.quick ? "\n--quick: too few frames to quote" : "");
    const std::string load_start = load_average();
    Failures fail;
    std::string renderer;
    sphere_table(o, &fail, &renderer);
    fill_table(o, &fail);
    if (!renderer.empty()) std::printf("\npeer renderer: %s\n", renderer.c_str());
    if (!renderer.empty() && renderer.find("llvmpipe") == std::string::npos)
        fail.note("canopy_bench: the peer is not llvmpipe but %s\n", renderer);
    std::printf("load average (1, 5, 15 min): %s at start, %s at the end, on %u cores\n", load_start.c_str(),
                load_average().c_str(), std::thread::hardware_concurrency());
    return fail.count ? 1 : 0;
}
