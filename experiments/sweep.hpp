// Sweep configurations: methods x scenes x robot counts x seeds x parameter grids, with named
// profiles (quick for CI, full for the paper). Expanded into RunSpecs for the runner.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "run/run_spec.hpp"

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
  std::string partition;  // empty: the cluster's default
  int cpus_per_task = 1;
  std::string mem = "4G";
  std::string time = "02:00:00";
  int max_parallel = 0;            // %N on the array; 0 = no limit
  std::vector<std::string> extra;  // more #SBATCH lines, verbatim
};

struct SweepConfig {
  std::string name;
  std::string description;
  std::map<std::string, SweepProfile> profiles;
  SlurmOptions slurm;
  // Keep each run's paths and maps (paths.csv, paths.png, reconstruction.ply, map.bt: what the
  // path figures draw). false keeps run.json and the logs only (5-6 MB less per run).
  bool keep_paths = true;
};

/// How the scene specs of a sweep file are resolved. Besides plain specs (builtin:NAME,
/// apartment:SEED:AREA, a mesh or world path), a sweep may list
///   shared:REL                     -> <shared data>/REL (the Gazebo worlds, ...)
///   ${OMTSCAN_SHARED_DATA}/REL     -> the same, anywhere in a spec
///   benchmark:NAME                 -> every scene of the benchmark set NAME
///   (experiments/benchmarks)
struct SweepLoadOptions {
  std::filesystem::path shared_data;                  // empty: default_shared_data()
  std::vector<std::filesystem::path> benchmark_dirs;  // empty: default_benchmark_dirs(sweep file)
};

/// $OMTSCAN_SHARED_DATA, else the build's OMTSCAN_SHARED_DATA (../shared/data from the project
/// root).
std::filesystem::path default_shared_data();
/// Where benchmark:NAME is looked up: $OMTSCAN_BENCHMARK_DIR, <sweep dir>/../benchmarks,
/// <sweep dir>/benchmarks, the source tree's and the installed experiments/benchmarks.
std::vector<std::filesystem::path> default_benchmark_dirs(const std::filesystem::path& sweep_file);

/// A scene spec with `shared:` and `${OMTSCAN_SHARED_DATA}` expanded to `shared_data` (made
/// absolute and normal); any other spec is returned unchanged.
std::string resolve_scene_spec(const std::string& spec, const std::filesystem::path& shared_data);

/// A named list of scenes (experiments/benchmarks/*.yaml: name, description, scenes).
struct Benchmark {
  std::string name;
  std::string description;
  std::vector<std::string> scenes;  // resolved (shared: expanded)
};
/// Reads a benchmark file. Throws InputError / ConfigError naming the file, line and key.
Benchmark load_benchmark(const std::filesystem::path& file,
                         const std::filesystem::path& shared_data = {});
/// The file of benchmark:NAME: NAME.yaml or benchmark-NAME.yaml in the first folder that has it;
/// NAME itself when it ends in .yaml (relative to `base`). Throws UnknownNameError listing the
/// sets.
std::filesystem::path find_benchmark(const std::string& name,
                                     const std::vector<std::filesystem::path>& dirs,
                                     const std::filesystem::path& base = {});
/// Names of the benchmark sets in the folders ("80", "quick" for benchmark-80.yaml, ...), sorted.
std::vector<std::string> benchmark_names(const std::vector<std::filesystem::path>& dirs);

/// Reads a sweep file. Throws InputError / ConfigError naming the file, line and key.
SweepConfig load_sweep(const std::filesystem::path& file, const SweepLoadOptions& options = {});
SweepConfig load_sweep_text(const std::string& text, const std::string& name,
                            const SweepLoadOptions& options = {});

/// Every run of a profile, in a fixed order (method, scene, robots, grid, seed). Throws
/// UnknownNameError for a missing profile, listing the profiles.
std::vector<RunSpec> expand_sweep(const SweepConfig& sweep, const std::string& profile);

}  // namespace omtscan
