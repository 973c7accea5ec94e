// Each subcommand of `omtscan` lives in its own cmd_*.cpp and adds itself to the CLI here.
#pragma once

#include <CLI/CLI.hpp>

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

}  // namespace omtscan::app
