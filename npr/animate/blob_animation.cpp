#include "npr/animate/blob_animation.hpp"

#include <memory>
#include <optional>
#include <string>

#include "npr/animate/keyframes.hpp"
#include "npr/animate/limits.hpp"

namespace canopy::npr::animate {

Status validate_blob_animation(const BlobAnimation& a) {
    if (a.keyframe_every < 1 || a.keyframe_every > limits::kMaxKeyframeEvery)
        return make_error(ErrorKind::InvalidInput, "keyframe every: expected 1 to " +
                                                       std::to_string(limits::kMaxKeyframeEvery) + ", got " +
                                                       std::to_string(a.keyframe_every));
    return {};
}

Result<blobs::BlobFrame> render_blob_frame(const blobs::BlobScene& scene, const blobs::BlobOptions& options,
                                           const Shot& shot, const Framing& framing,
                                           const BlobAnimation& animation, int frame, KeyframeCache& cache,
                                           raster::ThreadPool& pool, blobs::CompositeTrace* trace,
                                           const raster::WorkBudget* budget, const BlobSceneAt* scene_at) {
    if (Status s = validate_blob_animation(animation); !s) return s.error();
    // A fresh budget per frame and per keyframe (a null one stays null).
    const auto frame_budget = raster::fresh_budget(budget);
    const raster::Camera camera = camera_at(shot, framing, double(frame));
    std::optional<blobs::BlobScene> moved;
    if (scene_at && *scene_at) {
        auto sc = (*scene_at)(frame);
        if (!sc) return sc.error();
        moved = std::move(*sc);
    }
    const blobs::BlobScene& here = moved ? *moved : scene;
    blobs::BlobRenderOptions how;
    how.budget = frame_budget.get();
    how.trace = trace;
    how.samples = animation.samples;
    how.workspace = &cache.workspace;
    const auto render = [&](const blobs::FramePlan* plan) -> Result<blobs::BlobFrame> {
        blobs::BlobFrame f;
        blobs::BlobRenderOptions h = how;
        h.plan = plan;
        if (Status s = blobs::render_blobs_into(here, options, camera, pool, f, h); !s) return s.error();
        return f;
    };
    if (animation.coherence == Coherence::None) return render(nullptr);
    const int every = animation.keyframe_every;
    const KeySpan span = key_span(frame, every);
    // Drop keyframes this and later frames no longer need.
    while (!cache.keys.empty() && cache.keys.begin()->first < span.keys[0])
        cache.keys.erase(cache.keys.begin());
    std::array<const std::vector<blobs::BlobShape>*, 4> keys{};
    for (size_t j = 0; j < 4; ++j) {
        const int k = span.keys[j];
        auto it = cache.keys.find(k);
        if (it == cache.keys.end()) {
            const auto key_budget = raster::fresh_budget(budget);
            const int kf = k * every;
            std::optional<blobs::BlobScene> key_scene;
            if (scene_at && *scene_at) {
                auto sc = (*scene_at)(kf);
                if (!sc) return sc.error();
                key_scene = std::move(*sc);
            }
            auto shapes = blobs::blob_shapes(key_scene ? *key_scene : scene, options,
                                             camera_at(shot, framing, double(kf)), pool, key_budget.get(),
                                             &cache.workspace);
            if (!shapes) return shapes.error();
            it = cache.keys.emplace(k, std::move(*shapes)).first;
            ++cache.computed;
        }
        keys[j] = &it->second;
    }
    const blobs::FramePlan plan = plan_frame(keys, span.u);
    return render(&plan);
}

blobs::BlobScene posed_blob_scene(const blobs::BlobScene& rest, const plant::MeshSkin& skin,
                                  const plant::TreePose& pose, const plant::TreeModel& posed,
                                  raster::ThreadPool* pool) {
    blobs::BlobScene s;
    s.grouping = rest.grouping;
    plant::place_groups(s.grouping, posed);
    s.mesh.triangle_element = rest.mesh.triangle_element;
    s.mesh.branch_triangles = rest.mesh.branch_triangles;
    s.mesh.leaf_triangles = rest.mesh.leaf_triangles;
    s.mesh.closed_leaves = rest.mesh.closed_leaves; // a pose moves each leaf rigidly
    plant::pose_mesh(rest.mesh.mesh, skin, pose, s.mesh.mesh, pool);
    s.leaf_colour = rest.leaf_colour;
    s.bark_colour = rest.bark_colour;
    s.leafy = rest.leafy;
    s.triangles = rest.triangles;
    s.vertices = rest.vertices;
    s.structure_triangles = rest.structure_triangles;
    if (!rest.segments.empty() && posed.segments.size() == rest.segments.size())
        s.segments = posed.segments; // the groups' own branches sway with the tree
    s.contour_sides = rest.contour_sides;
    s.bark_material = rest.bark_material;
    return s;
}

} // namespace canopy::npr::animate
