// canopy_anim_bench: whole animation runs, as `canopy animate` renders them
// (npr/animate's shot, framing and cameras), per style and mode, at 1 and 2
// threads; PNG writing is timed apart on a few frames.
//   canopy_anim_bench [--sizes 512,1024] [--frames 240] [--threads 1,2]
//                     [--styles blobs,blobs-none,photo,regions,regions-wind] [--preset NAME]
//                     [--every 8] [--png-frames 4] [--samples 1]
// --samples: per pixel of every style's frames (1, 4, 8 or 16). The default
// of 1 keeps the rows comparable with the runs before multisampling;
// `canopy animate` draws 4 unless told otherwise.
// For each run: frames per second over the whole run (render only), the
// median frame, and for keyframed blobs the median keyframe-starting frame
// (a segment's first frame, which computes one new keyframe) against the
// median in-between; then where a blob frame's time goes (thread time
// summed over groups, per stage). regions-wind is the colour-region run under
// a moderate wind (strength 1, SLFs on the rest pose, as `canopy animate
// --wind-strength 1` draws it); first, the wind's own cost per frame
// (posing the tree, and skinning the photo mesh), median over the frames.
// A measurement, not a test (docs/benchmarks.md).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/pair_options.hpp"
#include "io/image_io.hpp"
#include "npr/animate/blob_animation.hpp"
#include "npr/animate/camera_path.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/regions/palette.hpp"
#include "npr/regions/render_regions.hpp"
#include "plant/mesher.hpp"
#include "plant/presets.hpp"
#include "plant/skin.hpp"
#include "plant/wind.hpp"
#include "raster/dmath.hpp"
#include "raster/gbuffer.hpp"
#include "raster/rasterizer.hpp"
#include "raster/samples.hpp"
#include "raster/shade.hpp"
#include "scene/load_scene.hpp"

using namespace canopy;
namespace anim = npr::animate;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

double cpu_seconds() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
           1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

struct Run {
    std::vector<double> frame_s; // per frame, wall
    std::vector<bool> starts;    // frame starts a segment (keyframed blobs)
    double wall = 0, cpu = 0;
    npr::blobs::BlobStageTimes stages; // summed over the run (blobs)
    raster::ImageRGBA8 last;
};

} // namespace

