// canopy lsystem: derive an L-system and report on it, print it, or export it.
// canopy presets: list the built-in trees.
#include <cstdio>
#include <memory>
#include <sstream>

#include <toml++/toml.h>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/render_setup.hpp"
#include "core/text.hpp"
#include "io/image_io.hpp"
#include "plant/grouping.hpp"
#include "plant/grow.hpp"
#include "plant/lsystem/limits.hpp"
#include "plant/lsystem/lsystem.hpp"
#include "plant/mesher.hpp"
#include "plant/obj_export.hpp"
#include "scene/tree_source.hpp"

namespace canopy::cli {
namespace {

struct LsystemArgs {
    scene::TreeSpec source;
    bool stats = false;
    bool json = false;
    bool print = false;
    std::string obj;
    double division_diameter = -1.0;
};

int run_lsystem(LsystemArgs& a) {
    // The grammar text, from the file or the preset.
    std::string text, name;
    const plant::Preset* preset = nullptr;
    if (!a.source.file.empty()) {
        auto t = io::read_text_file(a.source.file, plant::limits::kMaxSourceBytes);
        if (!t) return report(t.error());
        text = std::move(*t);
        name = a.source.file;
    } else {
        std::string pname = a.source.preset.empty() ? std::string(plant::kDefaultPreset) : a.source.preset;
        preset = plant::find_preset(pname);
        if (!preset)
            return report(make_error(ErrorKind::InvalidInput, "unknown preset '" + quote_input(pname) + "'"));
        text = std::string(preset->grammar);
        name = std::string(preset->file_name);
    }
    // Query modules are filled by the turtle as the render would fill them,
    // and func() reads the view's functions and --functions.
    plant::ViewParams view = preset ? preset->view : plant::ViewParams{};
    if (!preset && !a.source.view_file.empty()) {
        auto vt = io::read_text_file(a.source.view_file, plant::limits::kMaxSourceBytes);
        if (!vt) return report(vt.error());
        auto v = plant::parse_view_file(*vt, a.source.view_file);
        if (!v) return report(v.error());
        view = *v;
    }
    auto extra = scene::read_function_files(a.source);
    if (!extra) return report(extra.error());
    auto table = plant::load_functions(view, a.source.view_file, *extra,
                                       scene::include_reader(name, a.source.allow_outside));
    if (!table) return report(table.error());
    auto ls = plant::parse_lsystem(text, name, scene::include_reader(name, a.source.allow_outside), &*table);
    if (!ls) return report(ls.error());
    for (const std::string& w : ls->warnings) std::fprintf(stderr, "canopy: warning: %s\n", w.c_str());
    plant::DeriveOptions dopt;
    dopt.steps = a.source.steps;
    dopt.seed = a.source.seed;
    dopt.print = print_to_stderr;
    dopt.fill_queries = plant::turtle_queries(*ls, view);
    auto d = plant::derive(*ls, dopt);
    if (!d) return report(d.error());

    if (a.print) std::printf("%s\n", plant::to_cpfg(*d).c_str());

    if (!a.stats && !a.json && a.obj.empty()) {
        if (!a.print) std::printf("%zu modules after %d steps\n", d->string.size(), d->steps);
        return kExitOk;
    }
    a.source.print = nullptr; // its printf text was shown by the derivation above
    auto src = scene::load_tree(a.source);
    if (!src) return report(src.error());
    const plant::TreeModel& model = src->tree.model;
    double dd = a.division_diameter >= 0.0 ? a.division_diameter : src->division_diameter;
    if (!(dd > 0.0)) dd = plant::default_division_diameter(model); // as the blob style groups it
    plant::Grouping grouping = plant::group_leaves(model, dd);

    if (a.stats || a.json) {
        auto counts = plant::count_symbols(*d);
        if (a.json) {
            toml::table counts_table;
            for (const auto& [sym, n] : counts) counts_table.insert(sym, int64_t(n));
            toml::table root{{"source", name},
                             {"steps", d->steps},
                             {"seed", int64_t(d->seed)},
                             {"modules", int64_t(d->string.size())},
                             {"counts", std::move(counts_table)},
                             {"segments", int64_t(model.segments.size())},
                             {"leaves", int64_t(model.leaves.size())},
                             {"division_diameter", dd},
                             {"groups", int64_t(plant::leafy_group_count(grouping))},
                             {"structure_segments", int64_t(grouping.structure.size())}};
            std::ostringstream out;
            out << toml::json_formatter{root};
            std::printf("%s\n", out.str().c_str());
        } else {
            std::printf("source:    %s\nsteps:     %d\nseed:      %llu\nmodules:   %zu\n", name.c_str(),
                        d->steps, (unsigned long long)d->seed, d->string.size());
            for (const auto& [sym, n] : counts) std::printf("  %-4s %zu\n", sym.c_str(), n);
            std::printf("segments:  %zu\nleaves:    %zu\ngroups:    %zu (division diameter %g; %zu structure "
                        "segments)\n",
                        model.segments.size(), model.leaves.size(), plant::leafy_group_count(grouping), dd,
                        grouping.structure.size());
        }
    }
    if (!a.obj.empty()) {
        plant::MeshOptions mo;
        plant::use_grouping(mo, grouping, false);
        auto tm = plant::mesh_tree(model, mo);
        if (!tm) return report(tm.error());
        std::string base = a.obj.size() > 4 && a.obj.substr(a.obj.size() - 4) == ".obj"
                               ? a.obj.substr(0, a.obj.size() - 4)
                               : a.obj;
        std::string mtl = base + ".mtl";
        size_t slash = mtl.find_last_of('/');
        plant::ObjOptions oo;
        oo.source_name = name;
        oo.mtl_file = slash == std::string::npos ? mtl : mtl.substr(slash + 1);
        auto ex = plant::export_obj(model, *tm, &grouping, oo);
        if (!ex) return report(ex.error());
        for (auto [path, bytes] :
             {std::pair{a.obj, &ex->obj}, std::pair{mtl, &ex->mtl}, std::pair{base + ".json", &ex->json}})
            if (Status s = io::write_file_atomic(path, *bytes); !s) return report(s.error());
    }
    return kExitOk;
}

int run_presets(bool json) {
    if (json) {
        toml::array list;
        for (const auto& p : plant::presets())
            list.push_back(toml::table{{"name", std::string(p.name)},
                                       {"description", std::string(p.description)},
                                       {"division_diameter", p.division_diameter}});
        std::ostringstream out;
        out << toml::json_formatter{toml::table{{"presets", std::move(list)}}};
        std::printf("%s\n", out.str().c_str());
        return kExitOk;
    }
    for (const auto& p : plant::presets())
        std::printf("%-12s %s\n", std::string(p.name).c_str(), std::string(p.description).c_str());
    return kExitOk;
}

} // namespace

Runner add_lsystem(CLI::App& app) {
    auto a = std::make_shared<LsystemArgs>();
    CLI::App* sub =
        app.add_subcommand("lsystem", "Derive an L-system: statistics, the string, or an OBJ export");
    sub->add_option("file", a->source.file, "L-system file (.l); without it, --preset");
    sub->add_option("--preset", a->source.preset, "Built-in tree instead of a file");
    sub->add_option("--view-file", a->source.view_file, "cpfg view file (.v)");
    sub->add_option("--functions", a->source.function_files,
                    "cpfg function and contour files (.func .fset .con .cset), after the view file's");
    sub->add_option("--steps", a->source.steps, "Derivation steps (default: the grammar's derivation length)")
        ->check(CLI::Range(0, 1000));
    sub->add_option_function<uint64_t>(
        "--seed", [a](uint64_t s) { a->source.seed = s; }, "Seed of stochastic productions");
    sub->add_flag("--stats", a->stats, "Module counts per symbol, segments, leaves and leaf groups");
    sub->add_flag("--json", a->json,
                  "The statistics as JSON (total under \"modules\", per symbol under \"counts\")");
    sub->add_flag("--print", a->print, "Print the derived string in cpfg notation");
    sub->add_flag("--allow-outside-paths", a->source.allow_outside,
                  "Let #include name files outside the L-system file's folder (default: refused)");
    sub->add_option(
        "--obj", a->obj,
        "Write the tree as OBJ (+ .mtl, + .json sidecar with generation, diameter, path length, group)");
    sub->add_option(
        "--division-diameter", a->division_diameter,
        "Leaf-group threshold for --stats and --obj (default: the preset's; for an L-system file 0.35 "
        "of its thickest branch, as the blob style)");
    return [a] { return run_lsystem(*a); };
}

Runner add_presets(CLI::App& app) {
    auto json = std::make_shared<bool>(false);
    CLI::App* sub = app.add_subcommand("presets", "List the built-in trees");
    sub->add_flag("--json", *json, "As JSON");
    return [json] { return run_presets(*json); };
}

} // namespace canopy::cli
