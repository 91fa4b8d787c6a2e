#include "io/apng.hpp"

#include <array>
#include <cstring>

#include <stb/stb_image_write.h>

#include "io/files.hpp"

namespace canopy::io {
namespace {

constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";

const std::array<uint32_t, 256>& crc_table() {
    static const std::array<uint32_t, 256> table = [] {
        std::array<uint32_t, 256> t{};
        for (uint32_t n = 0; n < 256; ++n) {
            uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    return table;
}

void put32(std::string& s, uint32_t v) {
    s += char(v >> 24);
    s += char((v >> 16) & 0xffu);
    s += char((v >> 8) & 0xffu);
    s += char(v & 0xffu);
}

void put16(std::string& s, uint32_t v) {
    s += char((v >> 8) & 0xffu);
    s += char(v & 0xffu);
}

uint32_t get32(const std::string& s, size_t at) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data() + at);
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// length, type, data, CRC of type and data.
void put_chunk(std::string& out, const char type[4], const std::string& data) {
    put32(out, uint32_t(data.size()));
    const size_t crc_from = out.size();
    out.append(type, 4);
    out += data;
    put32(out, png_crc32(out.data() + crc_from, out.size() - crc_from));
}

void append_bytes(void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
}

Error invalid(const std::string& m) {
    return make_error(ErrorKind::InvalidInput, "animated PNG: " + m);
}

} // namespace

uint32_t png_crc32(const void* data, size_t n, uint32_t crc) {
    const auto& t = crc_table();
    const auto* p = static_cast<const unsigned char*>(data);
    uint32_t c = crc ^ 0xffffffffu;
    for (size_t i = 0; i < n; ++i) c = t[(c ^ p[i]) & 0xffu] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

ApngEncoder::ApngEncoder(ApngTiming timing) : timing_(timing) {}

Status ApngEncoder::add(const raster::ImageRGBA8& frame) {
    if (frame.width <= 0 || frame.height <= 0 ||
        frame.pixels.size() != size_t(frame.width) * size_t(frame.height) * 4)
        return invalid("empty or malformed frame");
    if (!frames_.empty() && (frame.width != width_ || frame.height != height_))
        return invalid("frame " + std::to_string(frames_.size()) + " is " + std::to_string(frame.width) +
                       "x" + std::to_string(frame.height) + ", the first " + std::to_string(width_) + "x" +
                       std::to_string(height_));
    std::string png;
    if (!stbi_write_png_to_func(append_bytes, &png, frame.width, frame.height, 4, frame.pixels.data(),
                                frame.width * 4))
        return invalid("could not encode frame " + std::to_string(frames_.size()));
    // Walk stb's chunks: keep IHDR's data (the first frame's) and join the IDATs.
    std::string idat;
    std::string ihdr;
    for (size_t at = 8; at + 12 <= png.size();) {
        const uint32_t len = get32(png, at);
        if (at + 12 + size_t(len) > png.size()) return invalid("stb_image_write gave a truncated chunk");
        const std::string type = png.substr(at + 4, 4);
        if (type == "IHDR") ihdr = png.substr(at + 8, len);
        if (type == "IDAT") idat += png.substr(at + 8, len);
        at += 12 + size_t(len);
    }
    if (ihdr.size() != 13 || idat.empty()) return invalid("stb_image_write gave no IHDR or IDAT");
    if (frames_.empty()) {
        width_ = frame.width;
        height_ = frame.height;
        ihdr_ = ihdr;
    }
    frames_.push_back(std::move(idat));
    return {};
}

Result<std::string> ApngEncoder::finish() const {
    if (frames_.empty()) return invalid("no frames");
    if (timing_.delay_num < 0 || timing_.delay_num > 65535 || timing_.delay_den < 1 ||
        timing_.delay_den > 65535 || timing_.plays < 0)
        return invalid("bad timing");
    size_t total = 64;
    for (const std::string& f : frames_) total += f.size() + 64;
    std::string out;
    out.reserve(total);
    out.append(kSignature, 8);
    put_chunk(out, "IHDR", ihdr_);
    std::string actl;
    put32(actl, uint32_t(frames_.size()));
    put32(actl, uint32_t(timing_.plays));
    put_chunk(out, "acTL", actl);
    uint32_t seq = 0;
    for (size_t i = 0; i < frames_.size(); ++i) {
        std::string fctl;
        put32(fctl, seq++);
        put32(fctl, uint32_t(width_));
        put32(fctl, uint32_t(height_));
        put32(fctl, 0); // x offset
        put32(fctl, 0); // y offset
        put16(fctl, uint32_t(timing_.delay_num));
        put16(fctl, uint32_t(timing_.delay_den));
        fctl += char(0); // dispose_op: APNG_DISPOSE_OP_NONE
        fctl += char(0); // blend_op: APNG_BLEND_OP_SOURCE
        put_chunk(out, "fcTL", fctl);
        if (i == 0) {
            put_chunk(out, "IDAT", frames_[i]);
        } else {
            std::string fdat;
            fdat.reserve(frames_[i].size() + 4);
            put32(fdat, seq++);
            fdat += frames_[i];
            put_chunk(out, "fdAT", fdat);
        }
    }
    put_chunk(out, "IEND", std::string());
    return out;
}

Status write_apng(const std::string& path, const std::vector<raster::ImageRGBA8>& frames, ApngTiming timing) {
    ApngEncoder enc(timing);
    for (const raster::ImageRGBA8& f : frames)
        if (Status s = enc.add(f); !s) return make_error(s.error().kind, s.error().message, path);
    auto bytes = enc.finish();
    if (!bytes) return make_error(bytes.error().kind, bytes.error().message, path);
    return write_file_atomic(path, *bytes);
}

} // namespace canopy::io
