// canopy animate: a shot of frames (a turntable, a zoom, keyed cameras) in
// any style, through the very render path of `canopy render`
// (cli/render_setup), sharded for render farms, with per-shard manifests,
// an optional movie through ffmpeg and a flicker report. The frames are the
// library's (scene/animate.hpp: each style's setup; npr/animate: the
// timeline, the cameras, the blob coherence, the wind); this file parses
// flags into a scene::AnimSpec, loops over frames and writes files.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

#include <toml++/toml.h>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/frame_pattern.hpp"
#include "cli/render_setup.hpp"
#include "cli/scene_file.hpp"
#include "cli/video_pipe.hpp"
#include "cli/wind_options.hpp"
#include "core/hash.hpp"
#include "io/image_io.hpp"
#include "io/manifest.hpp"
#include "npr/animate/flicker.hpp"
#include "npr/animate/frame_list.hpp"
#include "npr/animate/limits.hpp"
#include "npr/animate/region_stability.hpp"
#include "npr/animate/shard.hpp"
#include "scene/animate.hpp"

namespace canopy::cli {
namespace {

namespace anim = npr::animate;
using Clock = std::chrono::steady_clock;

struct AnimArgs {
    RenderArgs r;
    int frame_count = 240; // one turn in 10 s at 24 fps
    double fps = 24.0;
    std::optional<double> azimuth_to, elevation_to;
    double distance_from = 1.0, distance_to = 1.0;
    std::vector<std::string> camera_keys;
    std::string frames, shard, manifest, video, report;
    bool skip_existing = false, quiet = false;
    int keyframe_every = 8;
    std::string coherence = "keyframes";
    WindArgs wind;
};

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

// A hash of every setting that decides the pixels (not where they go, which
// frames, which shard or how many threads): manifests of one shot share it.
std::string shot_hash(const CLI::App& sub, const AnimArgs& a) {
    static const std::set<std::string> skip = {"frames", "shard",     "skip-existing", "manifest",
                                               "quiet",  "video",     "report",        "threads",
                                               "output", "list-keys", "help"};
    std::string text = "canopy-animate-1\n";
    for (const CLI::Option* o : sub.get_options()) {
        if (o->get_lnames().empty() || skip.count(o->get_lnames().front())) continue;
        text += o->get_lnames().front() + "=";
        for (const std::string& r : o->results()) text += r + "\x1f";
        text += "\n";
    }
    text += "input=" + a.r.input + "\n";
    if (!a.r.input.empty())
        if (auto bytes = io::read_file(a.r.input, size_t(64) << 20)) text += *bytes;
    return hex64(fnv1a64(text.data(), text.size()));
}

std::string progress_time(double s) {
    if (!(s >= 0.0) || s > 1e7) return "--:--";
    const long t = long(s + 0.5);
    char buf[32];
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
    return buf;
}

struct FrameRecord {
    int frame = 0;
    double render_seconds = 0, write_seconds = 0;
    uint64_t pixels = 0;
    bool skipped = false;
};

Status write_report(const std::string& path, const AnimArgs& a, const anim::Shot& shot,
                    const std::string& style, const std::vector<FrameRecord>& recs,
                    const anim::FlickerMeter& meter, const anim::RegionStabilityMeter& regions,
                    const plant::WindParams& wind, double wall, int keyframes) {
    toml::table root;
    root.insert("canopy_report", 1);
    toml::table shot_t;
    shot_t.insert("frame_count", shot.frame_count);
    shot_t.insert("fps", shot.fps);
    shot_t.insert("width", shot.width);
    shot_t.insert("height", shot.height);
    root.insert("shot", std::move(shot_t));
    root.insert("style", style);
    root.insert("coherence", a.coherence);
    root.insert("keyframe_every", a.keyframe_every);
    root.insert("keyframes_computed", keyframes);
    const anim::FlickerSummary fs = anim::summarize(meter);
    toml::table fl;
    fl.insert("outline_jitter_px_per_frame2", fs.jitter);
    fl.insert("jitter_samples", int64_t(fs.jitter_samples));
    fl.insert("popping_px_per_frame", fs.popping);
    fl.insert("owner_change_px_per_frame", fs.owner_change);
    fl.insert("luminance_change", fs.luminance);
    fl.insert("frame_pairs", fs.pairs);
    root.insert("flicker", std::move(fl));
    toml::table wt;
    wt.insert("strength", wind.strength);
    wt.insert("slf_pose", a.wind.slf_pose);
    root.insert("wind", std::move(wt));
    if (style == "regions") {
        const anim::RegionStabilitySummary rs = anim::summarize(regions);
        toml::table st;
        st.insert("leaves_changing_layer", rs.leaves_changing);
        st.insert("leaves_changing_layer_max", rs.leaves_changing_max);
        st.insert("foliage_pixels_changing_colour", rs.pixels_changing);
        st.insert("foliage_pixels_changing_colour_max", rs.pixels_changing_max);
        st.insert("frame_pairs", rs.pairs);
        root.insert("region_stability", std::move(st));
    }
    double render = 0, write = 0;
    int rendered = 0;
    toml::array frames;
    for (const FrameRecord& r : recs) {
        toml::table t;
        t.insert("frame", r.frame);
        t.insert("pixels", hex64(r.pixels));
        t.insert("render_seconds", r.render_seconds);
        t.insert("write_seconds", r.write_seconds);
        if (r.skipped) t.insert("skipped", true);
        for (const anim::PairFlicker& p : meter.pairs)
            if (p.frame == r.frame) {
                t.insert("popping_px", p.popping);
                t.insert("owner_change_px", p.owner_change);
                t.insert("luminance_change", p.luminance);
            }
        for (const anim::RegionPair& p : regions.pairs)
            if (p.frame == r.frame) {
                t.insert("leaves_changing_layer", p.leaves_changing);
                t.insert("foliage_pixels_changing_colour", p.pixels_changing);
            }
        frames.push_back(std::move(t));
        if (!r.skipped) {
            render += r.render_seconds;
            write += r.write_seconds;
            ++rendered;
        }
    }
    toml::table secs;
    secs.insert("wall", wall);
    secs.insert("render", render);
    secs.insert("png_write", write);
    secs.insert("render_fps", render > 0 ? double(rendered) / render : 0.0);
    root.insert("seconds", std::move(secs));
    root.insert("frames", std::move(frames));
    std::ostringstream o;
    o << toml::json_formatter{root} << "\n";
    return io::write_file_atomic(path, o.str());
}

int run_animate(AnimArgs& a, const std::vector<Style>& styles, CLI::App& sub) {
    if (a.r.list_keys) return list_keys(sub);
    if (Status s = check_frame_pattern(a.r.output); !s) return report(s.error());
    if (!a.video.empty())
        if (Status s = VideoPipe::check(a.video); !s) return report(s.error());
    PreparedRender p;
    if (int code = prepare_render(a.r, styles, sub, p); code != kExitOk) return code;
    if (p.ctx.output_format != io::ImageFormat::Png)
        return report(make_error(ErrorKind::InvalidInput,
                                 "canopy animate writes PNG frames (their manifests and --skip-existing "
                                 "compare pixels, which JPEG does not keep); use --video for a movie",
                                 a.r.output));

    // The shot: the library's turntable (the scene's size, fov and margin,
    // from the tree's own direction), as the flags change it.
    scene::AnimSpec spec;
    anim::Shot& shot = spec.shot;
    shot = scene::turntable(p.scene, *p.loaded, a.frame_count, a.fps);
    shot.path.from.distance = a.distance_from;
    const anim::View start = shot.path.from;
    shot.path.to = start;
    shot.path.to.azimuth = a.azimuth_to.value_or(start.azimuth + 360.0);
    shot.path.to.elevation = a.elevation_to.value_or(start.elevation);
    shot.path.to.distance = a.distance_to;
    for (const std::string& k : a.camera_keys) {
        auto key = anim::parse_camera_key(k, start);
        if (!key) return report(key.error());
        shot.path.keys.push_back(*key);
    }
    if (Status s = anim::sort_keys(shot.path.keys); !s) return report(s.error());
    if (Status s = anim::validate_shot(shot); !s) return report(s.error());
    const anim::Framing framing = scene::shot_framing(shot, *p.loaded);

    // Which frames.
    auto all = a.frames.empty() ? Result<std::vector<int>>(anim::all_frames(shot.frame_count))
                                : anim::parse_frame_list(a.frames, shot.frame_count);
    if (!all) return report(all.error());
    anim::Shard shard;
    if (!a.shard.empty()) {
        auto sh = anim::parse_shard(a.shard,
                                    [](const char* n) { return static_cast<const char*>(std::getenv(n)); });
        if (!sh) return report(sh.error());
        shard = *sh;
    }
    const std::vector<int> mine = anim::shard_frames(*all, shard.index, shard.count);

    spec.blobs.keyframe_every = a.keyframe_every;
    spec.blobs.coherence = a.coherence == "none" ? anim::Coherence::None : anim::Coherence::Keyframes;
    spec.trace = !a.report.empty();
    auto wind = wind_params(a.wind, p.loaded->mesh.has_value());
    if (!wind) return report(wind.error());
    spec.wind = *wind;
    spec.slf_rest_pose = a.wind.slf_pose != "current";
    // The library sets the shot up in the scene's style (scene/animate.hpp):
    // a program that links it gets these very frames. --max-work bounds each
    // frame, and each blob keyframe, on its own.
    if (Status st = p.style->configure(p.scene); !st) return report(st.error());
    scene::AnimateOptions ao;
    ao.pool = p.pool.get();
    ao.warn = p.ctx.warn;
    auto renderer = scene::animate(p.scene, *p.loaded, spec, ao);
    if (!renderer) return report(renderer.error());

    // Where things go.
    const std::string first_file = frame_path(a.r.output, mine.empty() ? 0 : mine.front());
    const std::filesystem::path dir = std::filesystem::path(first_file).parent_path();
    if (!dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec)
            return report(
                make_error(ErrorKind::Io, "cannot create the folder: " + ec.message(), dir.string()));
    }
    io::Manifest manifest;
    manifest.shot = shot_hash(sub, a);
    manifest.frame_count = shot.frame_count;
    manifest.frames = a.frames.empty() ? "0-" + std::to_string(shot.frame_count - 1) : a.frames;
    manifest.shard = shard.index;
    manifest.shards = shard.count;
    manifest.pattern = a.r.output;
    std::string manifest_path = a.manifest;
    if (manifest_path.empty())
        manifest_path = (dir / ("manifest_" + std::to_string(shard.index) + "_of_" +
                                std::to_string(shard.count) + ".toml"))
                            .string();
    VideoPipe video;
    if (!a.video.empty())
        if (Status s = video.open(a.video, shot.width, shot.height, shot.fps); !s) return report(s.error());

