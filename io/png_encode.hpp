// io/png_encode: 8-bit PNG encoding in memory, with libdeflate.
//
// A minimal writer: signature, IHDR, one IDAT holding the zlib stream of the
// filtered rows (libdeflate_zlib_compress), IEND; CRCs by libdeflate_crc32.
// No ancillary chunks, no interlacing. The same pixels and options give the
// same bytes (libdeflate is single-threaded and deterministic for a given
// version); a different libdeflate version may compress differently, which is
// why Canopy's determinism contract is the decoded pixels (io::pixel_hash,
// tests/golden/HASHES), not the file bytes.
//
// Thread-safety: safe from any number of threads at once. Each thread keeps
// its scratch buffers (the filtered rows, the compressed stream, libdeflate's
// compressor) for its next frame, up to 24 MB (a 1024² RGBA frame keeps about
// 8.5 MB); bigger ones are freed after each call.
#pragma once

#include <cstdint>
#include <string>

#include "core/status.hpp"
#include "raster/image.hpp"

namespace canopy::io {

// The PNG row filter applied to every row (PNG spec section 9). One filter
// for the whole image, not chosen per row: the per-row heuristic costs five
// passes over the pixels for a few per cent of size.
enum class PngFilter : uint8_t { None = 0, Sub = 1, Up = 2, Average = 3, Paeth = 4 };

// The defaults are the fastest of bench/png on Canopy's renders (docs/benchmarks.md):
// no filter, libdeflate level 1, opaque images as RGB.
struct PngEncodeOptions {
    PngFilter filter = PngFilter::None;
    int level = 1;             // libdeflate level, 0 (stored) .. 12
    bool opaque_as_rgb = true; // an RGBA image whose every alpha is 255 is written as RGB (colour type 2)
};

// Encodes `height` rows of `width` pixels of `channels` bytes each (1 grey,
// 2 grey+alpha, 3 RGB, 4 RGBA), rows `stride` bytes apart. ErrorKind::Internal
// for a size the format cannot hold (a side of 0 or past 2^31 - 1, or an IDAT
// over 2^31 - 1 bytes) or a bad option.
Result<std::string> encode_png(const uint8_t* pixels, int width, int height, int channels, size_t stride,
                               const PngEncodeOptions& options = {});

// An opaque RGBA image (every alpha 255) is written as RGB unless
// options.opaque_as_rgb is false: a quarter fewer bytes to filter and
// compress, and decoded as RGBA it is the same pixels (alpha 255).
Result<std::string> encode_png(const raster::ImageRGBA8& image, const PngEncodeOptions& options = {});
Result<std::string> encode_png(const raster::ImageGray8& image, const PngEncodeOptions& options = {});

} // namespace canopy::io
