#include "io/scene_toml.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <toml++/toml.h>

#include "io/limits.hpp"
#include "io/mesh_source.hpp"

namespace canopy::io {
namespace {

Error at(const std::string& path, const toml::source_region& src, const std::string& message) {
    return make_error(ErrorKind::InvalidInput, message, path, int(src.begin.line), int(src.begin.column));
}

std::string number_text(double d) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, d);
    return std::string(buf, r.ptr);
}

std::string number_text(int64_t i) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, i);
    return std::string(buf, r.ptr);
}

struct Flattener {
    const std::string& path;
    SceneFile& out;

    Status limit(const toml::node& n) {
        if (out.values.size() >= limits::kMaxSceneValues)
            return make_error(ErrorKind::LimitExceeded,
                              "more than " + std::to_string(limits::kMaxSceneValues) +
                                  " values in the scene file",
                              path, int(n.source().begin.line), int(n.source().begin.column));
        return {};
    }

    // A scalar to an item; `what` names the value in errors.
    Status item(const toml::node& n, const std::string& what, SceneItem& it) {
        if (auto b = n.as_boolean()) {
            it = {SceneType::Bool, b->get() ? "true" : "false"};
        } else if (auto i = n.as_integer()) {
            it = {SceneType::Integer, number_text(int64_t(i->get()))};
        } else if (auto f = n.as_floating_point()) {
            const double d = f->get();
            if (!(d == d) || d > 1.7976931348623157e308 || d < -1.7976931348623157e308)
                return at(path, n.source(), what + ": expected a finite number");
            it = {SceneType::Float, number_text(d)};
        } else if (auto s = n.as_string()) {
            it = {SceneType::String, s->get()};
        } else if (n.is_array()) {
            return at(path, n.source(), what + ": arrays inside arrays are not scene values");
        } else if (n.is_table()) {
            return at(path, n.source(), what + ": a table is not a value here");
        } else {
            return at(path, n.source(), what + ": dates and times are not scene values");
        }
        return {};
    }

    Status value(const std::string& table, int index, const toml::key& k, const toml::node& n) {
        if (Status s = limit(n); !s) return s;
        SceneValue v;
        v.table = table;
        v.table_index = index;
        v.key = std::string(k.str());
        // The key's position: where a reader looks for a typo'd name.
        const toml::source_region& src = k.source().begin.line ? k.source() : n.source();
        v.line = int(src.begin.line);
        v.column = int(src.begin.column);
        const std::string what = v.name();
        if (const toml::array* a = n.as_array()) {
            v.type = SceneType::Array;
            for (const toml::node& e : *a) {
                if (Status s = limit(e); !s) return s;
                SceneItem it;
                if (Status s = item(e, what, it); !s) return s;
                v.items.push_back(std::move(it));
            }
        } else {
            SceneItem it;
            if (Status s = item(n, what, it); !s) return s;
            v.type = it.type;
            v.items.push_back(std::move(it));
        }
        out.values.push_back(std::move(v));
        return {};
    }

    // Keys of a table at depth 1 (or an element of an array of tables).
    Status inner(const std::string& table, int index, const toml::table& t) {
        for (const auto& [k, n] : t) {
            const std::string key(k.str());
            if (n.is_table() || n.is_array_of_tables())
                return at(path, n.source(),
                          table + "." + key + ": tables nest two deep at most ([table] or [[table.array]])");
            if (Status s = value(table, index, k, n); !s) return s;
        }
        return {};
    }

    Status top(const toml::table& root) {
        for (const auto& [k, n] : root) {
            const std::string key(k.str());
            if (const toml::table* t = n.as_table()) {
                // [name] with keys, and [[name.array]] under it.
                for (const auto& [k2, n2] : *t) {
                    const std::string key2(k2.str());
                    if (const toml::array* a = n2.as_array(); a && n2.is_array_of_tables()) {
                        if (a->size() > limits::kMaxSceneTableArray)
                            return make_error(ErrorKind::LimitExceeded,
                                              key + "." + key2 + ": more than " +
                                                  std::to_string(limits::kMaxSceneTableArray) + " tables",
                                              path, int(n2.source().begin.line),
                                              int(n2.source().begin.column));
                        for (size_t i = 0; i < a->size(); ++i)
                            if (Status s = inner(key + "." + key2, int(i), *(*a)[i].as_table()); !s) return s;
                    } else if (n2.is_table()) {
                        return at(path, n2.source(),
                                  key + "." + key2 +
                                      ": tables nest two deep at most ([table] or [[table.array]])");
                    } else if (Status s = value(key, -1, k2, n2); !s) {
                        return s;
                    }
                }
            } else if (n.is_array_of_tables()) {
                return at(path, n.source(),
                          key + ": an array of tables belongs under a table, e.g. [[regions." + key + "]]");
            } else if (Status s = value("", -1, k, n); !s) {
                return s;
            }
        }
        return {};
    }
};

} // namespace

const char* scene_type_name(SceneType t) {
    switch (t) {
    case SceneType::Bool:
        return "a boolean";
    case SceneType::Integer:
        return "an integer";
    case SceneType::Float:
        return "a number";
    case SceneType::String:
        return "a string";
    case SceneType::Array:
        return "an array";
    }
    return "a value";
}

std::string SceneValue::name() const {
    std::string n = table;
    if (table_index >= 0) {
        n.push_back('[');
        n.append(std::to_string(table_index + 1));
        n.push_back(']');
    }
    if (!n.empty()) n.push_back('.');
    n.append(key);
    return n;
}

Result<SceneFile> parse_scene(std::string_view text, const std::string& path) {
    if (text.size() > limits::kMaxSceneBytes)
        return make_error(ErrorKind::LimitExceeded,
                          "scene is " + std::to_string(text.size()) + " bytes, more than the " +
                              std::to_string(limits::kMaxSceneBytes) + " allowed",
                          path);
    toml::table root;
#if TOML_EXCEPTIONS
    try {
        root = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        return at(path, e.source(), std::string(e.description()));
    }
#else
    toml::parse_result r = toml::parse(text, path);
    if (!r) return at(path, r.error().source(), std::string(r.error().description()));
    root = std::move(r).table();
#endif
    SceneFile out;
    out.path = path;
    const std::string folder = std::filesystem::path(path).parent_path().string();
    out.folder = folder.empty() ? "." : folder;
    Flattener f{path, out};
    if (Status s = f.top(root); !s) return s.error();
    // toml++ keeps keys sorted; a reader expects the file's own order, and the
    // first error a user sees should be the first line that is wrong.
    std::stable_sort(out.values.begin(), out.values.end(), [](const SceneValue& a, const SceneValue& b) {
        return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
    return out;
}

Result<SceneFile> read_scene_file(const std::string& path) {
    auto text = read_text_file(path, limits::kMaxSceneBytes);
    if (!text) return text.error();
    return parse_scene(*text, path);
}

} // namespace canopy::io
