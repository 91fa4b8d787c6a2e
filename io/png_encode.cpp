#include "io/png_encode.hpp"

#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#include <libdeflate.h>

namespace canopy::io {
namespace {

constexpr uint32_t kMaxChunk = 0x7fffffffu; // PNG: a chunk's length is at most 2^31 - 1

Error fail(const std::string& what) {
    return make_error(ErrorKind::Internal, "could not encode PNG: " + what);
}

void put32(uint8_t* p, uint32_t v) {
    p[0] = uint8_t(v >> 24);
    p[1] = uint8_t(v >> 16);
    p[2] = uint8_t(v >> 8);
    p[3] = uint8_t(v);
}

// Writes the chunk's length and type at `p` (8 bytes) for `len` data bytes
// already at p + 8, then its CRC after them.
void seal_chunk(uint8_t* p, const char* type, uint32_t len) {
    put32(p, len);
    std::memcpy(p + 4, type, 4);
    put32(p + 8 + len, uint32_t(libdeflate_crc32(0, p + 4, size_t(len) + 4)));
}

inline uint8_t paeth(int a, int b, int c) {
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return uint8_t(a);
    return uint8_t(pb <= pc ? b : c);
}

// Filters one row of n bytes (bpp bytes a pixel) into out[0..n), `prior` the
// row above (all zero for the first row).
// __restrict: the rows never overlap the output, and saying so lets the
// compiler vectorize the loops (Up: 0.3 ms for a 1024² RGBA frame at -O3).
void filter_row(PngFilter f, const uint8_t* __restrict row, const uint8_t* __restrict prior, size_t n,
                size_t bpp, uint8_t* __restrict out) {
    switch (f) {
    case PngFilter::None:
        std::memcpy(out, row, n);
        return;
    case PngFilter::Sub:
        for (size_t i = 0; i < bpp && i < n; ++i) out[i] = row[i];
        for (size_t i = bpp; i < n; ++i) out[i] = uint8_t(row[i] - row[i - bpp]);
        return;
    case PngFilter::Up:
        for (size_t i = 0; i < n; ++i) out[i] = uint8_t(row[i] - prior[i]);
        return;
    case PngFilter::Average:
        for (size_t i = 0; i < bpp && i < n; ++i) out[i] = uint8_t(row[i] - (prior[i] >> 1));
        for (size_t i = bpp; i < n; ++i) out[i] = uint8_t(row[i] - ((row[i - bpp] + prior[i]) >> 1));
        return;
    case PngFilter::Paeth:
        for (size_t i = 0; i < bpp && i < n; ++i) out[i] = uint8_t(row[i] - prior[i]); // a = c = 0
        for (size_t i = bpp; i < n; ++i)
            out[i] = uint8_t(row[i] - paeth(row[i - bpp], prior[i], prior[i - bpp]));
        return;
    }
}

struct CompressorFree {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// Per-thread buffers reused from one frame to the next: the filtered rows,
// the compressed stream and the compressor of the last level used. Fresh
// buffers cost page faults on every frame (about 2 ms for the 4 MB of a
// 1024² frame on the test machine, a tenth of the whole encoding), so a
// thread that encodes frame after frame keeps them, up to kKeepBytes (a
// 1024² frame needs about 8.5 MB); larger ones are freed after use. Only the
// speed depends on this, never the bytes.
constexpr size_t kKeepBytes = size_t(24) << 20;

struct Scratch {
    std::unique_ptr<uint8_t[]> filtered, out;
    size_t filtered_cap = 0, out_cap = 0;
    std::unique_ptr<libdeflate_compressor, CompressorFree> compressor;
    int level = -1;

