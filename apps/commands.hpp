// Each subcommand of `omtscan` lives in its own cmd_*.cpp and adds itself to the CLI here.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <vector>

namespace omtscan::app {

void add_list_command(CLI::App& app);
void add_assign_command(CLI::App& app);
void add_config_command(CLI::App& app);
void add_tsp_command(CLI::App& app);
void add_scene_command(CLI::App& app);
void add_experiment_command(CLI::App& app);
void add_scan_command(CLI::App& app);
void add_figures_command(CLI::App& app);
void add_smooth_demo_command(CLI::App& app);
void add_plan_once_command(CLI::App& app);

/// Folders searched for `base:` presets: $OMTSCAN_CONFIG_DIR, the source tree's configs/, the
/// installed share/omtscan/configs.
std::vector<std::filesystem::path> config_search_paths();

}  // namespace omtscan::app
