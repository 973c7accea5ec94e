// `omtscan list`: every family, its back-ends and their declared parameters; the fixed sections.
#include <fmt/format.h>

#include "apps/commands.hpp"
#include "scanner/loop/run_config.hpp"

namespace omtscan::app {

namespace {

void print_params(const std::vector<ParamSpec>& params, int indent) {
  for (const auto& p : params) {
    fmt::print("{:{}}{:<24} {}\n{:{}}{:<24} {}\n", "", indent, p.name, p.summary(), "", indent, "",
               p.description);
  }
}

}  // namespace

void add_list_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("list", "list solver families, back-ends and config sections");
  cmd->callback([] {
    const ConfigSchema schema = run_config_schema();
    for (const auto& s : schema.sections()) {
      if (s.is_family) {
        fmt::print("[{}] {} back-ends ({}){}\n", s.name, s.family.family, s.family.description,
                   s.default_backend.empty() ? "" : ", default " + s.default_backend);
        if (s.family.backends.empty()) fmt::print("    (none registered)\n");
        for (const auto& b : s.family.backends) {
          fmt::print("  {} - {}\n", b.name, b.description);
          print_params(b.params, 6);
        }
      } else {
        fmt::print("[{}] {}\n", s.name, s.description);
        print_params(s.params, 4);
      }
      fmt::print("\n");
    }
  });
}

}  // namespace omtscan::app
