// io/image_io: PNG and JPEG in and out, and the "nothing lost" rule.
//
// Every file goes through io/files.hpp: a regular target is written to a
// temporary file beside it and renamed into place, so a crash, a full disk
// or bad input never leaves a half-written image or clobbers the one that
// was there. Images are decoded
// only after their header says they are within limits (stbi_info first).
#pragma once

#include <string>

#include "core/status.hpp"
#include "io/files.hpp"
#include "raster/image.hpp"

namespace canopy::io {

// Largest image Canopy decodes: 2^26 pixels (256 MiB as RGBA), so a hostile
// header cannot make the decoder allocate gigabytes.
inline constexpr long long kMaxImagePixels = 1ll << 26;
inline constexpr int kMaxImageSide = 32768;

Status write_png(const std::string& path, const raster::ImageRGBA8& image);
Status write_png(const std::string& path, const raster::ImageGray8& image);

// Reads any PNG or JPEG stb_image decodes, as RGBA.
Result<raster::ImageRGBA8> read_image(const std::string& path);

} // namespace canopy::io
