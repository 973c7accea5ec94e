// `omtscan config check FILE`: validates a config and prints it fully resolved, with its hash.
#include <fmt/format.h>

#include "apps/commands.hpp"
#include "core/config.hpp"
#include "run/config_paths.hpp"
#include "scanner/loop/run_config.hpp"

namespace omtscan::app {

void add_config_command(CLI::App& app) {
  auto* config = app.add_subcommand("config", "work with run configurations");
  config->require_subcommand(1);
  auto* check = config->add_subcommand("check", "validate a config file and print it resolved");
  auto file = std::make_shared<std::string>();
  auto overrides = std::make_shared<std::vector<std::string>>();
  check->add_option("file", *file, "YAML config")->required();
  check->add_option("--set", *overrides, "override section.key=value (repeatable)");
  check->callback([file, overrides] {
    ConfigLoadOptions opts;
    opts.search_paths = config_search_paths();
    opts.overrides = *overrides;
    const ResolvedConfig cfg = load_config(*file, run_config_schema(), opts);
    fmt::print("# resolved from: {}\n# hash: {}\n{}", join_names(cfg.sources), cfg.hash(),
               cfg.to_yaml());
  });
}

}  // namespace omtscan::app
