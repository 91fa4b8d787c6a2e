#include "scene/render.hpp"

#include <exception>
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

Result<raster::ImageRGBA8> draw(const Scene& scene, const LoadedScene& loaded, const RenderOptions& options,
                                raster::ThreadPool& pool) {
    DrawContext ctx = loaded.draw();
    ctx.pool = &pool;
    ctx.background = scene.background;
    ctx.warn = options.warn;
    // The work budget: max_work times the image's pixels (scene/work_limits.hpp).
    raster::WorkBudget budget(work_budget_pixels(scene.max_work, scene.width, scene.height),
                              work_budget_message(scene.max_work, scene.width, scene.height));
    budget.cancel = options.cancel;
    ctx.budget = &budget;
    RenderStats stats;
    stats.leaves = loaded.tree().leaves.size();
    stats.segments = loaded.tree().segments.size();
    Result<raster::ImageRGBA8> image = make_error(ErrorKind::Internal, "scene: unknown style");
    switch (scene.style) {
    case Style::Photo: {
        if (loaded.mesh) {
            stats.triangles = loaded.mesh->tree.mesh.indices.size() / 3;
            image = draw_photo(scene.photo, ctx);
            break;
        }
        auto mesh = photo_mesh(scene.photo, loaded.tree());
        if (!mesh) return mesh.error();
        stats.triangles = mesh->mesh.indices.size() / 3;
        image = draw_photo(scene.photo, ctx, &*mesh);
        break;
    }
    case Style::Blobs: {
        auto f = draw_blobs(scene.blobs, ctx, options.blob_passes);
        if (!f) return f.error();
        stats.groups = f->blobs.size();
        image = std::move(f->image);
        break;
    }
    case Style::Regions: {
        auto f = draw_regions(scene.regions, ctx, options.region_passes);
        if (!f) return f.error();
        stats.groups = f->leaves;
        stats.triangles = f->triangles;
        image = std::move(f->image);
        break;
    }
    }
    if (image && options.stats) *options.stats = stats;
    return image;
}

} // namespace

Result<raster::ImageRGBA8> render(const Scene& scene, const LoadedScene& loaded,
                                  const RenderOptions& options) {
    if (Status st = validate_scene(scene); !st) return st.error();
    if (loaded.camera.width != scene.width || loaded.camera.height != scene.height)
        return make_error(ErrorKind::InvalidInput, "scene: the loaded scene was framed for another size");
    if (Status st = enter(options, Stage::Draw); !st) return st.error();
    try {
        if (options.pool) return draw(scene, loaded, options, *options.pool);
        raster::ThreadPool pool(options.threads);
        return draw(scene, loaded, options, pool);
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
