#include "scene/animate.hpp"

#include <exception>
#include <memory>
#include <new>
#include <string>

#include "npr/animate/tree_motion.hpp"
#include "plant/skin.hpp"
#include "scene/work_limits.hpp"

namespace canopy::scene {
namespace {

namespace anim = npr::animate;

// What every frame of the shot draws with, shared by the frames.
struct ShotState {
    anim::Shot shot;
    anim::Framing framing;
    DrawContext ctx; // the loaded scene's, with the pool, the budget and the warning sink
    std::unique_ptr<raster::ThreadPool> own_pool; // when the caller gave none
    // Each frame's budget (--max-work): never charged itself, every frame
    // (and blob keyframe) charges a fresh copy, so passing never depends on
    // the frames before (raster::fresh_budget).
    std::unique_ptr<raster::WorkBudget> budget;
    const std::atomic<bool>* cancel = nullptr;
};

using State = std::shared_ptr<const ShotState>;

raster::Camera frame_camera(const ShotState& st, int f) {
    return anim::camera_at(st.shot, st.framing, double(f));
}

npr::SourceMesh source_of(const DrawContext& ctx) {
    return {ctx.mesh, ctx.mesh_triangle_leaf, ctx.mesh_triangle_segment};
}

// The photoreal style: the tree meshed once (or the file's mesh), posed per
// frame under wind (the rest mesh moved with its branches and leaves).
Result<FrameRenderer> animate_photo(const PhotoOptions& photo, const AnimSpec& spec, const State& st,
                                    const std::string& name) {
    const DrawContext& ctx = st->ctx;
    auto tm = std::make_shared<plant::TreeMesh>();
    if (!ctx.mesh) {
        auto m = photo_mesh(photo, *ctx.tree);
        if (!m) return m.error();
        *tm = std::move(*m);
    }
    auto mo = anim::tree_motion(*ctx.tree, spec.wind, spec.shot.fps, source_of(ctx), name);
    if (!mo) return mo.error();
    auto motion = std::make_shared<anim::TreeMotion>(std::move(*mo));
    if (motion->moving && !ctx.mesh) {
        auto skin = plant::skin_of(tm->mesh, tm->triangle_element, *ctx.tree);
        if (!skin) return skin.error();
        motion->source_skin = std::move(*skin);
    }
    return FrameRenderer([photo, st, tm, motion](int f) -> Result<AnimFrame> {
        DrawContext c = st->ctx;
        c.camera = frame_camera(*st, f);
        const auto budget = raster::fresh_budget(st->ctx.budget);
        c.budget = budget.get();
        raster::Mesh posed;
        if (motion->moving) {
            plant::pose_mesh(st->ctx.mesh ? *st->ctx.mesh : tm->mesh, motion->source_skin,
                             anim::pose_at_frame(*motion, f), posed, c.pool);
            c.mesh = &posed;
        }
        auto img = draw_photo(photo, c, c.mesh ? nullptr : tm.get());
        if (!img) return img.error();
        AnimFrame out;
        out.image = std::move(*img);
        return out;
    });
}

// The blob style: the groups built once, the outlines keyframed (or every
// frame afresh); under wind the groups ride on their branches, the scene at
// frame f being the rest scene's mesh moved by f's pose.
Result<FrameRenderer> animate_blobs(const BlobsSpec& blobs, const AnimSpec& spec, const State& st,
                                    const std::string& name) {
    const DrawContext& ctx = st->ctx;
    auto opts = blob_options(blobs, ctx);
    if (!opts) return opts.error();
    const npr::blobs::BlobOptions o = *opts;
    if (Status s = anim::validate_blob_animation(spec.blobs); !s) return s.error();
    auto built = npr::blobs::build_blob_scene(*ctx.tree, o, source_of(ctx));
    if (!built) return built.error();
    auto rest = std::make_shared<npr::blobs::BlobScene>(std::move(*built));
    auto cache = std::make_shared<anim::KeyframeCache>();
    auto scene_at = std::make_shared<anim::BlobSceneAt>();
    auto mo = anim::tree_motion(*ctx.tree, spec.wind, spec.shot.fps, source_of(ctx), name);
    if (!mo) return mo.error();
    if (mo->moving) {
        auto skin = plant::skin_of(rest->mesh.mesh, rest->mesh.triangle_element, *ctx.tree);
        if (!skin) return skin.error();
        auto motion = std::make_shared<anim::TreeMotion>(std::move(*mo));
        auto sk = std::make_shared<plant::MeshSkin>(std::move(*skin));
        *scene_at = [rest, motion, sk, st](int frame) -> Result<npr::blobs::BlobScene> {
            const plant::TreePose pose = anim::pose_at_frame(*motion, frame);
            const plant::TreeModel posed = plant::posed_tree(*st->ctx.tree, pose);
            return anim::posed_blob_scene(*rest, *sk, pose, posed, st->ctx.pool);
        };
    }
    anim::BlobAnimation animation = spec.blobs;
    animation.samples = ctx.samples;
    return FrameRenderer(
        [st, rest, cache, o, animation, trace = spec.trace, scene_at](int f) -> Result<AnimFrame> {
            AnimFrame out;
            auto fr =
                anim::render_blob_frame(*rest, o, st->shot, st->framing, animation, f, *cache, *st->ctx.pool,
                                        trace ? &out.trace : nullptr, st->ctx.budget, scene_at.get());
            if (!fr) return fr.error();
            out.image = std::move(fr->image);
            for (const npr::blobs::BlobInfo& b : fr->blobs) {
                out.rank[b.id] = int(out.rank.size());
                out.points[b.id] = b.control_points;
            }
            out.has_trace = trace;
            out.keyframes_computed = cache->computed;
            return out;
        });
}

// The colour-region style: one G-buffer and (when the shading tree holds
// still) one SLF preparation for the shot; under wind the tree, and a
// source mesh, in each frame's pose.
Result<FrameRenderer> animate_regions(const RegionsSpec& regions, const AnimSpec& spec, const State& st,
                                      const std::string& name) {
    const DrawContext& ctx = st->ctx;
    auto mo = anim::tree_motion(*ctx.tree, spec.wind, spec.shot.fps, source_of(ctx), name);
    if (!mo) return mo.error();
    auto motion = std::make_shared<anim::TreeMotion>(std::move(*mo));
    auto warned = std::make_shared<std::atomic<bool>>(false);
    // One G-buffer for the shot: frames are drawn one after another, and a
    // fresh 20 MB buffer a frame (at 1024x1024) costs its page faults.
    auto gbuffer = std::make_shared<raster::GBuffer>();
    // The SLFs' clusters and spherical sums, once for the shot when the tree
    // they are evaluated on does not move: a still tree, or wind with the
    // SLFs on the rest pose (most of a frame's preparation).
    std::shared_ptr<const npr::regions::RegionShading> shading;
    if (!motion->moving || spec.slf_rest_pose) {
        auto sh = npr::regions::prepare_region_shading(*ctx.tree);
        if (!sh) return sh.error();
        shading = std::make_shared<const npr::regions::RegionShading>(std::move(*sh));
    }
    return FrameRenderer([regions, st, motion, warned, gbuffer, shading, trace = spec.trace,
                          rest_pose = spec.slf_rest_pose](int f) -> Result<AnimFrame> {
        const DrawContext& ctx = st->ctx;
        DrawContext c = ctx;
        c.camera = frame_camera(*st, f);
        const auto budget = raster::fresh_budget(ctx.budget);
        c.budget = budget.get();
        RegionExtras ex;
        ex.trace_leaves = trace;
        plant::TreeModel posed;
        raster::Mesh posed_mesh;
        if (motion->moving) {
            const plant::TreePose pose = anim::pose_at_frame(*motion, f);
            posed = plant::posed_tree(*ctx.tree, pose);
            c.tree = &posed;
            if (ctx.mesh) {
                plant::pose_mesh(*ctx.mesh, motion->source_skin, pose, posed_mesh, ctx.pool);
                c.mesh = &posed_mesh;
            }
            if (rest_pose) ex.shading_tree = ctx.tree;
        }
        ex.warned = warned.get();
        ex.gbuffer = gbuffer.get();
        ex.shading = shading.get();
        auto fr = draw_regions(regions, c, nullptr, ex);
        if (!fr) return fr.error();
        AnimFrame out;
        out.image = std::move(fr->image);
        if (trace) {
            out.leaf_layer = std::move(fr->leaf_layer);
            out.leaf_colour = std::move(fr->leaf_colour);
            out.leaf_pixels = std::move(fr->leaf_pixels);
        }
        return out;
    });
}

Error cancelled() {
    return make_error(ErrorKind::Cancelled, "the render was cancelled");
}

Result<FrameRenderer> set_up(const Scene& scene, const LoadedScene& loaded, const AnimSpec& spec,
                             const AnimateOptions& options) {
    auto st = std::make_shared<ShotState>();
    st->shot = spec.shot;
    st->framing = shot_framing(spec.shot, loaded);
    st->ctx = loaded.draw();
    st->ctx.background = scene.background;
    st->ctx.samples = scene.samples;
    st->ctx.warn = options.warn;
    if (options.pool) {
        st->ctx.pool = options.pool;
    } else {
        st->own_pool = std::make_unique<raster::ThreadPool>(options.threads);
        st->ctx.pool = st->own_pool.get();
    }
    st->budget = std::make_unique<raster::WorkBudget>(
        work_budget_pixels(scene.max_work, scene.width, scene.height, scene.samples),
        work_budget_message(scene.max_work, scene.width, scene.height));
    st->budget->cancel = options.cancel;
    st->ctx.budget = st->budget.get();
    st->cancel = options.cancel;
    const State state = std::move(st);
    Result<FrameRenderer> inner = make_error(ErrorKind::Internal, "scene: unknown style");
    switch (scene.style) {
    case Style::Photo:
        inner = animate_photo(scene.photo, spec, state, loaded.name);
        break;
    case Style::Blobs:
        inner = animate_blobs(scene.blobs, spec, state, loaded.name);
        break;
    case Style::Regions:
        inner = animate_regions(scene.regions, spec, state, loaded.name);
        break;
    }
    if (!inner) return inner.error();
    // Every frame: the cancel flag first, its camera after, and no exception out.
    return FrameRenderer([state, draw = std::move(*inner)](int f) -> Result<AnimFrame> {
        if (state->cancel && state->cancel->load()) return cancelled();
        try {
            auto out = draw(f);
            if (out) out->camera = frame_camera(*state, f);
            return out;
        } catch (const std::bad_alloc&) {
            return make_error(ErrorKind::LimitExceeded,
                              "out of memory while drawing frame " + std::to_string(f));
        } catch (const std::exception& e) {
            return make_error(ErrorKind::Internal, "unexpected failure while drawing frame " +
                                                       std::to_string(f) + ": " + e.what());
        }
    });
}

} // namespace

anim::Shot turntable(const Scene& scene, const LoadedScene& loaded, int frame_count, double fps) {
    anim::Shot shot;
    shot.frame_count = frame_count;
    shot.fps = fps;
    shot.width = scene.width;
    shot.height = scene.height;
    shot.fov = float(scene.camera.fov);
    shot.margin = float(scene.camera.margin);
    anim::View start;
    angles_of(loaded.direction, start.azimuth, start.elevation);
    shot.path.from = start;
    shot.path.to = start;
    shot.path.to.azimuth = start.azimuth + 360.0;
    return shot;
}

anim::Framing shot_framing(const anim::Shot& shot, const LoadedScene& loaded) {
    return anim::frame_shot(shot, loaded.frame_points, loaded.frame_pad);
}

Result<FrameRenderer> animate(const Scene& scene, const LoadedScene& loaded, const AnimSpec& spec,
                              const AnimateOptions& options) {
    if (Status st = validate_scene(scene); !st) return st.error();
    if (spec.shot.width != scene.width || spec.shot.height != scene.height)
        return make_error(ErrorKind::InvalidInput,
                          "scene: the shot's size " + std::to_string(spec.shot.width) + "x" +
                              std::to_string(spec.shot.height) + " is not the scene's");
    if (loaded.camera.width != scene.width || loaded.camera.height != scene.height)
        return make_error(ErrorKind::InvalidInput, "scene: the loaded scene was framed for another size");
    if (Status st = anim::validate_shot(spec.shot); !st) return st.error();
    if (options.cancel && options.cancel->load()) return cancelled();
    try {
        return set_up(scene, loaded, spec, options);
    } catch (const std::bad_alloc&) {
        return make_error(ErrorKind::LimitExceeded, "out of memory while setting up the shot");
    } catch (const std::exception& e) {
        return make_error(ErrorKind::Internal,
                          std::string("unexpected failure while setting up the shot: ") + e.what());
    }
}

void observe_frame(const AnimFrame& fr, int index, const npr::animate::Framing& framing,
                   npr::animate::FlickerMeter& flicker, npr::animate::RegionStabilityMeter& stability) {
    npr::animate::FrameObservation obs;
    obs.frame = index;
    obs.camera = fr.camera;
    obs.target = framing.target;
    obs.image = &fr.image;
    obs.trace = fr.has_trace ? &fr.trace : nullptr;
    obs.points = fr.points;
    obs.rank = fr.rank;
    npr::animate::observe(flicker, obs);
    if (fr.leaf_layer.empty()) return;
    npr::animate::LeafTrace lt;
    lt.frame = index;
    lt.layer = &fr.leaf_layer;
    lt.colour = &fr.leaf_colour;
    lt.pixels = &fr.leaf_pixels;
    npr::animate::observe_leaves(stability, lt);
}

} // namespace canopy::scene
