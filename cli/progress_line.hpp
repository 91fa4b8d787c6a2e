// cli/progress_line: the one line `canopy render` keeps up to date on a
// terminal while a render takes longer than about a second ("canopy:
// drawing blobs 4096x4096 ... 2.4 s"), erased when it ends.
//
// Only on a terminal (stderr a TTY): a log or a CI job gets no carriage
// returns, only the final "wrote" line. A thread of its own redraws it every
// quarter second; nothing is printed for a render that ends within the
// first second.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace canopy::cli {

class ProgressLine {
  public:
    // enabled = false (--quiet, not a terminal): says nothing, starts no thread.
    explicit ProgressLine(bool enabled);
    ~ProgressLine(); // erases the line
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    // What is being done now ("loading broadleaf").
    void stage(std::string what);
    // Erases the line before other output (warnings, "wrote").
    void finish();
    // Prints a whole line on stderr above the progress line (a warning).
    void print_above(const std::string& line);

    // Whether stderr is a terminal.
    static bool stderr_is_terminal();

  private:
    void loop();

    bool enabled_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::string what_;
    bool stop_ = false, shown_ = false;
    std::chrono::steady_clock::time_point start_;
    std::thread thread_;
};

} // namespace canopy::cli
