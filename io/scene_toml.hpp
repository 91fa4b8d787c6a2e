// io/scene_toml: a scene file (TOML) as a flat, ordered list of values, for
// `canopy render scene.toml`.
//
// The file is written by hand and reviewed in diffs, so the reader keeps what
// a message needs: every value carries its table, key and line. It knows the
// shape of a scene file (a top level, named tables, and arrays of tables such
// as [[regions.layers]]), not what the keys mean: the CLI maps each value to
// the option of the same name, so every flag has a key and no list of keys
// can drift from the flags. Numbers are kept as the shortest text that reads
// back to the same double (std::to_chars), so a value in a file and the same
// value on the command line are the same bits.
//
// Limits (io/limits.hpp): kMaxSceneBytes, kMaxSceneValues,
// kMaxSceneTableArray. Deeper nesting than table.key or table.array[].key,
// arrays of arrays, dates and times are errors naming the line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/status.hpp"

namespace canopy::io {

enum class SceneType { Bool, Integer, Float, String, Array };
const char* scene_type_name(SceneType type);

struct SceneItem {
    SceneType type = SceneType::String; // never Array
    std::string text;                   // "true"/"false", a number, or the string itself
};

struct SceneValue {
    std::string table;    // "" = top level, "camera", "regions.layers", ...
    int table_index = -1; // index within an array of tables, -1 = a plain table
    std::string key;      // the key inside the table
    SceneType type = SceneType::String;
    std::vector<SceneItem> items; // one for scalars, one per element for arrays
    int line = 0, column = 0;

    // "camera.fov", "regions.layers[2].color", "style".
    std::string name() const;
};

struct SceneFile {
    std::string path;               // as given
    std::string folder;             // relative paths in the file start here ("." if none)
    std::vector<SceneValue> values; // in file order (line, then column)
};

// Parses scene text; `path` names the file in errors.
Result<SceneFile> parse_scene(std::string_view text, const std::string& path);

// Reads and parses a scene file (at most limits::kMaxSceneBytes).
Result<SceneFile> read_scene_file(const std::string& path);

} // namespace canopy::io
