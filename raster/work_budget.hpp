// raster/work_budget: a bound on the pixel work of a frame, so a hostile mesh
// (one big triangle repeated ten thousand times) is refused in O(triangles)
// instead of keeping a service busy for minutes.
//
// Promises: a draw given a budget charges the sum, over its triangles, of
// each one's pixel bounding box clipped to the pixels it may write (a
// triangle that needs clipping charges the whole writable box), before it
// covers any pixel; when the charges of all draws sharing the budget pass its
// limit, the draw that passes it returns ErrorKind::LimitExceeded and covers
// nothing. The estimate is O(triangles), reads only the snapped screen
// positions, and never changes a pixel of a draw that goes ahead. Charges
// are atomic, so draws on several threads may share one budget; whether a
// frame passes depends only on the sum, never on the order.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "core/status.hpp"

namespace canopy::raster {

struct WorkBudget {
    uint64_t limit = 0;            // pixel visits allowed in all; 0 = no bound
    std::atomic<uint64_t> used{0}; // charged so far
    std::string message;           // the error's message ("" = "the drawing passes its work budget of N ...")
    // Set (from any thread) to stop the work: the next charge fails with
    // ErrorKind::Cancelled. Every draw charges before it covers a pixel.
    const std::atomic<bool>* cancel = nullptr;

    WorkBudget() = default;
    WorkBudget(uint64_t l, std::string m) : limit(l), message(std::move(m)) {}
};

// A budget with b's limit, message and cancel flag and nothing used yet
// (null for a null one): each frame of a shot, and each keyframe, gets its
// own, so whether one passes never depends on the frames before it.
inline std::unique_ptr<WorkBudget> fresh_budget(const WorkBudget* b) {
    if (b == nullptr) return nullptr;
    auto f = std::make_unique<WorkBudget>(b->limit, b->message);
    f->cancel = b->cancel;
    return f;
}

// Adds `amount` to the budget's use; LimitExceeded once the use passes the
// limit (also for every later charge), Cancelled once `cancel` is set. A
// null budget never fails, nor limit 0 uncancelled.
inline Status charge(WorkBudget* b, uint64_t amount) {
    if (b == nullptr) return {};
    if (b->cancel && b->cancel->load(std::memory_order_relaxed))
        return make_error(ErrorKind::Cancelled, "the render was cancelled");
    if (b->limit == 0) return {};
    const uint64_t before = b->used.fetch_add(amount, std::memory_order_relaxed);
    const uint64_t after = before + amount < before ? UINT64_MAX : before + amount;
    if (after <= b->limit) return {};
    return make_error(ErrorKind::LimitExceeded, !b->message.empty()
                                                    ? b->message
                                                    : "the drawing passes its work budget of " +
                                                          std::to_string(b->limit) + " pixel visits");
}

} // namespace canopy::raster
