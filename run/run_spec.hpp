// One run of a sweep, and how its configuration is resolved: a method preset (configs/methods/
// NAME.yaml, or a YAML path), the robot count, the seed, and overrides. `omtscan scan` and the
// experiment runner both resolve through here, so a run's key is the same wherever it is made.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace omtscan {

struct RunSpec {
  std::string method;  // preset name ("full") or a path to a YAML config
  std::string scene;   // scene spec ("builtin:empty_square", a world path, ...)
  int robots = 3;      // 0: keep the method's robots.count
  std::uint64_t seed = 0;
  std::vector<std::string> overrides;         // "section.key=value"
  std::map<std::string, std::string> labels;  // grid values of this run, e.g. {"tasks.kappa": "4"}

  /// Arguments for `omtscan scan` (without the program and `scan` itself), output into out_dir.
  std::vector<std::string> scan_args(const std::filesystem::path& out_dir) const;
};

/// The file of a method: NAME.yaml under methods/ in the search paths, or `method` itself when it
/// is a path to an existing file. Throws UnknownNameError listing the presets found.
std::filesystem::path find_method_file(const std::string& method,
                                       const std::vector<std::filesystem::path>& search_paths);

/// Names of the method presets found in the search paths (sorted).
std::vector<std::string> method_names(const std::vector<std::filesystem::path>& search_paths);

/// Loads the method with robots.count, run.seed and the overrides applied, checked against schema.
ResolvedConfig resolve_run_config(const RunSpec& spec, const ConfigSchema& schema,
                                  const std::vector<std::filesystem::path>& search_paths);

/// 16 hex digits identifying a run: hash of its resolved config and its scene.
std::string run_key(const ResolvedConfig& config, const std::string& scene);

}  // namespace omtscan
