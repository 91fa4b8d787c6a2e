#include "io/image_io.hpp"

#include "io/texture_bind.hpp"

#include <limits>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace canopy::io {
namespace {

Error io_error(const std::string& path, const std::string& what) {
    return make_error(ErrorKind::Io, what, path);
}

void append_bytes(void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
}

Status encode_and_write(const std::string& path, int w, int h, int comp, const uint8_t* pixels) {
    std::string bytes;
    if (!stbi_write_png_to_func(append_bytes, &bytes, w, h, comp, pixels, w * comp))
        return io_error(path, "could not encode PNG");
    return write_file_atomic(path, bytes);
}

} // namespace

Status write_png(const std::string& path, const raster::ImageRGBA8& image) {
    if (image.width <= 0 || image.height <= 0) return io_error(path, "empty image");
    return encode_and_write(path, image.width, image.height, 4, image.pixels.data());
}

Status write_png(const std::string& path, const raster::ImageGray8& image) {
    if (image.width <= 0 || image.height <= 0) return io_error(path, "empty image");
    return encode_and_write(path, image.width, image.height, 1, image.pixels.data());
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
