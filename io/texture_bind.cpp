#include "io/texture_bind.hpp"

#include "core/text.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>

#include <stb/stb_image.h>

#include "io/confine.hpp"
#include "io/image_io.hpp"

namespace canopy::io {
namespace {

// Largest image file read (bytes): a 32768^2 PNG is far below this.
constexpr size_t kMaxImageFileBytes = size_t(1) << 30;

std::string normalise(std::string path) {
    for (char& c : path)
        if (c == '\\') c = '/';
    return path;
}

// What find_file found: the path, or "" and whether a candidate was refused.
struct Found {
    std::string path;
    bool refused = false; // a candidate lay outside the confinement (its existence was not tested)
};

// The first of folder/name, dir/name, dir/basename(name) that lies inside
// `conf` and exists.
Found find_file(const std::string& name, const TextureOptions& options, const Confinement& conf) {
    namespace fs = std::filesystem;
    std::error_code ec;
    std::string n = normalise(name);
    std::vector<fs::path> tries;
    fs::path p(n);
    if (p.is_absolute())
        tries.push_back(p);
    else {
        tries.push_back(fs::path(options.obj_folder.empty() ? "." : options.obj_folder) / p);
        for (const auto& d : options.texture_dirs) {
            fs::path dir(d);
            if (dir.is_relative() && !options.obj_folder.empty()) {
                tries.push_back(fs::path(options.obj_folder) / dir / p);
                tries.push_back(fs::path(options.obj_folder) / dir / p.filename());
            }
            tries.push_back(dir / p);
            tries.push_back(dir / p.filename());
        }
    }
    Found f;
    for (const auto& t : tries) {
        if (!is_allowed(conf, t.string())) {
            f.refused = true;
            continue;
        }
        if (fs::is_regular_file(t, ec)) return {t.lexically_normal().string(), false};
    }
    return f;
}

// Exports often name no texture but call the material after its image
// (Quaternius: material Tree_Leaves, file Tree_Leaves.png). The image named
// `material` (any case, .png/.jpg/.jpeg) in the first folder searched that
// has one; else the only one named `material`_something there. Folders are
// listed in sorted order and at most kMaxListed entries each, so the choice
// is the same on every machine and a huge folder costs a bounded time.
std::string find_by_material_name(const std::string& material, const TextureOptions& options) {
    namespace fs = std::filesystem;
    constexpr size_t kMaxListed = 10000;
    const std::string want = ascii_lower(material);
    if (want.empty()) return {};
    std::vector<fs::path> dirs{fs::path(options.obj_folder.empty() ? "." : options.obj_folder)};
    for (const auto& d : options.texture_dirs) {
        fs::path dir(d);
        if (dir.is_relative() && !options.obj_folder.empty())
            dirs.push_back(fs::path(options.obj_folder) / dir);
        dirs.push_back(dir);
    }
    for (const auto& dir : dirs) {
        std::error_code ec;
        std::vector<fs::path> files;
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end && files.size() < kMaxListed;
             it.increment(ec)) {
            const std::string ext = ascii_lower(it->path().extension().string());
            if ((ext == ".png" || ext == ".jpg" || ext == ".jpeg") && it->is_regular_file(ec))
                files.push_back(it->path());
        }
        std::sort(files.begin(), files.end());
        std::vector<fs::path> prefixed;
        for (const auto& f : files) {
            const std::string stem = ascii_lower(f.stem().string());
            if (stem == want) return f.lexically_normal().string();
            if (stem.size() > want.size() + 1 && stem.compare(0, want.size() + 1, want + "_") == 0)
                prefixed.push_back(f);
        }
        if (prefixed.size() == 1) return prefixed[0].lexically_normal().string();
    }
    return {};
}

// stb_image (Debian's 2022-09 snapshot) trusts a JPEG DHT segment's code
// counts: counts summing past 256 make stbi__build_huffman and the value
// loop write past the 257-byte size table and the 256-byte value table (a
// heap overflow found by fuzz_image; tests/fuzz_regress). This walks the
// marker segments as stb does, including the DHT segments between the scans
// of a progressive JPEG, and refuses such tables before stb sees them.
// Returns an empty string when the file is fine (or not a JPEG), else why not.
std::string check_jpeg_tables(std::string_view b) {
    // stb reads a marker as 0xFF, any number of 0xFF fill bytes, then the code: "FF FF D8" is SOI too.
    size_t p = 0;
    while (p < b.size() && uint8_t(b[p]) == 0xFF) ++p;
    if (p == 0 || p >= b.size() || uint8_t(b[p]) != 0xD8) return {};
    ++p;
    auto u8 = [&](size_t i) { return uint8_t(b[i]); };
    while (p + 1 < b.size()) {
        if (u8(p) != 0xFF) { // entropy-coded data after a scan: skip to the next marker
            ++p;
            continue;
        }
        uint8_t m = u8(p + 1);
        if (m == 0xFF) { // fill byte
            ++p;
            continue;
        }
        if (m == 0x00 || (m >= 0xD0 && m <= 0xD7) || m == 0x01 || m == 0xD8) { // stuffed byte, RSTn, TEM, SOI
            p += 2;
            continue;
        }
        if (m == 0xD9) return {}; // EOI
        if (p + 3 >= b.size()) return {};
        size_t len = (size_t(u8(p + 2)) << 8) | u8(p + 3);
        size_t seg = p + 4, end = p + 2 + len;
        if (len < 2) return {}; // stb refuses this itself
        if (m == 0xC4) {
            size_t q = seg;
            while (q < end && q < b.size()) {
                size_t n = 0; // stb reads bytes past the end as 0
                for (size_t i = 0; i < 16 && q + 1 + i < b.size(); ++i) n += u8(q + 1 + i);
                if (n > 256) return "JPEG Huffman table with " + std::to_string(n) + " codes (at most 256)";
                q += 17 + n;
            }
        }
        p = end;
    }
    return {};
}

// What a PNG needs before stb_image sees it (fuzz_image's findings,
// tests/fuzz_regress):
// - stb reallocates its IDAT buffer to whatever length a chunk declares (up
//   to 1 GiB) before reading it, so a 200-byte file can make it allocate a
//   gigabyte. A chunk longer than the rest of the file is refused instead:
//   such a file is truncated or corrupt in any case.
// - stb copies each IDAT chunk into a buffer it allocates on the first
//   non-empty one; a zero-length IDAT before that is a memcpy into a null
//   pointer (undefined behaviour). Such a chunk carries no data, so a copy of
//   the PNG without empty IDAT chunks decodes to the same pixels.
// Why stb cannot read a JPEG it does not know, from its frame header (SOFn):
// "" when the file is not a JPEG or its frame is baseline/progressive 8-bit.
std::string unsupported_jpeg(std::string_view b) {
    if (b.size() < 4 || uint8_t(b[0]) != 0xFF || uint8_t(b[1]) != 0xD8) return {};
    size_t p = 2;
    while (p + 4 <= b.size()) {
        if (uint8_t(b[p]) != 0xFF) return {};
        const uint8_t m = uint8_t(b[p + 1]);
        if (m == 0xFF) {
            ++p;
            continue;
        }
        const size_t len = size_t(uint8_t(b[p + 2])) << 8 | uint8_t(b[p + 3]);
        if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
            if (m == 0xC3 || m == 0xC7 || m == 0xCB || m == 0xCF) return "lossless JPEG";
            if (m >= 0xC9) return "arithmetic-coded JPEG";
            if (p + 4 < b.size() && uint8_t(b[p + 4]) != 8)
                return std::to_string(uint8_t(b[p + 4])) + "-bit JPEG (8-bit only)";
            return {};
        }
        if (m == 0xDA || len < 2) return {};
        p += 2 + len;
    }
    return {};
}

