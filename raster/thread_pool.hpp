// raster/thread_pool: a small std::thread pool that owns no global state.
//
// Work is split into numbered items taken from an atomic counter. Callers
// must make each item's result independent of which thread ran it and when;
// the rasterizer does so by splitting by tile and by fixed-size chunks, so
// the bytes never depend on the thread count.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace canopy::raster {

// The work of one run(): fn(item, worker), borrowed from the caller, whose
// callable outlives the run (a lambda at the call site does). Unlike
// std::function it never allocates, so a repeated frame's many runs cost no
// heap (docs/embedding.md).
class TaskRef {
  public:
    template <typename F, typename = std::enable_if_t<!std::is_same_v<std::decay_t<F>, TaskRef> &&
                                                      std::is_invocable_v<F&, uint32_t, int>>>
    TaskRef(F&& fn) noexcept // NOLINT: implicit, like std::function's
        : object_(const_cast<void*>(static_cast<const void*>(std::addressof(fn)))),
          call_([](void* o, uint32_t item, int worker) {
              (*static_cast<std::remove_reference_t<F>*>(o))(item, worker);
          }) {}
    void operator()(uint32_t item, int worker) const { call_(object_, item, worker); }

  private:
    void* object_;
    void (*call_)(void*, uint32_t, int);
};

// A host's own threads, for a program that must not have Canopy start any
// (a game engine's job system, a server's worker pool). run(count, fn) calls
// fn(item, worker) once for every item in [0, count), in any order and on any
// of its threads, with `worker` in [0, workers()), and returns when all are
// done. A worker index names scratch memory: two items with the same index
// must never run at the same time. workers() outside 1..limits::kMaxThreads
// is not used: the pool then runs every item on the calling thread. The pixels do not depend on how the host
// schedules the items.
class Executor {
  public:
    virtual ~Executor() = default;
    virtual int workers() const = 0;
    virtual void run(uint32_t count, TaskRef fn) = 0;
};

// Thread safety: one run() at a time (the pool is not reentrant); a pool
// may serve many renders one after another.
class ThreadPool {
  public:
    // threads <= 0 means one per hardware core. The calling thread works too,
    // so ThreadPool(1) starts no thread at all.
    explicit ThreadPool(int threads = 1);
    // Runs every job on `host` instead (it must outlive the pool); starts no thread.
    explicit ThreadPool(Executor& host);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const;

    // Runs fn(item, worker) for item in [0, count), worker in [0, size()).
    // Returns when every item is done.
    void run(uint32_t count, TaskRef fn);

  private:
    void worker_loop(int index);

    Executor* host_ = nullptr;
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const TaskRef* job_ = nullptr;
    uint32_t count_ = 0;
    std::atomic<uint32_t> next_{0};
    int busy_ = 0;
    uint64_t generation_ = 0;
    bool stop_ = false;
};

} // namespace canopy::raster
