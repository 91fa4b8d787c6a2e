// scene/tree_source: where a scene's tree comes from when it is grown: a
// built-in preset, or an L-system file (.l, with an optional cpfg view file
// and function files).
//
// This is the one place a grown tree's files are read, so `canopy render`,
// `canopy lsystem`, `canopy animate` and a program that links the library
// read the same file the same way (and draw the same tree). It prints
// nothing: the grammar's printf text goes to TreeSpec::print, its warnings
// come back in GrownTree::warnings for the caller to show.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/status.hpp"
#include "plant/grow.hpp"
#include "plant/presets.hpp"

namespace canopy::scene {

struct TreeSpec {
    std::string file;      // an L-system file; empty = a preset
    std::string preset;    // empty = the default preset (when no file)
    std::string view_file; // cpfg view file for `file`
    int steps = -1;        // -1 = the grammar's derivation length
    std::optional<uint64_t> seed;
    bool allow_outside = false;              // #include may name files outside the L-system file's folder
    std::vector<std::string> function_files; // .func .fset .con .cset files, as cpfg takes them
    // Where the grammar's printf/fprintf(stderr) text goes; empty = nowhere.
    std::function<void(std::string_view)> print;
};

// The function files' (name, contents), read for the grammar.
Result<std::vector<std::pair<std::string, std::string>>> read_function_files(const TreeSpec& spec);

struct TreeSource {
    plant::GrownTree tree; // tree.warnings: what the grammar's reading warned of
    const plant::Preset* preset = nullptr;
    glm::dvec3 camera_direction{0.0, 0.0, 1.0}; // toward the camera
    double division_diameter = 0.0;
    std::string name; // for messages
};

// Reads and grows the tree (file access for .l and #include happens here).
// An #include must resolve (symbolic links followed) inside the folder of
// spec.file unless spec.allow_outside: "file:line: #include '...' is
// outside ..." (ErrorKind::InvalidInput) otherwise.
Result<TreeSource> load_tree(const TreeSpec& spec);

// Reads an #include relative to the including file, for plant::IncludeReader;
// refuses one that resolves outside `root_folder` unless allow_outside.
Result<std::string> read_include(const std::string& including_file, const std::string& path,
                                 const std::string& root_folder, bool allow_outside);

// read_include confined to the folder of `lsystem_file` (the top-level file).
plant::IncludeReader include_reader(const std::string& lsystem_file, bool allow_outside);

} // namespace canopy::scene
