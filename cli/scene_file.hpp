// cli/scene_file: `canopy render scene.toml`, a scene file as a set of flags.
//
// Every option of `canopy render` has a key: its long name with dashes as
// underscores, in the table named by the option's help group ("Tree" ->
// [tree], "Camera" -> [camera], "Output" -> [output], "Blobs style" ->
// [blobs], ...; the "Render" group is the top level), without the table's
// own prefix (--regions-preset is [regions] preset) and with -o/--output as
// [output] file. Because the keys are derived from the options, no key can
// exist without its flag or the other way round, and a value from the file
// goes through the very validators and conversions the flag does.
//
// Flags given on the command line win: a file value is applied only to an
// option the command line left alone. Repeatable options (--texture,
// --regions-layer) take the file's values first and the command line's
// after them. The tree source (preset, lsystem, mesh) is one choice: a
// source on the command line replaces the file's. Paths in the file are
// relative to the file's folder (texture binding files are searched for as
// on the command line: the OBJ's folder, then textures_dir). The paths it
// reads (tree.mesh, tree.lsystem, tree.view_file, tree.textures_dir,
// regions.file, regions.painting) must resolve, symbolic links followed,
// inside the file's folder: "scene.toml:LINE:COL: tree.mesh: '/etc/shadow' is
// outside the scene file's folder ..." (exit 3) otherwise, unless
// `allow_outside_paths = true` under [tree] or --allow-outside-paths
// (--allow-outside-paths=false on the command line pins it off: the file
// cannot lift it then). [[regions.layers]] tables replace the
// preset's layers (like --regions-clear-layers plus one --regions-layer
// each).
#pragma once

#include <CLI/CLI.hpp>

#include "core/status.hpp"
#include "io/scene_toml.hpp"

namespace canopy::cli {

// The help groups of `canopy render`, which are the scene file's tables.
inline constexpr const char* kGroupRender = "Render";
inline constexpr const char* kGroupTree = "Tree";
inline constexpr const char* kGroupCamera = "Camera";
inline constexpr const char* kGroupOutput = "Output";
// `canopy animate`'s own options: the [animate] table (and [[animate.camera]]
// tables, one --camera-key each). `canopy render` skips both, so one scene
// file serves the still and the shot.
inline constexpr const char* kGroupAnimation = "Animation";
// `canopy animate`'s wind (plant/wind.hpp): the [wind] table, also skipped by
// `canopy render`.
inline constexpr const char* kGroupWind = "Wind";

// True when the command line chose a tree (positional file, --preset,
// --lsystem or --mesh); the caller says so since the positional may be the
// scene file itself.
Status apply_scene(const io::SceneFile& scene, CLI::App& render, bool command_line_has_tree);

// The key of `opt` in a scene file ("camera.fov"), or "" when it has none
// (--help, positionals, options outside the groups).
std::string scene_key(const CLI::Option& opt);

// The option's value as a scene file writes it (a TOML value: true/false, a
// number, a string, an array of strings), its default when not given, ""
// when it has neither.
std::string scene_value_text(const CLI::Option& opt);

// A TOML basic string of `text` (quotes, backslashes and newlines escaped).
std::string quote_toml(const std::string& text);

} // namespace canopy::cli
