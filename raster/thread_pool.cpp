#include "raster/thread_pool.hpp"

#include <algorithm>

#include "raster/limits.hpp"

namespace canopy::raster {

ThreadPool::ThreadPool(int threads) {
    if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, limits::kMaxThreads);
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::ThreadPool(Executor& host) : host_(&host) {}

namespace {
bool usable(const Executor* host) {
    return host && host->workers() >= 1 && host->workers() <= limits::kMaxThreads;
}
} // namespace

int ThreadPool::size() const {
    if (host_) return usable(host_) ? host_->workers() : 1;
    return int(workers_.size()) + 1;
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
}

void ThreadPool::run(uint32_t count, TaskRef fn) {
    if (count == 0) return;
    if (usable(host_)) {
        host_->run(count, fn);
        return;
    }
    if (host_ || workers_.empty() || count == 1) {
        for (uint32_t i = 0; i < count; ++i) fn(i, 0);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &fn;
        count_ = count;
        next_.store(0, std::memory_order_relaxed);
        busy_ = int(workers_.size());
        ++generation_;
    }
    wake_.notify_all();
    for (uint32_t i; (i = next_.fetch_add(1, std::memory_order_relaxed)) < count;) fn(i, 0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return busy_ == 0; });
    job_ = nullptr;
}

void ThreadPool::worker_loop(int index) {
    uint64_t seen = 0;
    for (;;) {
        const TaskRef* job;
        uint32_t count;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            job = job_;
            count = count_;
        }
        for (uint32_t i; (i = next_.fetch_add(1, std::memory_order_relaxed)) < count;) (*job)(i, index);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (--busy_ == 0) done_.notify_one();
        }
    }
}

} // namespace canopy::raster