    uint8_t* filtered_buffer(size_t n) {
        if (filtered_cap < n) {
            filtered.reset(new (std::nothrow) uint8_t[n]);
            filtered_cap = filtered ? n : 0;
        }
        return filtered.get();
    }
    uint8_t* out_buffer(size_t n) {
        if (out_cap < n) {
            out.reset(new (std::nothrow) uint8_t[n]);
            out_cap = out ? n : 0;
        }
        return out.get();
    }
    libdeflate_compressor* compressor_for(int l) {
        if (!compressor || level != l) {
            compressor.reset(libdeflate_alloc_compressor(l));
            level = compressor ? l : -1;
        }
        return compressor.get();
    }
    void trim() {
        if (filtered_cap + out_cap <= kKeepBytes) return;
        filtered.reset(), out.reset();
        filtered_cap = out_cap = 0;
    }
};

thread_local Scratch t_scratch;

// Encodes rows of `channels` bytes a pixel; with `drop_alpha` the source has
// 4 (RGBA) and the file 3 (RGB): each row is packed before it is filtered.
Result<std::string> encode(const uint8_t* pixels, int width, int height, int channels, size_t stride,
                           bool drop_alpha, const PngEncodeOptions& options) {
    static const uint8_t kColourType[5] = {0, 0, 4, 2, 6}; // by channels: grey, grey+alpha, RGB, RGBA
    if (width <= 0 || height <= 0) return fail("empty image");
    if (channels < 1 || channels > 4) return fail("unsupported channel count " + std::to_string(channels));
    if (uint8_t(options.filter) > 4) return fail("unknown filter");
    if (options.level < 0 || options.level > 12) return fail("compression level outside 0..12");
    const size_t src_channels = drop_alpha ? 4 : size_t(channels);
    const size_t row_bytes = size_t(width) * size_t(channels);
    if (stride < size_t(width) * src_channels) return fail("row stride shorter than a row");
    const size_t filtered_size = size_t(height) * (row_bytes + 1);
    if (filtered_size / size_t(height) != row_bytes + 1) return fail("image too large");

    Scratch& sc = t_scratch;
    struct Trim { // whatever the way out
        Scratch& s;
        ~Trim() { s.trim(); }
    } trim{sc};
    uint8_t* filtered = sc.filtered_buffer(filtered_size);
    libdeflate_compressor* c = sc.compressor_for(options.level);
    if (!filtered || !c) return fail("out of memory");
    // Row 0's "prior" row is all zero; packed RGB rows alternate in `packed`.
    std::vector<uint8_t> zero_row(row_bytes, 0), packed(drop_alpha ? 2 * row_bytes : 0);
    const uint8_t* prior = zero_row.data();
    for (int y = 0; y < height; ++y) {
        const uint8_t* row = pixels + size_t(y) * stride;
        if (drop_alpha) {
            uint8_t* __restrict dst = packed.data() + size_t(y & 1) * row_bytes;
            const uint8_t* __restrict src = row;
            for (size_t x = 0; x < size_t(width); ++x) {
                dst[3 * x] = src[4 * x];
                dst[3 * x + 1] = src[4 * x + 1];
                dst[3 * x + 2] = src[4 * x + 2];
            }
            row = dst;
        }
        uint8_t* out = filtered + size_t(y) * (row_bytes + 1);
        out[0] = uint8_t(options.filter);
        filter_row(options.filter, row, prior, row_bytes, size_t(channels), out + 1);
        prior = row;
    }
    const size_t bound = libdeflate_zlib_compress_bound(c, filtered_size);
    uint8_t* z = sc.out_buffer(bound);
    if (!z) return fail("out of memory");
    const size_t zn = libdeflate_zlib_compress(c, filtered, filtered_size, z, bound);
    if (zn == 0) return fail("compression failed");
    if (zn > kMaxChunk) return fail("compressed image over 2^31 - 1 bytes");

    // Signature, IHDR, one IDAT, IEND.
    std::string png(8 + 25 + 12 + zn + 12, '\0');
    auto* p = reinterpret_cast<uint8_t*>(png.data());
    std::memcpy(p, "\x89PNG\r\n\x1a\n", 8);
    uint8_t* ihdr = p + 8;
    put32(ihdr + 8, uint32_t(width));
    put32(ihdr + 12, uint32_t(height));
    ihdr[16] = 8;                       // bit depth
    ihdr[17] = kColourType[channels];   // colour type
    ihdr[18] = ihdr[19] = ihdr[20] = 0; // deflate, adaptive filtering, no interlace
    seal_chunk(ihdr, "IHDR", 13);
    uint8_t* idat = ihdr + 25;
    std::memcpy(idat + 8, z, zn);
    seal_chunk(idat, "IDAT", uint32_t(zn));
    seal_chunk(idat + 12 + zn, "IEND", 0);
    return png;
}

bool opaque(const raster::ImageRGBA8& image) {
    uint8_t all = 255;
    for (size_t i = 3; i < image.pixels.size(); i += 4) all &= image.pixels[i];
    return all == 255;
}

} // namespace

Result<std::string> encode_png(const uint8_t* pixels, int width, int height, int channels, size_t stride,
                               const PngEncodeOptions& options) {
    return encode(pixels, width, height, channels, stride, false, options);
}

Result<std::string> encode_png(const raster::ImageRGBA8& image, const PngEncodeOptions& options) {
    if (image.pixels.size() != size_t(image.width) * size_t(image.height) * 4 || image.width <= 0)
        return fail("empty image");
    const bool rgb = options.opaque_as_rgb && opaque(image);
    return encode(image.pixels.data(), image.width, image.height, rgb ? 3 : 4, size_t(image.width) * 4, rgb,
                  options);
}

Result<std::string> encode_png(const raster::ImageGray8& image, const PngEncodeOptions& options) {
    if (image.pixels.size() != size_t(image.width) * size_t(image.height) || image.width <= 0)
        return fail("empty image");
    return encode(image.pixels.data(), image.width, image.height, 1, size_t(image.width), false, options);
}

} // namespace canopy::io
