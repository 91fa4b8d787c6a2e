// io/mesh_source: implementation (see mesh_source.hpp).
#include "io/mesh_source.hpp"

#include <filesystem>

#include "io/files.hpp"
#include "io/limits.hpp"

namespace canopy::io {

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
