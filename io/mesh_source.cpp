// io/mesh_source: implementation (see mesh_source.hpp).
#include "io/mesh_source.hpp"

#include <filesystem>

#include "core/text.hpp"
#include "io/confine.hpp"
#include "io/files.hpp"
#include "io/limits.hpp"

namespace canopy::io {

MtlReader mtl_reader_for_folder(const std::string& folder, bool allow_outside) {
    const Confinement conf = confine_to({folder}, allow_outside);
    return [folder, conf](const std::string& name) -> Result<std::string> {
        std::string n = name;
        for (char& c : n)
            if (c == '\\') c = '/';
        std::filesystem::path p(n);
        if (p.is_relative()) p = std::filesystem::path(folder) / p;
        const std::string path = p.lexically_normal().string();
        if (!is_allowed(conf, path))
            return make_error(ErrorKind::InvalidInput, "mtllib '" + quote_input(name, 80) +
                                                           "' is outside the mesh's folder; "
                                                           "--allow-outside-paths reads it");
        return read_text_file(path, limits::kMaxMtlBytes);
    };
}

Result<ObjScene> load_obj(const std::string& path, bool allow_outside) {
    Result<std::string> text = read_text_file(path, limits::kMaxObjBytes);
    if (!text) return text.error();
    const std::string parent = std::filesystem::path(path).parent_path().string();
    const std::string folder = parent.empty() ? std::string(".") : parent;
    return parse_obj(*text, path, mtl_reader_for_folder(folder, allow_outside));
}

} // namespace canopy::io
