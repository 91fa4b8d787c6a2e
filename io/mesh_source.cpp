// io/mesh_source: implementation (see mesh_source.hpp).
#include "io/mesh_source.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "io/limits.hpp"

namespace canopy::io {

Result<std::string> read_text_file(const std::string& path, size_t max_bytes) {
    std::error_code ec;
    const std::filesystem::path p(path);
    if (std::filesystem::is_directory(p, ec))
        return make_error(ErrorKind::Io, "is a folder, not a file", path);
    const auto size = std::filesystem::file_size(p, ec);
    if (ec) return make_error(ErrorKind::Io, "cannot read: " + ec.message(), path);
    if (size > max_bytes)
        return make_error(ErrorKind::LimitExceeded,
                          "file is " + std::to_string(size) + " bytes, more than the " +
                              std::to_string(max_bytes) + " allowed",
                          path);
    std::ifstream in(p, std::ios::binary);
    if (!in) return make_error(ErrorKind::Io, "cannot open", path);
    std::string data(size_t(size), '\0');
    in.read(data.data(), std::streamsize(size));
    if (size_t(in.gcount()) != size_t(size)) return make_error(ErrorKind::Io, "read failed", path);
    return data;
}

MtlReader mtl_reader_for_folder(const std::string& folder) {
    return [folder](const std::string& name) -> Result<std::string> {
        std::string n = name;
        for (char& c : n)
            if (c == '\\') c = '/';
        std::filesystem::path p(n);
        if (p.is_relative()) p = std::filesystem::path(folder) / p;
        return read_text_file(p.lexically_normal().string(), limits::kMaxMtlBytes);
    };
}

Result<ObjScene> load_obj(const std::string& path) {
    Result<std::string> text = read_text_file(path, limits::kMaxObjBytes);
    if (!text) return text.error();
    const std::string parent = std::filesystem::path(path).parent_path().string();
    const std::string folder = parent.empty() ? std::string(".") : parent;
    return parse_obj(*text, path, mtl_reader_for_folder(folder));
}

} // namespace canopy::io
