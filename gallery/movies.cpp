// The gallery's movies and Fig. 6 (gallery/movies.hpp), moved from
// cli/gallery_movies.cpp with the same pixels: the frames once encoded and
// written by this file are handed to the sink, which writes them.
#include "gallery/movies.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gallery/no_throw.hpp"
#include "npr/animate/blob_animation.hpp"
#include "npr/animate/keyframes.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "raster/camera.hpp"
#include "scene/load_scene.hpp"
#include "scene/tree_source.hpp"

namespace canopy::gallery {
namespace {

namespace anim = npr::animate;
using Clock = std::chrono::steady_clock;

constexpr int kSize = 256;
constexpr int kTurntableFrames = 96; // one turn, 3.75 degrees a frame
constexpr int kZoomFrames = 48;      // 2 s: the camera halves its distance
constexpr double kZoomTo = 0.5;
constexpr int kEvery = 8;       // --keyframe-every's default
constexpr int kStripFrames = 9; // Fig. 6: "depth blending over 9 frames"

// A tree as `canopy animate --preset NAME --style blobs` loads it.
struct Subject {
    scene::TreeSource src;
    npr::blobs::BlobOptions options;
    npr::blobs::BlobScene scene;
    std::vector<glm::vec3> points; // what the framing must hold (as prepare_render)
    float pad = 0.0f;
    anim::View start;
};

Result<std::unique_ptr<Subject>> load_subject(const char* preset) {
    scene::TreeSpec args;
    args.preset = preset;
    auto src = scene::load_tree(args);
    if (!src) return src.error();
    auto s = std::make_unique<Subject>();
    s->src = std::move(*src);
    const plant::TreeModel& model = s->src.tree.model;
    s->options.division_diameter = s->src.division_diameter;
    if (Status st = npr::blobs::validate_blob_options(s->options); !st) return st.error();
    auto scene = npr::blobs::build_blob_scene(model, s->options);
    if (!scene) return scene.error();
    s->scene = std::move(*scene);
    s->pad = scene::framing_points(model, s->points);
    scene::angles_of(s->src.camera_direction, s->start.azimuth, s->start.elevation);
    return s;
}

struct Path {
    const char* name; // file name part
    const char* title;
    const char* flags; // `canopy animate` flags of the path
    int frames;
    bool zoom;
};

anim::Shot shot_of(const Subject& s, const Path& p) {
    anim::Shot shot;
    shot.frame_count = p.frames;
    shot.fps = 24.0;
    shot.width = kSize;
    shot.height = kSize;
    shot.path.from = s.start;
    shot.path.to = s.start;
    if (p.zoom)
        shot.path.to.distance = kZoomTo;
    else
        shot.path.to.azimuth = s.start.azimuth + 360.0;
    return shot;
}

// Renders the shot as `canopy animate` does and measures its flicker as
// `--report` does: a movie figure, its frames at 24 fps.
Result<Figure> render_movie(const Subject& s, const anim::Shot& shot, anim::Coherence coherence,
                            raster::ThreadPool& pool) {
    Figure movie;
    movie.paper = Paper::DudleyGrimm;
    movie.kind = FigureKind::Movie;
    movie.fps = 24;
    movie.images.reserve(size_t(shot.frame_count));
    const anim::Framing framing = anim::frame_shot(shot, s.points, s.pad);
    anim::BlobAnimation a;
    a.coherence = coherence;
    a.keyframe_every = kEvery;
    a.samples = scene::Scene{}.samples; // `canopy animate`'s default
    anim::KeyframeCache cache;
    anim::FlickerMeter meter;
    double seconds = 0.0;
    for (int f = 0; f < shot.frame_count; ++f) {
        npr::blobs::CompositeTrace trace;
        const auto t0 = Clock::now();
        auto fr = anim::render_blob_frame(s.scene, s.options, shot, framing, a, f, cache, pool, &trace);
        if (!fr) return fr.error();
        seconds += std::chrono::duration<double>(Clock::now() - t0).count();
        anim::FrameObservation obs;
        obs.frame = f;
        obs.camera = anim::camera_at(shot, framing, double(f));
        obs.target = framing.target;
        obs.image = &fr->image;
        obs.trace = &trace;
        for (const npr::blobs::BlobInfo& b : fr->blobs) {
            obs.rank[b.id] = int(obs.rank.size());
            obs.points[b.id] = b.control_points;
        }
        anim::observe(meter, obs);
        movie.images.push_back(std::move(fr->image));
    }
    movie.flicker = anim::summarize(meter);
    movie.render_seconds = seconds;
    return movie;
}

struct Box {
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    void add(glm::vec2 p) {
        x0 = std::min(x0, p.x);
        y0 = std::min(y0, p.y);
        x1 = std::max(x1, p.x);
        y1 = std::max(y1, p.y);
    }
    bool empty() const { return x1 < x0; }
};

Box box_of(const std::vector<glm::vec2>& pts) {
    Box b;
    for (const glm::vec2& p : pts) b.add(p);
    return b;
}

float overlap_area(const Box& a, const Box& b) {
    const float w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
    const float h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0.0f;
}

// Fig. 6 comes from a slower turntable than the movie's (a turn in
// kStripShotFrames frames), so the camera moves little while the pair
// cross-fades: the fade, not the motion, is what the strip shows.
constexpr int kStripShotFrames = 480;

// The cross-fade to show: over every segment of the slow turntable, the
// pair whose outlines overlap most half-way through (ties: the earlier
// segment, then the lower index); its overlap is the crop.
struct Crossing {
    int segment = -1;
    uint32_t front = 0, under = 0;                        // group ids
    uint32_t front_k = 0, under_k = 0;                    // indices into BlobScene::leafy
    Box both;                                             // the pair's outlines half-way through
    std::vector<std::vector<npr::blobs::BlobShape>> keys; // the shot's keyframes
};

Result<Crossing> pick_crossing(const Subject& s, const anim::Shot& shot, const anim::Framing& framing,
                               raster::ThreadPool& pool) {
    std::vector<std::vector<npr::blobs::BlobShape>> keys; // keyframe k at frame k * kEvery
    const int segments = shot.frame_count / kEvery;
    for (int k = 0; k <= segments + 1; ++k) {
        auto shapes = npr::blobs::blob_shapes(s.scene, s.options,
                                              anim::camera_at(shot, framing, double(k) * kEvery), pool);
        if (!shapes) return shapes.error();
        keys.push_back(std::move(*shapes));
    }
    Crossing best;
    float best_area = 0.0f;
    best.keys = keys;
    for (int seg = 0; seg < segments; ++seg) {
        const anim::KeySpan span = anim::key_span(seg * kEvery, kEvery);
        std::array<const std::vector<npr::blobs::BlobShape>*, 4> k4{};
        for (size_t j = 0; j < 4; ++j) k4[j] = &keys[size_t(span.keys[j])];
        const npr::blobs::FramePlan plan = anim::plan_frame(k4, 0.5f);
        for (const npr::blobs::BlobFade& fd : plan.fades) {
            const Box a = box_of(plan.shapes[fd.front].points), b = box_of(plan.shapes[fd.under].points);
            const float area = overlap_area(a, b);
            if (area > best_area) {
                best_area = area;
                best.segment = seg;
                best.front = s.scene.grouping.groups[s.scene.leafy[fd.front]].id;
                best.under = s.scene.grouping.groups[s.scene.leafy[fd.under]].id;
                best.front_k = fd.front;
                best.under_k = fd.under;
                best.both = {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1),
                             std::max(a.y1, b.y1)};
            }
        }
    }
    return best;
}

void blit_scaled(const raster::ImageRGBA8& src, int sx, int sy, int side, int scale, raster::ImageRGBA8& dst,
                 int dx, int dy) {
    for (int y = 0; y < side * scale; ++y)
        for (int x = 0; x < side * scale; ++x) {
            const uint8_t* p = src.at(sx + x / scale, sy + y / scale);
            uint8_t* q = dst.at(dx + x, dy + y);
            // Over white, so a transparent background reads as paper.
            const int a = p[3];
            for (int c = 0; c < 3; ++c) q[c] = uint8_t((p[c] * a + 255 * (255 - a) + 127) / 255);
            q[3] = 255;
        }
}

// Fig. 6: the 9 frames of the crossing, the two blobs alone (the others
// hidden) and magnified, keyframed above and without coherence below.
struct Fig6 {
    Crossing crossing; // segment < 0: the shot has no cross-fade, and no strip
    raster::ImageRGBA8 strip;
};

Result<Fig6> draw_fig6(const Subject& s, raster::ThreadPool& pool) {
    anim::Shot shot = shot_of(s, {"", "", "", kStripShotFrames, false});
    const anim::Framing framing = anim::frame_shot(shot, s.points, s.pad);
    auto c = pick_crossing(s, shot, framing, pool);
    if (!c) return c.error();
    if (c->segment < 0) return Fig6{std::move(*c), {}};
    const Box& o = c->both;
    const int side = std::clamp(int(std::max(o.x1 - o.x0, o.y1 - o.y0)) + 24, 48, kSize);
    const int cx = int((o.x0 + o.x1) / 2), cy = int((o.y0 + o.y1) / 2);
    const int sx = std::clamp(cx - side / 2, 0, kSize - side),
              sy = std::clamp(cy - side / 2, 0, kSize - side);
    const int scale = std::max(2, 256 / side);
    const int cell = side * scale, gap = 4;
    raster::ImageRGBA8 strip(kStripFrames * cell + (kStripFrames + 1) * gap, 2 * cell + 3 * gap);
    std::fill(strip.pixels.begin(), strip.pixels.end(), uint8_t(255));
    // The pair alone (every other blob hidden), as each mode draws it.
    auto alone = [&](npr::blobs::FramePlan& plan) {
        for (size_t k = 0; k < plan.shapes.size(); ++k)
            if (k != c->front_k && k != c->under_k) plan.shapes[k].visible = false;
        std::erase_if(plan.fades, [&](const npr::blobs::BlobFade& f) {
            return !(f.front == c->front_k && f.under == c->under_k);
        });
    };
    for (int j = 0; j < kStripFrames; ++j) {
        const int f = c->segment * kEvery + j;
        const raster::Camera camera = anim::camera_at(shot, framing, double(f));
        npr::blobs::FramePlan plans[2];
        // Keyframed: the interpolated shapes, keyframe i+1's order, the cross-fade.
        const anim::KeySpan span = anim::key_span(f, kEvery);
        std::array<const std::vector<npr::blobs::BlobShape>*, 4> k4{};
        for (size_t q = 0; q < 4; ++q) k4[q] = &c->keys[size_t(span.keys[q])];
        plans[0] = anim::plan_frame(k4, span.u);
        // None: this frame's own shrink-wrap and depth order (farther first, ties by id), no fade.
        auto own = npr::blobs::blob_shapes(s.scene, s.options, camera, pool);
        if (!own) return own.error();
        plans[1].shapes = std::move(*own);
        const npr::blobs::BlobShape &a = plans[1].shapes[c->front_k], &b = plans[1].shapes[c->under_k];
        const bool a_behind = a.depth != b.depth ? a.depth > b.depth : a.id < b.id;
        plans[1].order = a_behind ? std::vector<uint32_t>{c->front_k, c->under_k}
                                  : std::vector<uint32_t>{c->under_k, c->front_k};
        for (int row = 0; row < 2; ++row) {
            alone(plans[row]);
            npr::blobs::BlobFrame fr;
            npr::blobs::BlobRenderOptions how;
            how.plan = &plans[row];
            how.samples = scene::Scene{}.samples; // as its canopy animate line draws it
            if (Status st = npr::blobs::render_blobs_into(s.scene, s.options, camera, pool, fr, how); !st)
                return st.error();
            blit_scaled(fr.image, sx, sy, side, scale, strip, gap + j * (cell + gap),
                        gap + row * (cell + gap));
        }
    }
    return Fig6{std::move(*c), std::move(strip)};
}

Status draw_blob_movies(raster::ThreadPool& pool, const FigureSink& sink) {
    const Path paths[] = {
        {"turntable", "turntable", "--frame-count 96", kTurntableFrames, false},
        {"zoom", "zoom", "--frame-count 48 --distance-to 0.5", kZoomFrames, true},
    };
    const std::pair<const char*, const char*> trees[] = {{"broadleaf", "Tree"}, {"bush", "Bush"}};
    for (const auto& [preset, title] : trees) {
        auto subject = load_subject(preset);
        if (!subject) return subject.error();
        const Subject& s = **subject;
        for (const Path& p : paths) {
            const anim::Shot shot = shot_of(s, p);
            const std::string base = std::string("blobs_movie_") + preset + "_" + p.name;
            std::string cmd = std::string("canopy animate --preset ") + preset + " --style blobs --size " +
                              std::to_string(kSize) + "x" + std::to_string(kSize) + " " + p.flags;
            if (p.zoom) {
                // The azimuth held: --azimuth-to the start's own (printed to round-trip exactly).
                char az[40];
                std::snprintf(az, sizeof az, "%.17g", s.start.azimuth);
                cmd += std::string(" --azimuth-to ") + az;
            }
            const std::string row =
                std::string(title) + ", " + p.title + " (" + std::to_string(p.frames) + " frames at 24 fps)";
            // Keyframed, then the same shot without coherence: the row's pair.
            for (const bool keyframed : {true, false}) {
                auto m = render_movie(s, shot, keyframed ? anim::Coherence::Keyframes : anim::Coherence::None,
                                      pool);
                if (!m) return m.error();
                m->name = base + (keyframed ? "_keyframes" : "_none");
                m->caption = keyframed ? "keyframed (paper A coherence)" : "--coherence none";
                m->group = row;
                m->command = keyframed ? cmd : cmd + " --coherence none";
                if (Status st = sink(std::move(*m)); !st) return st;
            }
        }
        if (std::string(preset) == "broadleaf") {
            auto fig6 = draw_fig6(s, pool);
            if (!fig6) return fig6.error();
            const Crossing* c = &fig6->crossing;
            if (c->segment >= 0) {
                const int first = c->segment * kEvery;
                Figure f;
                f.name = "blobs_fig6_depth_blend";
                f.paper = Paper::DudleyGrimm;
                f.kind = FigureKind::Strip;
                f.number = "6";
                f.caption =
                    "Fig. 6: depth blending over 9 frames. In a slow turntable of the tree (a turn in " +
                    std::to_string(kStripShotFrames) + " frames), blobs " + std::to_string(c->front) +
                    " and " + std::to_string(c->under) + " swap depth order between keyframes " +
                    std::to_string(c->segment) + " and " + std::to_string(c->segment + 1) + " (frames " +
                    std::to_string(first) + " to " + std::to_string(first + kStripFrames - 1) +
                    ", the pair alone, magnified). Top, keyframed: blob " + std::to_string(c->front) +
                    " comes to the front over 8 frames. Bottom, --coherence none: the same frames, each "
                    "shrink-wrapped and sorted on its own.";
                // Frame numbers are 0-based, as --frames takes them.
                f.command =
                    "(top) canopy animate --preset broadleaf --style blobs --size " + std::to_string(kSize) +
                    "x" + std::to_string(kSize) + " --frame-count " + std::to_string(kStripShotFrames) +
                    " --frames " + std::to_string(first) + "-" + std::to_string(first + kStripFrames - 1) +
                    " -o fig6/frame_%04d.png  # the pair alone (the other blobs hidden), cropped to them, "
                    "magnified\n(bottom) the same with --coherence none";
                f.images.push_back(std::move(fig6->strip));
                if (Status st = sink(std::move(f)); !st) return st;
            }
        }
    }
    return {};
}

} // namespace

Status blob_movies(raster::ThreadPool& pool, const FigureSink& sink) {
    return detail::no_throw("the gallery's movies", [&] { return draw_blob_movies(pool, sink); });
}

} // namespace canopy::gallery
