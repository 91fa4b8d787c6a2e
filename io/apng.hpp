// io/apng: animated PNG (APNG) out, so a movie is one image file any
// browser plays, with no ffmpeg (`canopy gallery` embeds its movies so).
//
// Each frame is encoded by stb_image_write as a normal RGBA PNG; its IHDR is
// the movie's and its zlib stream (the IDAT data) is re-wrapped: frame 0 as
// IDAT (so a reader that knows no APNG shows the first frame), every later
// frame as fdAT. The layout (https://wiki.mozilla.org/APNG_Specification):
//   signature, IHDR, acTL(frames, plays),
//   fcTL(seq 0), IDAT...,  fcTL(seq 1), fdAT(seq 2)...,  ...,  IEND
// Every frame covers the whole image at (0, 0) with dispose_op NONE and
// blend_op SOURCE, for delay_num/delay_den seconds. Sequence numbers run
// 0, 1, 2, ... over fcTL and fdAT chunks together; each chunk's CRC-32 is
// computed here. The bytes depend on the pixels alone: the same frames give
// the same file on every machine.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "raster/image.hpp"

namespace canopy::io {

struct ApngTiming {
    int delay_num = 1;  // each frame shows delay_num / delay_den seconds
    int delay_den = 24; // 1..65535
    int plays = 0;      // 0: loop forever
};

// Collects frames (all the size of the first), compressed as they come, and
// assembles the file at the end: memory is the compressed movie.
class ApngEncoder {
  public:
    explicit ApngEncoder(ApngTiming timing = {});
    Status add(const raster::ImageRGBA8& frame);
    int frames() const { return int(frames_.size()); }
    // The whole file; InvalidInput without frames.
    Result<std::string> finish() const;

  private:
    ApngTiming timing_;
    int width_ = 0, height_ = 0;
    std::string ihdr_;                // the IHDR chunk's 13 data bytes
    std::vector<std::string> frames_; // per frame, its zlib stream
};

// Encodes and writes atomically (io/files.hpp).
Status write_apng(const std::string& path, const std::vector<raster::ImageRGBA8>& frames,
                  ApngTiming timing = {});

// CRC-32 (ISO 3309, as PNG uses) of bytes, continuing from `crc`.
uint32_t png_crc32(const void* data, size_t n, uint32_t crc = 0);

} // namespace canopy::io
