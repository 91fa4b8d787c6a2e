#include "npr/animate/blob_animation.hpp"

#include <memory>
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
                                           const raster::WorkBudget* budget) {
    if (Status s = validate_blob_animation(animation); !s) return s.error();
    // A fresh budget per frame and per keyframe (a null one stays null).
    auto fresh = [budget]() -> std::unique_ptr<raster::WorkBudget> {
        if (budget == nullptr) return nullptr;
        return std::make_unique<raster::WorkBudget>(budget->limit, budget->message);
    };
    const auto frame_budget = fresh();
    const raster::Camera camera = camera_at(shot, framing, double(frame));
    if (animation.coherence == Coherence::None)
        return blobs::render_blobs(scene, options, camera, pool, nullptr, frame_budget.get(), nullptr, trace);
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
            const auto key_budget = fresh();
            auto shapes = blobs::blob_shapes(
                scene, options, camera_at(shot, framing, double(k) * double(every)), pool, key_budget.get());
            if (!shapes) return shapes.error();
            it = cache.keys.emplace(k, std::move(*shapes)).first;
            ++cache.computed;
        }
        keys[j] = &it->second;
    }
    const blobs::FramePlan plan = plan_frame(keys, span.u);
    return blobs::render_blobs(scene, options, camera, pool, nullptr, frame_budget.get(), &plan, trace);
}

} // namespace canopy::npr::animate
