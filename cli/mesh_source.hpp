// cli/mesh_source: the flags that say how a mesh file is read
// (scene/mesh_source.hpp reads it), shared by `info`, `render` and `animate`.
#pragma once

#include <CLI/CLI.hpp>

#include "scene/mesh_source.hpp"

namespace canopy::cli {

// Adds --texture, --textures-dir, --leaf-material, --kd-space and --allow-outside-paths to `sub`.
void add_mesh_options(CLI::App* sub, scene::MeshSpec& args);

} // namespace canopy::cli
