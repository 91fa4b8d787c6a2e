#include "cli/scene_file.hpp"

#include "core/text.hpp"
#include "io/confine.hpp"

#include <filesystem>
#include <map>
#include <set>

namespace canopy::cli {
namespace {

Error at(const io::SceneFile& f, const io::SceneValue& v, const std::string& message) {
    return make_error(ErrorKind::InvalidInput, v.name() + ": " + message, f.path, v.line, v.column);
}

// "Blobs style" -> "blobs"; "Render" -> "" (top level); "" for others.
std::optional<std::string> table_of_group(const std::string& group) {
    if (group == kGroupRender) return std::string();
    if (group == kGroupTree || group == kGroupCamera || group == kGroupOutput) return ascii_lower(group);
    if (group == kGroupAnimation) return std::string("animate");
    if (group == kGroupWind) return std::string("wind");
    const std::string suffix = " style";
    if (group.size() > suffix.size() &&
        group.compare(group.size() - suffix.size(), suffix.size(), suffix) == 0)
        return ascii_lower(group.substr(0, group.size() - suffix.size()));
    return std::nullopt;
}

// Options whose values are paths (relative to the scene file's folder). A
// --texture binding's file is not one: it is searched for in the OBJ's folder
// and the textures_dir folders, as on the command line.
bool is_path_option(const std::string& lname) {
    static const std::set<std::string> paths = {"lsystem",  "mesh",   "view-file",    "textures-dir",
                                                "output",   "passes", "regions-file", "regions-painting",
                                                "functions"};
    return paths.count(lname) != 0;
}

// Path options that name files or folders to read: confined to the scene
// file's folder unless allow_outside_paths (the written ones, output and
// passes, are not reads).
bool is_read_path_option(const std::string& lname) {
    return is_path_option(lname) && lname != "output" && lname != "passes";
}

// Whether the paths of `f` may leave its folder: the command line's
// --allow-outside-paths[=true|false] when given (the file cannot change it),
// else the file's own tree.allow_outside_paths.
bool outside_allowed(const io::SceneFile& f, const std::map<std::string, CLI::Option*>& by_key) {
    auto it = by_key.find("tree.allow_outside_paths");
    if (it == by_key.end()) return false;
    if (it->second->count() > 0) return it->second->as<bool>();
    for (const io::SceneValue& v : f.values)
        if (v.table_index < 0 && v.name() == "tree.allow_outside_paths")
            return v.type == io::SceneType::Bool && v.items[0].text == "true";
    return false;
}

std::string resolve(const io::SceneFile& f, const std::string& p) {
    if (p == "-") return "./-"; // a file named "-" in a scene file, never standard input
    if (p.empty() || std::filesystem::path(p).is_absolute() || f.folder == ".") return p;
    return (std::filesystem::path(f.folder) / p).lexically_normal().string();
}

enum class Kind { Flag, Integer, Number, Text };

Kind kind_of(const CLI::Option& o) {
    if (o.get_expected_max() == 0) return Kind::Flag;
    std::string t = o.get_type_name();
    t = t.substr(0, t.find(':'));
    if (t == "INT" || t == "UINT") return Kind::Integer;
    if (t == "FLOAT") return Kind::Number;
    return Kind::Text;
}

bool repeatable(const CLI::Option& o) {
    return o.get_items_expected_max() > 1;
}

// The option's value(s) from a scene value, or an error naming the key.
Result<std::vector<std::string>> texts(const io::SceneFile& f, const io::SceneValue& v,
                                       const CLI::Option& o) {
    const Kind k = kind_of(o);
    const std::string lname = o.get_lnames().front();
    auto expect = [&](const char* what) {
        return at(f, v, std::string("expected ") + what + ", got " + io::scene_type_name(v.type));
    };
    std::vector<std::string> out;
    switch (k) {
    case Kind::Flag:
        if (v.type != io::SceneType::Bool) return expect("true or false");
        return std::vector<std::string>{v.items[0].text};
    case Kind::Integer:
        if (v.type != io::SceneType::Integer) return expect("an integer");
        return std::vector<std::string>{v.items[0].text};
    case Kind::Number:
        if (v.type != io::SceneType::Integer && v.type != io::SceneType::Float) return expect("a number");
        return std::vector<std::string>{v.items[0].text};
    case Kind::Text:
        break;
    }
    if (repeatable(o)) {
        // A string, or an array of strings: one value each.
        for (const auto& it : v.items) {
            if (it.type != io::SceneType::String) return expect("a string or an array of strings");
            out.push_back(it.text);
        }
        return out;
    }
    if (v.type == io::SceneType::String) return std::vector<std::string>{v.items[0].text};
    if (v.type == io::SceneType::Array) {
        // [x, y, z] for the X,Y,Z flags, [w, h] for WxH.
        std::string joined;
        for (size_t i = 0; i < v.items.size(); ++i) {
            const auto& it = v.items[i];
            if (it.type != io::SceneType::Integer && it.type != io::SceneType::Float)
                return expect("a string or an array of numbers");
            if (i) joined += lname == "size" ? "x" : ",";
            joined += it.text;
        }
        return std::vector<std::string>{joined};
    }
    return expect("a string");
}

// [[regions.layers]] keys and how many numbers each takes (0 = a string).
const std::map<std::string, int>& layer_keys() {
    static const std::map<std::string, int> k = {{"name", 0},      {"color", 0},    {"diffuse", 4},
                                                 {"spherical", 4}, {"centre", 4},   {"age", 4},
                                                 {"view", 4},      {"contrast", 2}, {"opacity", 1}};
    return k;
}

// One layer table as a --regions-layer edit "NAME:key=value;...".
Result<std::string> layer_edit(const io::SceneFile& f, const std::vector<const io::SceneValue*>& vals) {
    std::string name, body;
    for (const io::SceneValue* v : vals) {
        auto k = layer_keys().find(v->key);
        if (k == layer_keys().end())
            return at(f, *v,
                      "unknown key (known: name, color, diffuse, spherical, centre, age, view, contrast, "
                      "opacity)");
        if (k->second == 0) {
            if (v->type != io::SceneType::String)
                return at(f, *v, std::string("expected a string, got ") + io::scene_type_name(v->type));
            std::string s = v->items[0].text;
            if (s.find_first_of(":;") != std::string::npos) return at(f, *v, "must not contain ':' or ';'");
            if (v->key == "name") {
                if (s.empty()) return at(f, *v, "must not be empty");
                name = s;
                continue;
            }
            if (!s.empty() && s[0] == '#') s.erase(0, 1);
            body += (body.empty() ? "" : ";") + v->key + "=" + s;
            continue;
        }
        const bool scalar = k->second == 1;
        if (scalar ? (v->type != io::SceneType::Integer && v->type != io::SceneType::Float)
                   : (v->type != io::SceneType::Array || v->items.size() != size_t(k->second)))
            return at(f, *v,
                      scalar ? "expected a number"
                             : "expected an array of " + std::to_string(k->second) + " numbers");
        std::string list;
        for (const auto& it : v->items) {
            if (it.type != io::SceneType::Integer && it.type != io::SceneType::Float)
                return at(f, *v, "expected numbers");
            list += (list.empty() ? "" : ",") + it.text;
        }
        body += (body.empty() ? "" : ";") + v->key + "=" + list;
    }
    if (name.empty()) {
        io::SceneValue where = *vals.front();
        where.key = "name";
        return at(f, where, "every layer needs a name");
    }
    return name + ":" + body;
}

// One [[animate.camera]] table as a --camera-key value "FRAME:key=value,...".
Result<std::string> camera_edit(const io::SceneFile& f, const std::vector<const io::SceneValue*>& vals) {
    std::string frame, body;
    for (const io::SceneValue* v : vals) {
        if (v->key != "frame" && v->key != "azimuth" && v->key != "elevation" && v->key != "distance")
            return at(f, *v, "unknown key (known: frame, azimuth, elevation, distance)");
        if (v->type != io::SceneType::Integer && v->type != io::SceneType::Float)
            return at(f, *v, std::string("expected a number, got ") + io::scene_type_name(v->type));
        if (v->key == "frame")
            frame = v->items[0].text;
        else
            body += (body.empty() ? "" : ",") + v->key + "=" + v->items[0].text;
    }
    if (frame.empty()) {
        io::SceneValue where = *vals.front();
        where.key = "frame";
        return at(f, where, "every camera key needs a frame");
    }
    return body.empty() ? frame : frame + ":" + body;
}

Status run(const io::SceneFile& f, const io::SceneValue& v, CLI::Option& o) {
    try {
        o.run_callback();
    } catch (const CLI::Error& e) {
        return at(f, v, e.what());
    }
    return {};
}

} // namespace

std::string scene_key(const CLI::Option& o) {
    if (o.get_lnames().empty()) return {};
    auto table = table_of_group(o.get_group());
    if (!table) return {};
    std::string name = o.get_lnames().front();
    if (*table == "output" && name == "output") name = "file";
    const std::string prefix = *table + "-";
    if (!table->empty() && name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0)
        name = name.substr(prefix.size());
    for (char& c : name)
        if (c == '-') c = '_';
    return table->empty() ? name : *table + "." + name;
}

Status apply_scene(const io::SceneFile& f, CLI::App& render, bool command_line_has_tree) {
    std::map<std::string, CLI::Option*> by_key;
    for (CLI::Option* o : render.get_options()) {
        const std::string k = scene_key(*o);
        if (!k.empty()) by_key[k] = o;
    }
    static const std::set<std::string> tree_source = {"tree.preset", "tree.lsystem", "tree.mesh"};
    const io::Confinement conf = io::confine_to({f.folder}, outside_allowed(f, by_key));

    // File values per option, in file order; layers per table.
    std::map<CLI::Option*, std::pair<const io::SceneValue*, std::vector<std::string>>> file_values;
    std::map<int, std::vector<const io::SceneValue*>> layers, cameras;
    const bool animates = by_key.count("animate.camera_key") != 0;
    for (const io::SceneValue& v : f.values) {
        if (v.table == "regions.layers") {
            layers[v.table_index].push_back(&v);
            continue;
        }
        if (v.table == "animate.camera" && v.table_index >= 0) {
            if (animates) cameras[v.table_index].push_back(&v);
            continue;
        }
        if ((v.table == "animate" || v.table == "wind") && !animates) continue; // for `canopy animate`
        if (v.table_index >= 0)
            return at(f, v,
                      "unknown table (the arrays of tables are [[regions.layers]] and [[animate.camera]])");
        const std::string key = v.name();
        auto it = by_key.find(key);
        if (it == by_key.end()) {
            const bool known_table = v.table.empty() || v.table == "tree" || v.table == "camera" ||
                                     v.table == "output" || v.table == "photo" || v.table == "blobs" ||
                                     v.table == "regions" || v.table == "animate" || v.table == "wind";
            if (!known_table)
                return at(f, v,
                          "unknown table [" + v.table +
                              "] (tables: tree, camera, output, photo, blobs, regions, animate, wind)");
            return at(f, v, "unknown key (every key is a flag of `canopy render`; see docs/scenes.md)");
        }
        CLI::Option* o = it->second;
        auto t = texts(f, v, *o);
        if (!t) return t.error();
        const std::string lname = o->get_lnames().front();
        for (std::string& s : *t) {
            if (is_path_option(lname)) s = resolve(f, s);
            if (is_read_path_option(lname) && !s.empty() && !io::is_allowed(conf, s))
                return at(f, v,
                          "'" + quote_input(s, 80) +
                              "' is outside the scene file's folder; allow_outside_paths = true under [tree] "
                              "or --allow-outside-paths reads it");
        }
        file_values[o] = {&v, std::move(*t)};
    }
    std::vector<std::string> layer_edits, camera_edits;
    for (const auto& [index, vals] : layers) {
        auto e = layer_edit(f, vals);
        if (!e) return e.error();
        layer_edits.push_back(*e);
    }
    for (const auto& [index, vals] : cameras) {
        auto e = camera_edit(f, vals);
        if (!e) return e.error();
        camera_edits.push_back(*e);
    }

    // Apply in file order, so the first bad line is the one reported.
    std::vector<std::pair<const io::SceneValue*, CLI::Option*>> order;
    for (auto& [o, fv] : file_values) order.emplace_back(fv.first, o);
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
        return a.first->line != b.first->line ? a.first->line < b.first->line
                                              : a.first->column < b.first->column;
    });
    for (const auto& [v, o] : order) {
        const std::vector<std::string>& vals = file_values[o].second;
        const std::string key = scene_key(*o);
        if (tree_source.count(key) && command_line_has_tree) continue;
        if (repeatable(*o)) {
            const std::vector<std::string> cli = o->results();
            o->clear();
            for (const auto& s : vals) o->add_result(s);
            for (const auto& s : cli) o->add_result(s);
        } else if (o->count() > 0) {
            continue; // the command line wins
        } else {
            o->add_result(vals.front());
        }
        if (Status s = run(f, *v, *o); !s) return s;
    }
    if (!layer_edits.empty()) {
        CLI::Option* clear = by_key.count("regions.clear_layers") ? by_key["regions.clear_layers"] : nullptr;
        CLI::Option* edit = by_key.count("regions.layer") ? by_key["regions.layer"] : nullptr;
        if (!clear || !edit)
            return make_error(ErrorKind::Internal, "[[regions.layers]] has no flags to map to");
        const io::SceneValue& first = *layers.begin()->second.front();
        if (clear->count() == 0) {
            clear->add_result("true");
            if (Status s = run(f, first, *clear); !s) return s;
        }
        const std::vector<std::string> cli = edit->results();
        edit->clear();
        for (const auto& s : layer_edits) edit->add_result(s);
        for (const auto& s : cli) edit->add_result(s);
        if (Status s = run(f, first, *edit); !s) return s;
    }
    if (!camera_edits.empty()) {
        // The file's keys first, the command line's after them.
        CLI::Option* keys = by_key["animate.camera_key"];
        const std::vector<std::string> cli = keys->results();
        keys->clear();
        for (const auto& s : camera_edits) keys->add_result(s);
        for (const auto& s : cli) keys->add_result(s);
        if (Status s = run(f, *cameras.begin()->second.front(), *keys); !s) return s;
    }
    return {};
}

std::string quote_toml(const std::string& t) {
    std::string q = "\"";
    for (char c : t) {
        if (c == '\n') {
            q += "\\n";
            continue;
        }
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}

std::string scene_value_text(const CLI::Option& o) {
    const Kind k = kind_of(o);
    std::vector<std::string> vals = o.count() > 0 ? o.results() : std::vector<std::string>{};
    if (o.count() == 0) {
        const std::string d = o.get_default_str();
        if (!d.empty()) vals = {d};
    }
    if (k == Kind::Flag) {
        // Given: its value; else its captured default (a flag that is on by default), else off.
        if (o.count() > 0) return o.as<bool>() ? "true" : "false";
        const std::string d = ascii_lower(o.get_default_str());
        return d == "true" || d == "1" ? "true" : "false";
    }
    if (vals.empty()) return {};
    const auto quoted = quote_toml;
    if (k == Kind::Integer || k == Kind::Number) return vals.back();
    if (repeatable(o)) {
        std::string a = "[";
        for (size_t i = 0; i < vals.size(); ++i) a += (i ? ", " : "") + quoted(vals[i]);
        return a + "]";
    }
    return quoted(vals.back());
}

} // namespace canopy::cli
