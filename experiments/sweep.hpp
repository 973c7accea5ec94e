// Sweep configurations: methods x scenes x robot counts x seeds x parameter grids, with named
// profiles (quick for CI, full for the paper). Expanded into RunSpecs for the runner.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "experiments/run_spec.hpp"

namespace omtscan {

struct SweepProfile {
  std::vector<std::string> methods;
  std::vector<std::string> scenes;
  std::vector<int> robots;
  std::vector<std::uint64_t> seeds;
  /// Parameter grid: every combination of these values is run ("tasks.kappa" -> ["4", "6"]).
  std::vector<std::pair<std::string, std::vector<std::string>>> grid;
  std::vector<std::string> set;  // fixed overrides for every run of the profile
  double timeout_s = 1800.0;     // per run
};

struct SlurmOptions {
  std::string partition;       // empty: the cluster's default
  int cpus_per_task = 1;
  std::string mem = "4G";
  std::string time = "02:00:00";
  int max_parallel = 0;        // %N on the array; 0 = no limit
  std::vector<std::string> extra;  // more #SBATCH lines, verbatim
};

struct SweepConfig {
  std::string name;
  std::string description;
  std::map<std::string, SweepProfile> profiles;
  SlurmOptions slurm;
  bool keep_paths = true;      // keep paths.csv / paths.png of each run
};

/// Reads a sweep file. Throws InputError / ConfigError naming the file, line and key.
SweepConfig load_sweep(const std::filesystem::path& file);
SweepConfig load_sweep_text(const std::string& text, const std::string& name);

/// Every run of a profile, in a fixed order (method, scene, robots, grid, seed). Throws
/// UnknownNameError for a missing profile, listing the profiles.
std::vector<RunSpec> expand_sweep(const SweepConfig& sweep, const std::string& profile);

}  // namespace omtscan
