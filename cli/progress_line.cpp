#include "cli/progress_line.hpp"

#include <cstdio>
#include <unistd.h>

namespace canopy::cli {

bool ProgressLine::stderr_is_terminal() {
    return ::isatty(2) == 1;
}

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled), start_(std::chrono::steady_clock::now()) {
    if (enabled_) thread_ = std::thread([this] { loop(); });
}

ProgressLine::~ProgressLine() {
    finish();
}

void ProgressLine::stage(std::string what) {
    std::lock_guard<std::mutex> lock(mutex_);
    what_ = std::move(what);
}

void ProgressLine::finish() {
    if (!enabled_) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    if (shown_) std::fputs("\r\033[K", stderr);
    shown_ = false;
    enabled_ = false;
}

void ProgressLine::print_above(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (shown_) std::fputs("\r\033[K", stderr);
    std::fprintf(stderr, "%s\n", line.c_str());
}

void ProgressLine::loop() {
    using namespace std::chrono_literals;
    std::unique_lock<std::mutex> lock(mutex_);
    // Nothing for a render that ends within its first second.
    if (wake_.wait_until(lock, start_ + 1s, [this] { return stop_; })) return;
    for (;;) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        std::fprintf(stderr, "\r\033[Kcanopy: %s ... %.1f s", what_.c_str(), s);
        std::fflush(stderr);
        shown_ = true;
        if (wake_.wait_for(lock, 250ms, [this] { return stop_; })) return;
    }
}

} // namespace canopy::cli
