#include "scene/render.hpp"

#include <exception>
#include <functional>
#include <memory>
#include <new>

#include "scene/work_limits.hpp"

namespace canopy::scene {
namespace {

// The stage is starting: false when the caller asked to stop.
Status enter(const RenderOptions& options, Stage stage) {
    if ((options.cancel && options.cancel->load()) || (options.progress && !options.progress(stage)))
        return make_error(ErrorKind::Cancelled, "the render was cancelled");
    return {};
}

} // namespace

struct Renderer::State {
    Scene scene;
    const LoadedScene* loaded = nullptr;
    Status valid;              // the scene's own check and the loaded scene's size, once
    raster::WorkBudget budget; // max_work times the image's pixels (scene/work_limits.hpp)
    DrawCache cache;
    std::unique_ptr<raster::ThreadPool> pool; // when the caller brings none
    int pool_threads = 0;
};

namespace {

Status draw(Renderer::State& st, const RenderOptions& options, raster::ThreadPool& pool,
            raster::ImageRGBA8& out) {
    const Scene& scene = st.scene;
    const LoadedScene& loaded = *st.loaded;
    DrawContext ctx = loaded.draw();
    ctx.pool = &pool;
    ctx.background = scene.background;
    ctx.samples = scene.samples;
    // A reference, not a copy: copying the caller's callable may allocate.
    if (options.warn) ctx.warn = std::ref(options.warn);
    st.budget.used.store(0, std::memory_order_relaxed);
    st.budget.cancel = options.cancel;
    ctx.budget = &st.budget;
    ctx.cache = &st.cache;
    RenderStats stats;
    stats.leaves = loaded.tree().leaves.size();
    stats.segments = loaded.tree().segments.size();
    switch (scene.style) {
    case Style::Photo: {
        if (Status s = draw_photo_into(scene.photo, ctx, out); !s) return s;
        stats.triangles = loaded.mesh ? loaded.mesh->tree.mesh.indices.size() / 3
                                      : st.cache.photo_mesh->mesh.indices.size() / 3;
        break;
    }
    case Style::Blobs: {
        npr::blobs::BlobFrame& f = st.cache.blob_frame;
        if (Status s = draw_blobs_into(scene.blobs, ctx, f, out, options.blob_passes); !s) return s;
        stats.groups = f.blobs.size();
        break;
    }
    case Style::Regions: {
        RegionExtras extras;
        extras.image = &out;
        auto f = draw_regions(scene.regions, ctx, options.region_passes, extras);
        if (!f) return f.error();
        stats.groups = f->leaves;
        stats.triangles = f->triangles;
        break;
    }
    default:
        return make_error(ErrorKind::Internal, "scene: unknown style");
    }
    if (options.stats) *options.stats = stats;
    return {};
}

} // namespace

Renderer::Renderer(const Scene& scene, const LoadedScene& loaded) : state_(std::make_unique<State>()) {
    State& st = *state_;
    st.scene = scene;
    st.loaded = &loaded;
    st.valid = validate_scene(scene);
    if (st.valid && (loaded.camera.width != scene.width || loaded.camera.height != scene.height))
        st.valid = make_error(ErrorKind::InvalidInput, "scene: the loaded scene was framed for another size");
    if (st.valid) {
        st.budget.limit = work_budget_pixels(scene.max_work, scene.width, scene.height, scene.samples);
        st.budget.message = work_budget_message(scene.max_work, scene.width, scene.height);
    }
}

Renderer::~Renderer() = default;

const Scene& Renderer::scene() const {
    return state_->scene;
}

Status Renderer::render(raster::ImageRGBA8& image, const RenderOptions& options) {
    State& st = *state_;
    if (!st.valid) return st.valid;
    if (Status s = enter(options, Stage::Draw); !s) return s;
    try {
        raster::ThreadPool* pool = options.pool;
        if (!pool) {
            if (!st.pool || st.pool_threads != options.threads) {
                st.pool = std::make_unique<raster::ThreadPool>(options.threads);
                st.pool_threads = options.threads;
            }
            pool = st.pool.get();
        }
        return draw(st, options, *pool, image);
    } catch (const std::bad_alloc&) {
        return make_error(ErrorKind::LimitExceeded, "out of memory while drawing the scene");
    } catch (const std::exception& e) {
        return make_error(ErrorKind::Internal, std::string("unexpected failure while drawing: ") + e.what());
    }
}

Result<raster::ImageRGBA8> render(const Scene& scene, const LoadedScene& loaded,
                                  const RenderOptions& options) {
    try {
        Renderer r(scene, loaded);
        raster::ImageRGBA8 image;
        if (Status st = r.render(image, options); !st) return st.error();
        return image;
    } catch (const std::bad_alloc&) {
        return make_error(ErrorKind::LimitExceeded, "out of memory while drawing the scene");
    } catch (const std::exception& e) {
        return make_error(ErrorKind::Internal, std::string("unexpected failure while drawing: ") + e.what());
    }
}

Result<raster::ImageRGBA8> render(const Scene& scene, const RenderOptions& options) {
    if (Status st = validate_scene(scene); !st) return st.error();
    if (Status st = enter(options, Stage::Load); !st) return st.error();
    try {
        auto loaded = load_scene(scene);
        if (!loaded) return loaded.error();
        if (options.warn)
            for (const Error& w : (*loaded)->warnings) options.warn(w.to_string());
        return render(scene, **loaded, options);
    } catch (const std::bad_alloc&) {
        return make_error(ErrorKind::LimitExceeded, "out of memory while loading the scene");
    } catch (const std::exception& e) {
        return make_error(ErrorKind::Internal, std::string("unexpected failure while loading: ") + e.what());
    }
}

} // namespace canopy::scene