    anim::FlickerMeter meter;
    anim::RegionStabilityMeter stability;
    std::vector<FrameRecord> records;
    int keyframes = 0;
    const auto t0 = Clock::now();
    const bool tty = ::isatty(2) != 0;
    size_t done = 0;
    if (Status s = io::write_file_atomic(manifest_path, io::manifest_text(manifest)); !s)
        return report(s.error());
    for (int f : mine) {
        const std::string file = frame_path(a.r.output, f);
        FrameRecord rec;
        rec.frame = f;
        raster::ImageRGBA8 image;
        bool have = false;
        if (a.skip_existing && std::filesystem::exists(file)) {
            if (auto img = io::read_image(file);
                img && img->width == shot.width && img->height == shot.height) {
                image = std::move(*img);
                have = true;
                rec.skipped = true;
            }
        }
        if (!have) {
            const auto tr = Clock::now();
            auto fr = (*renderer)(f);
            if (!fr) return report(fr.error());
            rec.render_seconds = seconds_since(tr);
            keyframes = fr->keyframes_computed;
            const auto tw = Clock::now();
            if (Status s = io::write_png(file, fr->image); !s) return report(s.error());
            rec.write_seconds = seconds_since(tw);
            if (spec.trace) scene::observe_frame(*fr, f, framing, meter, stability);
            image = std::move(fr->image);
        }
        rec.pixels = io::pixel_hash(image);
        if (!a.video.empty())
            if (Status s = video.write(image); !s) return report(s.error());
        records.push_back(rec);
        manifest.rendered.push_back(
            {f, file, rec.pixels, rec.render_seconds + rec.write_seconds, rec.skipped});
        if (Status s = io::write_file_atomic(manifest_path, io::manifest_text(manifest)); !s)
            return report(s.error());
        ++done;
        if (!a.quiet) {
            const double el = seconds_since(t0);
            const double fps = el > 0 ? double(done) / el : 0.0;
            const double eta = fps > 0 ? double(mine.size() - done) / fps : -1.0;
            std::fprintf(stderr, "%sframe %zu/%zu (shot frame %d)  %.2f fps  ETA %s%s", tty ? "\r" : "", done,
                         mine.size(), f, fps, progress_time(eta).c_str(), tty ? "   " : "\n");
            std::fflush(stderr);
        }
    }
    if (!a.quiet && tty) std::fprintf(stderr, "\n");
    if (Status s = video.finish(); !s) return report(s.error());
    if (!a.report.empty())
        if (Status s = write_report(a.report, a, shot, p.style->name, records, meter, stability, spec.wind,
                                    seconds_since(t0), keyframes);
            !s)
            return report(s.error());
    return kExitOk;
}

} // namespace

