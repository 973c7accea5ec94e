// omtscan: the command-line program. Thin: parses, loads config, calls the libraries.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>

#include "apps/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"omtscan: multi-robot collaborative dense scanning of unknown indoor scenes"};
  app.set_version_flag("--version", std::string("omtscan ") + omtscan::kVersion);
  app.require_subcommand(1);
  app.fallthrough();  // global flags (-q, -v) may also follow the subcommand, as the runner passes
                      // them
  bool verbose = false, quiet = false;
  app.add_flag("-v,--verbose", verbose, "more log output");
  app.add_flag("-q,--quiet", quiet, "errors only");
  app.parse_complete_callback([&] {
    omtscan::init_logging(quiet     ? omtscan::Verbosity::kQuiet
                          : verbose ? omtscan::Verbosity::kVerbose
                                    : omtscan::Verbosity::kNormal);
  });

  omtscan::app::add_list_command(app);
  omtscan::app::add_assign_command(app);
  omtscan::app::add_config_command(app);
  omtscan::app::add_tsp_command(app);
  omtscan::app::add_scene_command(app);
  omtscan::app::add_experiment_command(app);
  omtscan::app::add_scan_command(app);
  omtscan::app::add_figures_command(app);
  omtscan::app::add_smooth_demo_command(app);
  omtscan::app::add_plan_once_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const omtscan::Error& e) {
    std::fprintf(stderr, "omtscan: error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "omtscan: error: out of memory: the input needs more memory than this machine "
                 "gives\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omtscan: internal error: %s\n", e.what());
    return 2;
  }
  return 0;
}
