#include "io/image_io.hpp"

#include "io/png_encode.hpp"
#include "io/texture_bind.hpp"

#include <limits>

#include <stb/stb_image.h>

namespace canopy::io {
namespace {

Error io_error(const std::string& path, const std::string& what) {
    return make_error(ErrorKind::Io, what, path);
}

Status encode_and_write(const std::string& path, const Result<std::string>& bytes) {
    if (!bytes) return io_error(path, bytes.error().message);
    return write_file_atomic(path, *bytes);
}

} // namespace

Status write_png(const std::string& path, const raster::ImageRGBA8& image) {
    if (image.width <= 0 || image.height <= 0) return io_error(path, "empty image");
    return encode_and_write(path, encode_png(image));
}

Status write_png(const std::string& path, const raster::ImageGray8& image) {
    if (image.width <= 0 || image.height <= 0) return io_error(path, "empty image");
    return encode_and_write(path, encode_png(image));
}

Result<raster::ImageRGBA8> read_image(const std::string& path) {
    auto bytes = read_file(path, size_t(1) << 30);
    if (!bytes) return bytes.error();
    // One decoder for every image Canopy reads: decode_texture checks the
    // header's size and the JPEG tables stb_image would trust (see
    // docs/fuzzing.md) before decoding.
    auto tex = decode_texture(*bytes, path);
    if (!tex) return tex.error();
    raster::ImageRGBA8 img;
    img.width = tex->width;
    img.height = tex->height;
    img.pixels = std::move(tex->rgba);
    return img;
}

} // namespace canopy::io