struct PngCheck {
    std::string error;   // why the file is refused, or ""
    std::string cleaned; // the copy to decode instead, or "" (decode the file)
};
PngCheck check_png_chunks(std::string_view b) {
    static const char kSignature[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
    PngCheck out;
    if (b.size() < 8 || std::memcmp(b.data(), kSignature, 8) != 0) return out;
    std::vector<std::pair<size_t, size_t>> drop; // [begin, end) of empty IDAT chunks
    size_t p = 8;
    while (p + 8 <= b.size()) {
        const uint32_t len = uint32_t(uint8_t(b[p])) << 24 | uint32_t(uint8_t(b[p + 1])) << 16 |
                             uint32_t(uint8_t(b[p + 2])) << 8 | uint32_t(uint8_t(b[p + 3]));
        const std::string_view type = b.substr(p + 4, 4);
        if (type == "IEND") break;
        if (len > b.size() - p - 8) {
            std::string t;
            for (char c : type) t += (c >= 0x20 && c < 0x7f) ? c : '.';
            out.error =
                "PNG chunk '" + t + "' of " + std::to_string(len) + " bytes runs past the end of the file";
            return out;
        }
        if (len == 0 && type == "IDAT") drop.emplace_back(p, std::min(b.size(), p + 12));
        p += 12 + size_t(len);
    }
    if (drop.empty()) return out;
    out.cleaned.reserve(b.size());
    size_t from = 0;
    for (const auto& [begin, end] : drop) {
        out.cleaned.append(b.substr(from, begin - from));
        from = end;
    }
    out.cleaned.append(b.substr(from));
    return out;
}

} // namespace

