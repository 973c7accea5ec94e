// The experiment runner: a sweep becomes a manifest of runs keyed by config hash; each run is one
// `omtscan scan` in its own process (a crash or hang cannot take the sweep down), with a per-run
// timeout; results are written atomically under DIR/runs/<key>/ and finished runs are skipped on
// resume. Back-ends: a local worker pool (default) or a Slurm job array (experiments/slurm.hpp).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "experiments/sweep.hpp"

namespace omtscan {

enum class RunState { kPending, kOk, kFailed };
std::string to_string(RunState s);

struct RunRecord {
  std::string key;
  RunSpec spec;
  RunState state = RunState::kPending;
  std::string reason;  // why it failed
  double wall_s = 0.0;
};

struct SweepManifest {
  std::string sweep;
  std::string profile;
  double timeout_s = 1800.0;
  bool keep_paths = true;  // false: a finished run keeps only run.json, status.json and its logs
  std::vector<RunRecord> runs;
};

struct RunnerOptions {
  int jobs = 1;
  std::filesystem::path scan_program;  // empty: this executable
  std::vector<std::string> scan_subcommand{"scan"};
  bool progress = true;  // a progress line on stderr
  bool resume = false;   // keep finished runs; without it, an existing DIR is an error
};

struct SweepSummary {
  int total = 0, ok = 0, failed = 0, skipped = 0;
  double wall_s = 0.0;
  std::string brief() const;  // "40 runs: 37 ok (12 skipped), 3 failed, 4m12s"
};

/// Resolves every run of the profile (config hash keys); writes nothing. Throws UnknownNameError
/// for a profile the sweep does not have, ConfigError for a run's config.
SweepManifest plan_sweep(const SweepConfig& sweep, const std::string& profile,
                         const ConfigSchema& schema,
                         const std::vector<std::filesystem::path>& search_paths);
/// What differs between two manifests (sweep, profile, runs, timeout, keep_paths); "" when alike.
std::string manifest_difference(const SweepManifest& before, const SweepManifest& now);
/// plan_sweep, then writes DIR/sweep.json atomically. When DIR already holds a sweep.json (a
/// resume), it must describe the same sweep: else InputError saying what differs.
SweepManifest prepare_sweep(const SweepConfig& sweep, const std::string& profile,
                            const std::filesystem::path& out_dir, const ConfigSchema& schema,
                            const std::vector<std::filesystem::path>& search_paths);
/// Reads DIR/sweep.json. Throws InputError.
SweepManifest read_manifest(const std::filesystem::path& out_dir);

std::filesystem::path run_dir(const std::filesystem::path& out_dir, const std::string& key);
/// The recorded state of a run (ok needs a run.json that reads as a result: a JSON object with
/// 'metrics'; a truncated or malformed one makes the run pending, with the reason).
RunState read_run_state(const std::filesystem::path& out_dir, const std::string& key,
                        std::string* reason = nullptr);

/// Executes one run to completion in this process's child (used by the pool and by Slurm array
/// tasks): spawn, wait with the manifest's timeout, drop the path and map files unless the
/// manifest keeps them, write DIR/runs/<key>/status.json atomically.
RunRecord execute_run(const RunRecord& run, const std::filesystem::path& out_dir,
                      const SweepManifest& manifest, const RunnerOptions& options);

/// Runs every pending run of the manifest with a pool of options.jobs workers.
SweepSummary run_local(SweepManifest& manifest, const std::filesystem::path& out_dir,
                       const RunnerOptions& options);

/// Writes DIR/summary.csv (one row per run: spec, labels, state, every metric) and returns its
/// path.
std::filesystem::path collect_results(const std::filesystem::path& out_dir);

}  // namespace omtscan
