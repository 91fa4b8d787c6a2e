#include "io/image_io.hpp"

#include "io/png_encode.hpp"
#include "io/texture_bind.hpp"

#include <limits>
#include <string>
#include <vector>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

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

Result<ImageFormat> output_format(const std::string& path, const std::string& forced) {
    if (forced == "png") return ImageFormat::Png;
    if (forced == "jpeg" || forced == "jpg") return ImageFormat::Jpeg;
    if (!forced.empty())
        return make_error(ErrorKind::InvalidInput, "--format: expected png or jpeg, got '" + forced + "'");
    const size_t slash = path.find_last_of('/');
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot + 1 == path.size() ||
        dot == (slash == std::string::npos ? 0 : slash + 1))
        return ImageFormat::Png; // no extension: "-", a device, a FIFO, a plain name
    std::string ext = path.substr(dot + 1);
    for (char& c : ext) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    if (ext == "png") return ImageFormat::Png;
    if (ext == "jpg" || ext == "jpeg") return ImageFormat::Jpeg;
    return make_error(
        ErrorKind::InvalidInput,
        "output: '." + path.substr(dot + 1) +
            "' is not a format Canopy writes (.png, .jpg, .jpeg); give one, or --format png|jpeg",
        path);
}

Status write_image(const std::string& path, const raster::ImageRGBA8& image, ImageFormat format) {
    if (format == ImageFormat::Png) return write_png(path, image);
    if (image.width <= 0 || image.height <= 0) return io_error(path, "empty image");
    std::vector<uint8_t> rgb(size_t(image.width) * size_t(image.height) * 3);
    for (size_t i = 0, n = rgb.size() / 3; i < n; ++i) {
        const uint8_t* p = &image.pixels[i * 4];
        const uint32_t a = p[3];
        for (int c = 0; c < 3; ++c)
            rgb[i * 3 + size_t(c)] = uint8_t((p[c] * a + 255u * (255u - a) + 127u) / 255u);
    }
    std::string bytes;
    auto sink = [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
    };
    if (!stbi_write_jpg_to_func(sink, &bytes, image.width, image.height, 3, rgb.data(), 92))
        return io_error(path, "the JPEG encoder failed");
    return write_file_atomic(path, bytes);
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
    img.pixels = tex->rgba.take();
    return img;
}

} // namespace canopy::io
