#include "scene/tree_source.hpp"

#include "core/text.hpp"
#include "io/confine.hpp"
#include "io/image_io.hpp"
#include "plant/lsystem/limits.hpp"

namespace canopy::scene {

Result<std::string> read_include(const std::string& including_file, const std::string& path,
                                 const std::string& root_folder, bool allow_outside) {
    std::string full = path;
    if (!path.empty() && path[0] != '/') {
        size_t slash = including_file.find_last_of('/');
        if (slash != std::string::npos) full = including_file.substr(0, slash + 1) + path;
    }
    const io::Confinement conf = io::confine_to({root_folder}, allow_outside);
    if (!io::is_allowed(conf, full))
        return make_error(ErrorKind::InvalidInput,
                          "is outside the L-system file's folder; --allow-outside-paths reads it");
    return io::read_text_file(full, plant::limits::kMaxSourceBytes);
}

plant::IncludeReader include_reader(const std::string& lsystem_file, bool allow_outside) {
    const size_t slash = lsystem_file.find_last_of('/');
    const std::string root = slash == std::string::npos ? "." : lsystem_file.substr(0, slash + 1);
    return [root, allow_outside](const std::string& including, const std::string& path) {
        return read_include(including, path, root, allow_outside);
    };
}

Result<std::vector<std::pair<std::string, std::string>>> read_function_files(const TreeSpec& args) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string& f : args.function_files) {
        auto t = io::read_text_file(f, plant::limits::kMaxFunctionBytes);
        if (!t) return t.error();
        out.emplace_back(f, std::move(*t));
    }
    return out;
}

Result<TreeSource> load_tree(const TreeSpec& args) {
    TreeSource src;
    plant::GrowOptions grow;
    grow.steps = args.steps;
    grow.seed = args.seed;
    if (args.file.empty()) {
        if (!args.function_files.empty())
            return make_error(ErrorKind::InvalidInput,
                              "--functions '" + quote_input(args.function_files[0]) +
                                  "' needs an L-system file (.l) that calls func() or curveX()");
        if (!args.view_file.empty()) // a preset's view is its own: never ignore one in silence
            return make_error(ErrorKind::InvalidInput,
                              "--view-file '" + quote_input(args.view_file) +
                                  "' needs an L-system file (.l); a preset brings its "
                                  "own view");
        std::string name = args.preset.empty() ? std::string(plant::kDefaultPreset) : args.preset;
        const plant::Preset* p = plant::find_preset(name);
        if (!p) {
            std::string known;
            for (const auto& q : plant::presets()) known += (known.empty() ? "" : ", ") + std::string(q.name);
            return make_error(ErrorKind::InvalidInput,
                              "unknown preset '" + quote_input(name) + "' (presets: " + known + ")");
        }
        auto grown = plant::grow_preset(*p, grow);
        if (!grown) return grown.error();
        src.tree = std::move(*grown);
        src.preset = p;
        src.camera_direction = p->camera_direction;
        src.division_diameter = p->division_diameter;
        src.name = std::string(p->name);
        return src;
    }
    auto text = io::read_text_file(args.file, plant::limits::kMaxSourceBytes);
    if (!text) return text.error();
    std::string view_text;
    if (!args.view_file.empty()) {
        auto v = io::read_text_file(args.view_file, plant::limits::kMaxSourceBytes);
        if (!v) return v.error();
        view_text = std::move(*v);
    }
    grow.print = args.print;
    auto functions = read_function_files(args);
    if (!functions) return functions.error();
    grow.function_texts = std::move(*functions);
    // Standard input ("-") is named as compilers name it.
    const std::string name = args.file == "-" ? "<stdin>" : args.file;
    auto grown = plant::grow_tree(*text, name, view_text, args.view_file, grow,
                                  include_reader(args.file, args.allow_outside));
    if (!grown) return grown.error();
    src.tree = std::move(*grown);
    src.name = name;
    return src;
}

} // namespace canopy::scene
