// `omtscan config check FILE`: validates a config and prints it fully resolved, with its hash.
#include <fmt/format.h>

#include <cstdlib>

#include "apps/commands.hpp"
#include "core/config.hpp"
#include "scanner/run_config.hpp"

#ifndef OMTSCAN_SOURCE_CONFIG_DIR
#define OMTSCAN_SOURCE_CONFIG_DIR ""
#endif
#ifndef OMTSCAN_INSTALL_CONFIG_DIR
#define OMTSCAN_INSTALL_CONFIG_DIR ""
#endif

namespace omtscan::app {

std::vector<std::filesystem::path> config_search_paths() {
  std::vector<std::filesystem::path> paths;
  if (const char* env = std::getenv("OMTSCAN_CONFIG_DIR"); env && *env) paths.emplace_back(env);
  for (const char* p : {OMTSCAN_SOURCE_CONFIG_DIR, OMTSCAN_INSTALL_CONFIG_DIR}) {
    if (*p && std::filesystem::is_directory(p)) paths.emplace_back(p);
  }
  return paths;
}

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