int main(int argc, char** argv) {
    std::string sizes = "512,1024", threads = "1,2", styles = "blobs,blobs-none,photo,regions";
    std::string preset_name = "broadleaf";
    int frames = 240, every = 8, png_frames = 4, samples = 1;
    const char* usage = "usage: canopy_anim_bench [--sizes 512,1024] [--frames N] [--threads 1,2] "
                        "[--styles blobs,blobs-none,photo,regions,regions-wind] [--preset NAME] [--every N] "
                        "[--png-frames N] [--samples 1|4|8|16]\n";
    if (const auto rc = canopy::bench::lone_option(argc, argv, usage)) return *rc;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string k = argv[i], v = argv[i + 1];
        if (k == "--sizes")
            sizes = v;
        else if (k == "--threads")
            threads = v;
        else if (k == "--styles")
            styles = v;
        else if (k == "--preset")
            preset_name = v;
        else if (k == "--frames")
            frames = std::atoi(v.c_str());
        else if (k == "--every")
            every = std::atoi(v.c_str());
        else if (k == "--png-frames")
            png_frames = std::atoi(v.c_str());
        else if (k == "--samples")
            samples = std::atoi(v.c_str());
        else {
            std::fprintf(stderr, "canopy_anim_bench: unknown option %s\n", k.c_str());
            return 2;
        }
    }
    const plant::Preset* preset = plant::find_preset(preset_name);
    if (!preset || frames < 1 || every < 1 || !raster::valid_sample_count(samples)) {
        std::fputs(usage, stderr);
        return 2;
    }
    auto grown = plant::grow_preset(*preset);
    if (!grown) return 1;
    const plant::TreeModel& model = grown->model;

    // The framing points `canopy animate` uses (scene/load_scene.hpp).
    std::vector<glm::vec3> pts;
    const float pad = scene::framing_points(model, pts);
    const glm::dvec3 dir = preset->camera_direction;
    anim::View start;
    start.azimuth = dmath::atan2(dir.x, dir.z) * (180.0 / dmath::kPi);
    start.elevation = dmath::atan2(dir.y, std::sqrt(dir.x * dir.x + dir.z * dir.z)) * (180.0 / dmath::kPi);

    npr::blobs::BlobOptions bo;
    bo.division_diameter = preset->division_diameter;
    auto blob_scene = npr::blobs::build_blob_scene(model, bo);
    if (!blob_scene) return 1;
    auto tree_mesh = plant::mesh_tree(model, {});
    if (!tree_mesh) return 1;
    auto region_opts = npr::regions::region_preset("oil");
    if (!region_opts) return 1;

    plant::WindParams wind;
    wind.strength = 1.0;
    auto rig = plant::rig_tree(model, wind);
    auto skin = plant::skin_of(tree_mesh->mesh, tree_mesh->triangle_element, model);
    if (!rig || !skin) return 1;
    {
        std::vector<double> pose_s, skin_s;
        raster::ThreadPool pool2(2);
        raster::Mesh posed_mesh;
        for (int f = 0; f < frames; ++f) {
            const auto t0 = Clock::now();
            const plant::TreePose pose = plant::pose_at(*rig, f / 24.0);
            const plant::TreeModel posed = plant::posed_tree(model, pose);
            pose_s.push_back(since(t0));
            const auto t1 = Clock::now();
            plant::pose_mesh(tree_mesh->mesh, *skin, pose, posed_mesh, &pool2);
            skin_s.push_back(since(t1));
        }
        std::printf("wind: %zu segments, %zu leaves; posing the tree %.3f ms a frame (median, one thread), "
                    "skinning the photo mesh (%zu vertices) %.3f ms (2 threads)\n",
                    model.segments.size(), model.leaves.size(), median(pose_s) * 1e3,
                    tree_mesh->mesh.positions.size(), median(skin_s) * 1e3);
    }
    std::printf(
        "canopy_anim_bench: preset %s, %d-frame turntable (one turn), keyframes every %d, %d sample(s) "
        "per pixel; %zu blob groups, %zu triangles (photo)\n",
        preset_name.c_str(), frames, every, samples, blob_scene->leafy.size(),
        tree_mesh->mesh.triangle_count());
    double la[3] = {0, 0, 0};
    if (getloadavg(la, 3) == 3) std::printf("load average at start: %.2f %.2f %.2f\n", la[0], la[1], la[2]);
    std::printf("\n%-11s %5s %3s | %8s %9s %9s | %9s %9s %6s | %8s\n", "style", "size", "thr", "fps",
                "median ms", "CPU ms/f", "key ms", "betw. ms", "ratio", "PNG ms/f");

    for (const std::string& size_s : split(sizes)) {
        const int size = std::atoi(size_s.c_str());
        if (size < 16 || size > 8192) return 2;
        anim::Shot shot;
        shot.frame_count = frames;
        shot.width = shot.height = size;
        shot.path.from = start;
        shot.path.to = start;
        shot.path.to.azimuth = start.azimuth + 360.0;
        const anim::Framing framing = anim::frame_shot(shot, pts, pad);
        for (const std::string& style : split(styles)) {
            for (const std::string& th : split(threads)) {
                const int nthreads = std::atoi(th.c_str());
                raster::ThreadPool pool(nthreads);
                Run run;
                anim::KeyframeCache cache;
                raster::GBuffer region_gbuffer;
                anim::BlobAnimation ba;
                ba.keyframe_every = every;
                ba.samples = samples;
                ba.coherence = style == "blobs-none" ? anim::Coherence::None : anim::Coherence::Keyframes;
                const double cpu0 = cpu_seconds();
                const auto t0 = Clock::now();
                // Once per shot, as canopy animate makes it (in the run's time).
                std::optional<npr::regions::RegionShading> region_shading;
                if (style == "regions" || style == "regions-wind") {
                    auto sh = npr::regions::prepare_region_shading(model);
                    if (!sh) return 1;
                    region_shading = std::move(*sh);
                }
                for (int f = 0; f < frames; ++f) {
                    const auto tf = Clock::now();
                    raster::ImageRGBA8 img;
                    if (style == "blobs" || style == "blobs-none") {
                        auto fr = anim::render_blob_frame(*blob_scene, bo, shot, framing, ba, f, cache, pool);
                        if (!fr) {
                            std::fprintf(stderr, "%s\n", fr.error().to_string().c_str());
                            return 1;
                        }
                        const auto& t = fr->times;
                        auto& s = run.stages;
                        s.structure += t.structure;
                        s.group_render += t.group_render;
                        s.shrink_wrap += t.shrink_wrap;
                        s.spline += t.spline;
                        s.geometry += t.geometry;
                        s.shading += t.shading;
                        s.combine += t.combine;
                        s.outline += t.outline;
                        s.composite += t.composite;
                        s.total += t.total;
                        img = std::move(fr->image);
                    } else if (style == "photo") {
                        const raster::Camera cam = anim::camera_at(shot, framing, double(f));
                        const raster::ClipMesh cm = raster::transform(tree_mesh->mesh, cam, pool);
                        raster::ShadeOptions so;
                        so.background = glm::vec4(0.86f, 0.89f, 0.92f, 1.0f);
                        raster::DrawOptions d;
                        d.samples = samples;
                        if (!raster::render_phong(cm, d, raster::default_lights(), so, img, pool)) return 1;
                    } else if (style == "regions" || style == "regions-wind") {
                        const raster::Camera cam = anim::camera_at(shot, framing, double(f));
                        npr::regions::RegionRenderOptions ro;
                        ro.gbuffer = &region_gbuffer;  // as canopy animate keeps one for the shot
                        ro.shading = &*region_shading; // and the SLFs' fixed part (still or rest-pose tree)
                        ro.samples = samples;
                        plant::TreeModel posed;
                        const plant::TreeModel* drawn = &model;
                        if (style == "regions-wind") {
                            posed = plant::posed_tree(model, plant::pose_at(*rig, f / 24.0));
                            drawn = &posed;
                            ro.shading_tree = &model;
                        }
                        auto fr = npr::regions::render_regions(*drawn, *region_opts, cam, pool, nullptr, ro);
                        if (!fr) {
                            std::fprintf(stderr, "%s\n", fr.error().to_string().c_str());
                            return 1;
                        }
                        img = std::move(fr->image);
                    } else {
                        std::fprintf(stderr, "canopy_anim_bench: unknown style %s\n", style.c_str());
                        return 2;
                    }
                    run.frame_s.push_back(since(tf));
                    run.starts.push_back(f % every == 0);
                    if (f == frames - 1) run.last = std::move(img);
                }
                run.wall = since(t0);
                run.cpu = cpu_seconds() - cpu0;
                // PNG writing, apart: a few frames' worth of the last image.
                double png = 0;
                if (png_frames > 0) {
                    const std::string tmp = (std::filesystem::temp_directory_path() /
                                             ("canopy_anim_bench_" + std::to_string(::getpid()) + ".png"))
                                                .string();
                    std::vector<double> ps;
                    for (int k = 0; k < png_frames; ++k) {
                        const auto tp = Clock::now();
                        if (!io::write_png(tmp, run.last)) return 1;
                        ps.push_back(since(tp));
                    }
                    std::filesystem::remove(tmp);
                    png = median(ps);
                }
                std::vector<double> key, between;
                for (size_t i = 0; i < run.frame_s.size(); ++i)
                    (run.starts[i] ? key : between).push_back(run.frame_s[i]);
                const bool keyed = style == "blobs";
                std::printf("%-11s %5d %3d | %8.2f %9.2f %9.2f | ", style.c_str(), size, nthreads,
                            double(frames) / run.wall, median(run.frame_s) * 1e3, run.cpu / frames * 1e3);
                if (keyed)
                    std::printf("%9.2f %9.2f %6.2f", median(key) * 1e3, median(between) * 1e3,
                                median(between) / std::max(median(key), 1e-9));
                else
                    std::printf("%9s %9s %6s", "-", "-", "-");
                std::printf(" | %8.2f\n", png * 1e3);
                if (style == "blobs" || style == "blobs-none") {
                    const auto& s = run.stages;
                    const double n = double(frames) * 1e-3;
                    std::printf("    per frame, ms of thread time: structure %.2f, group render %.2f, "
                                "shrink-wrap %.2f, spline %.2f, geometry %.2f, shading %.2f, combine %.2f, "
                                "outline %.2f; composite %.2f wall\n",
                                s.structure / n, s.group_render / n, s.shrink_wrap / n, s.spline / n,
                                s.geometry / n, s.shading / n, s.combine / n, s.outline / n, s.composite / n);
                }
                std::fflush(stdout);
            }
        }
    }
    if (getloadavg(la, 3) == 3) std::printf("load average at the end: %.2f %.2f %.2f\n", la[0], la[1], la[2]);
    return 0;
}
