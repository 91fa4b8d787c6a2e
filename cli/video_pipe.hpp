// cli/video_pipe: `canopy animate --video FILE.mp4|.webm|.gif`: raw RGBA
// frames piped to Debian's ffmpeg, an optional runtime tool. Without ffmpeg
// on PATH it is an error before any frame is drawn, never a silent skip.
// The movie is written to FILE.partial and renamed when ffmpeg succeeds, so
// a failed run leaves no half movie.
#pragma once

#include <cstdio>
#include <string>

#include "core/status.hpp"
#include "raster/image.hpp"

namespace canopy::cli {

class VideoPipe {
  public:
    VideoPipe() = default;
    VideoPipe(const VideoPipe&) = delete;
    VideoPipe& operator=(const VideoPipe&) = delete;
    ~VideoPipe(); // an unfinished pipe is closed and its file removed

    // Checks the extension and that ffmpeg is on PATH (before any work).
    static Status check(const std::string& file);
    // The same, then starts ffmpeg.
    Status open(const std::string& file, int width, int height, double fps);
    Status write(const raster::ImageRGBA8& frame);
    // Waits for ffmpeg and renames the movie into place.
    Status finish();

  private:
    FILE* pipe_ = nullptr;
    std::string file_, partial_;
    int width_ = 0, height_ = 0;
};

// The full path of `tool` found on PATH, or "".
std::string find_on_path(const std::string& tool);

} // namespace canopy::cli