Runner add_animate(CLI::App& app) {
    auto args = std::make_shared<AnimArgs>();
    auto styles = std::make_shared<std::vector<Style>>(all_styles());
    CLI::App* sub = app.add_subcommand("animate", "Render a shot of frames (turntable, zoom, keyed cameras)");
    sub->footer("Frames are shot frame numbers, 0-based. Every option has a scene-file key (`canopy animate "
                "--list-keys`): [animate] for these, [[animate.camera]] for keys, [wind] for the Wind group; "
                "see docs/animation.md.");
    args->r.size = "512x512";
    args->r.output = "frames/frame_%04d.png";
    RenderOptionSet set;
    set.stills = false;
    set.output_help =
        "Frame files, a pattern with one %d or %0Nd (its folder is created); each written atomically";
    add_render_options(sub, args->r, *styles, set);
    AnimArgs* a = args.get();
    const char* g = kGroupAnimation;
    sub->add_option("--frame-count", a->frame_count, "Frames in the shot (the timeline; 1 to 100000)")
        ->check(CLI::Range(1, anim::limits::kMaxFrames))
        ->capture_default_str()
        ->group(g);
    sub->add_option("--fps", a->fps, "Frames per second (of the movie, and the timeline's clock)")
        ->check(CLI::Range(0.001, anim::limits::kMaxFps))
        ->capture_default_str()
        ->group(g);
    sub->add_option_function<double>(
           "--azimuth-to", [a](double v) { a->azimuth_to = v; },
           "Turntable: azimuth at the end of the shot (default --azimuth + 360: one turn); --azimuth is the "
           "start")
        ->check(CLI::Range(-36000.0, 36000.0))
        ->group(g);
    sub->add_option_function<double>(
           "--elevation-to", [a](double v) { a->elevation_to = v; },
           "Elevation at the end of the shot (default: --elevation, held)")
        ->check(CLI::Range(-89.0, 89.0))
        ->group(g);
    sub->add_option(
           "--distance-from", a->distance_from,
           "Zoom: camera distance at the start, times the framing distance (1 = the whole tree in view)")
        ->check(CLI::Range(0.05, 100.0))
        ->capture_default_str()
        ->group(g);
    sub->add_option("--distance-to", a->distance_to, "Zoom: camera distance at the end of the shot")
        ->check(CLI::Range(0.05, 100.0))
        ->capture_default_str()
        ->group(g);
    sub->add_option("--camera-key", a->camera_keys,
                    "A keyed camera FRAME:azimuth=A,elevation=E,distance=D (repeat; missing fields take the "
                    "start's); keys replace the turntable and are joined by a smooth spline")
        ->group(g);
    sub->add_option("--frames", a->frames,
                    "Frames to render, farm syntax: 1-30,47,50-60x2 (default: all of them)")
        ->group(g);
    sub->add_option("--shard", a->shard,
                    "Render shard I/N of the frames (0-based), or auto (Slurm array variables) / auto/N "
                    "(also Kubernetes JOB_COMPLETION_INDEX)")
        ->group(g);
    sub->add_flag("--skip-existing", a->skip_existing,
                  "Keep frames whose file already exists (resuming); they are hashed into the manifest")
        ->group(g);
    sub->add_option("--manifest", a->manifest,
                    "This shard's manifest (default: manifest_I_of_N.toml beside the frames)")
        ->group(g);
    sub->add_flag("--quiet,-q", a->quiet, "No progress line on stderr")->group(g);
    sub->add_option("--video", a->video,
                    "Also a movie, .mp4, .webm or .gif, through ffmpeg (must be installed)")
        ->group(g);
    sub->add_option(
           "--report", a->report,
           "JSON report: per-frame time and pixel hash, flicker (outline jitter, popping, luminance)")
        ->group(g);
    sub->add_option("--keyframe-every", a->keyframe_every,
                    "blobs: a full blob frame every N frames, in between interpolated (Dudley & Grimm §5)")
        ->check(CLI::Range(1, anim::limits::kMaxKeyframeEvery))
        ->capture_default_str()
        ->group(g);
    sub->add_option("--coherence", a->coherence,
                    "blobs: keyframes (interpolate between keyframes) or none (every frame from scratch)")
        ->check(CLI::IsMember({"keyframes", "none"}))
        ->capture_default_str()
        ->group(g);
    add_wind_options(sub, a->wind);
    return [args, styles, sub] { return run_animate(*args, *styles, *sub); };
}

} // namespace canopy::cli