Result<raster::Texture> decode_texture(std::string_view file_bytes, const std::string& name) {
    if (file_bytes.size() > size_t(std::numeric_limits<int>::max()))
        return make_error(ErrorKind::LimitExceeded, "image file too large", name);
    // PNG and JPEG only, by their magic, before stb sees the bytes: stb also
    // reads TGA (which has no magic at all), PSD, HDR, PIC, PNM, GIF and BMP,
    // and a 109-byte "TGA" declaring 4096x4096 run-length pixels costs seconds
    // and 64 MB (fuzz_image's slow units). A PNG whose signature lost or
    // gained bytes on the way gets its own message.
    {
        const std::string_view b = file_bytes;
        size_t q = 0;
        while (q < b.size() && uint8_t(b[q]) == 0xFF) ++q; // stb skips fill bytes before SOI
        const bool jpeg = q >= 1 && q < b.size() && uint8_t(b[q]) == 0xD8;
        const bool png = b.size() >= 8 && b.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8);
        if (!png && b.substr(0, 4) == "\x89PNG")
            return make_error(ErrorKind::InvalidInput,
                              "corrupt image: damaged PNG signature (sent through a text-mode transfer?)",
                              name);
        if (!png && !jpeg)
            return make_error(ErrorKind::Unsupported,
                              "not a PNG or JPEG file (the image formats Canopy reads)", name);
    }
    const PngCheck png = check_png_chunks(file_bytes);
    if (!png.error.empty()) return make_error(ErrorKind::InvalidInput, "corrupt image: " + png.error, name);
    const std::string_view bytes = png.cleaned.empty() ? file_bytes : std::string_view(png.cleaned);
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    int len = int(bytes.size());
    // Before stbi_info too: reading the header already builds the tables before SOF.
    std::string bad = check_jpeg_tables(bytes);
    if (!bad.empty()) return make_error(ErrorKind::InvalidInput, "corrupt image: " + bad, name);
    int w = 0, h = 0, comp = 0;
    if (!stbi_info_from_memory(data, len, &w, &h, &comp)) {
        if (std::string why = unsupported_jpeg(bytes); !why.empty())
            return make_error(ErrorKind::Unsupported, "not a JPEG stb_image reads: " + why, name);
        if (bytes.substr(0, 4) == "\x89PNG")
            return make_error(ErrorKind::InvalidInput, "corrupt image: invalid PNG header (IHDR)", name);
        return make_error(ErrorKind::Unsupported,
                          std::string("not a readable PNG or JPEG: ") + stbi_failure_reason(), name);
    }
    if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide || (long long)w * h > kMaxImagePixels)
        return make_error(ErrorKind::LimitExceeded,
                          "image is " + std::to_string(w) + "x" + std::to_string(h) + "; the limit is " +
                              std::to_string(kMaxImagePixels) + " pixels and " +
                              std::to_string(kMaxImageSide) + " a side",
                          name);
    int w2 = 0, h2 = 0;
    stbi_uc* px = stbi_load_from_memory(data, len, &w2, &h2, &comp, 4);
    if (!px) {
        // stb leaves the reason empty on some paths (a zlib stream that ends early).
        const char* why = stbi_failure_reason();
        return make_error(ErrorKind::InvalidInput,
                          std::string("corrupt image: ") + (why && *why ? why : "the image data is damaged"),
                          name);
    }
    if (w2 != w || h2 != h) {
        stbi_image_free(px);
        return make_error(ErrorKind::InvalidInput, "image size differs between header and data", name);
    }
    raster::Texture t;
    t.width = w;
    t.height = h;
    t.rgba.assign(px, px + size_t(w) * size_t(h) * 4);
    stbi_image_free(px);
    return t;
}

