// io/image_io: PNG and JPEG in and out, and the "nothing lost" rule.
//
// Every file goes through io/files.hpp: a regular target is written to a
// temporary file beside it and renamed into place, so a crash, a full disk
// or bad input never leaves a half-written image or clobbers the one that
// was there. Images are decoded
// only after their header says they are within limits (stbi_info first).
#pragma once

#include <cstdint>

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

// What an output image is written as. PNG is lossless and is the format the
// determinism contract is about (pixels); JPEG (stb_image_write, quality 92,
// flattened over white: it has no alpha) is for looking at, and its bytes
// may differ between builds.
enum class ImageFormat : uint8_t { Png, Jpeg };

// The format for an output path: `forced` ("png", "jpeg" or "jpg") when
// given, else by the extension (.png; .jpg, .jpeg; any case); a path with no
// extension ("-", a device, a FIFO) is PNG. Any other extension is refused,
// naming it, so `-o tree.tif` never writes PNG bytes under a TIFF name.
Result<ImageFormat> output_format(const std::string& path, const std::string& forced = "");

// Writes `image` as `format`, atomically (as write_png).
Status write_image(const std::string& path, const raster::ImageRGBA8& image, ImageFormat format);

// Reads any PNG or JPEG stb_image decodes, as RGBA.
Result<raster::ImageRGBA8> read_image(const std::string& path);

} // namespace canopy::io
