// cli/commands: each subcommand registers its options on a CLI11 app and
// returns the function that runs it. One file per subcommand (cmd_*.cpp).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace canopy::cli {

using Runner = std::function<int()>;

Runner add_render(CLI::App& app);
Runner add_lsystem(CLI::App& app);
Runner add_presets(CLI::App& app);
Runner add_info(CLI::App& app);
Runner add_gallery(CLI::App& app);
Runner add_animate(CLI::App& app);
Runner add_check_manifests(CLI::App& app);
Runner add_diff(CLI::App& app);
Runner add_hash(CLI::App& app);

} // namespace canopy::cli