Result<TextureBinding> parse_texture_binding(std::string_view text) {
    size_t eq = text.rfind('=');
    if (eq == std::string_view::npos)
        return make_error(ErrorKind::InvalidInput,
                          "texture binding '" + std::string(text) + "': expected MATERIAL=FILE");
    TextureBinding b{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
    if (b.material.empty() || b.file.empty())
        return make_error(ErrorKind::InvalidInput, "texture binding '" + std::string(text) +
                                                       "': expected MATERIAL=FILE with neither side empty");
    return b;
}

namespace {

// The folders a mesh's own references may resolve into: the OBJ's and the
// texture folders searched (relative ones under the OBJ's folder and as given).
Confinement texture_confinement(const TextureOptions& options) {
    namespace fs = std::filesystem;
    std::vector<std::string> roots{options.obj_folder.empty() ? "." : options.obj_folder};
    for (const auto& d : options.texture_dirs) {
        if (fs::path(d).is_relative() && !options.obj_folder.empty())
            roots.push_back((fs::path(options.obj_folder) / d).string());
        roots.push_back(d);
    }
    return confine_to(roots, options.allow_outside);
}

Error outside(const std::string& what, const std::string& path, const std::string& file, int line) {
    return make_error(
        ErrorKind::InvalidInput,
        what + " '" + quote_input(path, 80) +
            "' is outside the mesh's folder and texture folders; --allow-outside-paths reads it",
        file, line);
}

} // namespace

Result<std::vector<BoundTexture>> resolve_textures(const ObjScene& scene, const TextureOptions& options,
                                                   std::vector<Error>* warnings) {
    const Confinement conf = texture_confinement(options);
    const Confinement anywhere = confine_to({}, true);
    std::vector<BoundTexture> out(scene.materials.size());
    for (size_t i = 0; i < scene.materials.size(); ++i) out[i].material = scene.materials[i].mtl.name;
    for (const auto& b : options.bindings) {
        size_t i = 0;
        while (i < out.size() && out[i].material != b.material) ++i;
        if (i == out.size()) {
            std::string names;
            for (const auto& m : out) names += (names.empty() ? "'" : ", '") + m.material + "'";
            return make_error(ErrorKind::InvalidInput, "texture binding '" + b.material + "=" + b.file +
                                                           "': the mesh has no material '" + b.material +
                                                           "' (it has " + (names.empty() ? "none" : names) +
                                                           ")");
        }
        const Found found = find_file(b.file, options, b.confined ? conf : anywhere);
        if (found.path.empty() && found.refused)
            return outside("texture binding '" + quote_input(b.material) + "=" + quote_input(b.file) +
                               "': file",
                           b.file, "", 0);
        if (found.path.empty())
            return make_error(ErrorKind::Io,
                              "texture binding '" + b.material + "=" + b.file + "': file not found", b.file);
        const std::string& path = found.path;
        out[i].file = path;
        out[i].from = "binding";
    }
    for (size_t i = 0; i < out.size(); ++i) {
        if (!out[i].from.empty()) continue;
        const MtlMaterial& m = scene.materials[i].mtl;
        if (m.map_kd.empty()) continue;
        const Found found = find_file(m.map_kd, options, conf);
        if (found.path.empty() && found.refused) return outside("map_Kd", m.map_kd, m.file, m.map_kd_line);
        const std::string& path = found.path;
        if (path.empty()) {
            if (warnings)
                warnings->push_back(make_error(ErrorKind::Io,
                                               "material '" + quote_input(m.name) + "': map_Kd '" +
                                                   quote_input(m.map_kd, 80) + "' not found",
                                               m.file, m.map_kd_line));
            continue;
        }
        out[i].file = path;
        out[i].from = "map_Kd";
        if (!m.map_d.empty() && normalise(m.map_d) != normalise(m.map_kd)) {
            const Found fa = find_file(m.map_d, options, conf);
            if (fa.path.empty() && fa.refused) return outside("map_d", m.map_d, m.file, m.map_d_line);
            const std::string& a = fa.path;
            if (a.empty() && warnings)
                warnings->push_back(make_error(ErrorKind::Io,
                                               "material '" + quote_input(m.name) + "': map_d '" +
                                                   quote_input(m.map_d, 80) + "' not found",
                                               m.file, m.map_d_line));
            out[i].alpha = a;
        }
    }
    for (size_t i = 0; i < out.size(); ++i) {
        if (!out[i].from.empty() || !scene.materials[i].mtl.map_kd.empty()) continue;
        std::string path = find_by_material_name(out[i].material, options);
        if (path.empty()) continue;
        if (!is_allowed(conf, path)) { // a link in a searched folder that leads out of them
            if (warnings)
                warnings->push_back(make_error(ErrorKind::Io,
                                               "material '" + quote_input(out[i].material) + "': image '" +
                                                   quote_input(path, 80) +
                                                   "' is outside the mesh's folders; not used",
                                               path));
            continue;
        }
        out[i].file = path;
        out[i].from = "name";
    }
    return out;
}

Result<std::vector<BoundTexture>> bind_textures(ObjScene& scene, const TextureOptions& options,
                                                std::vector<Error>* warnings) {
    auto bound = resolve_textures(scene, options, warnings);
    if (!bound) return bound.error();
    raster::Mesh& mesh = scene.mesh;
    if (mesh.materials.size() < scene.materials.size()) mesh.materials.resize(scene.materials.size());
    std::map<std::pair<std::string, std::string>, int> loaded; // (colour, alpha) file -> texture index
    for (size_t i = 0; i < bound->size(); ++i) {
        BoundTexture& b = (*bound)[i];
        if (b.file.empty()) continue;
        auto key = std::make_pair(b.file, b.alpha);
        auto it = loaded.find(key);
        int index = -1;
        if (it != loaded.end())
            index = it->second;
        else {
            auto bytes = read_file(b.file, kMaxImageFileBytes);
            if (!bytes) return bytes.error();
            auto tex = decode_texture(*bytes, b.file);
            if (!tex) return tex.error();
            if (!b.alpha.empty()) {
                auto abytes = read_file(b.alpha, kMaxImageFileBytes);
                if (!abytes) return abytes.error();
                auto a = decode_texture(*abytes, b.alpha);
                if (!a) return a.error();
                if (a->width != tex->width || a->height != tex->height)
                    return make_error(ErrorKind::InvalidInput,
                                      "map_d is " + std::to_string(a->width) + "x" +
                                          std::to_string(a->height) + " but map_Kd is " +
                                          std::to_string(tex->width) + "x" + std::to_string(tex->height),
                                      b.alpha);
                uint8_t* px = tex->rgba.mutable_data();
                for (size_t p = 0; p < tex->rgba.size(); p += 4) px[p + 3] = a->rgba[p]; // red = alpha
            }
            index = int(mesh.textures.size());
            mesh.textures.push_back(std::move(*tex));
            loaded.emplace(key, index);
        }
        b.texture = index;
        raster::Material& mat = mesh.materials[i];
        mat.texture = index;
        const auto& px = mesh.textures[size_t(index)].rgba;
        bool has_alpha = false;
        for (size_t p = 3; p < px.size() && !has_alpha; p += 4) has_alpha = px[p] < 255;
        if (has_alpha) {
            mat.alpha_cutoff = options.alpha_cutoff;
            mat.two_sided = true;
        }
    }
    return bound;
}

} // namespace canopy::io
