// `omtscan experiment run|run-one|collect`: sweeps over methods, scenes, robot counts, seeds and
// parameter grids; local worker pool or Slurm array; resumable; summary CSV.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>

#include "apps/commands.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "experiments/runner.hpp"
#include "experiments/slurm.hpp"
#include "io/output_path.hpp"
#include "run/config_paths.hpp"
#include "scanner/loop/run_config.hpp"

namespace omtscan::app {

namespace fs = std::filesystem;

namespace {

struct RunArgs {
  std::string config;
  std::string profile = "quick";
  std::string out;
  int jobs = 1;
  std::string backend = "local";
  bool resume = false;
  std::string scan_program;
};

int run_sweep(const RunArgs& a) {
  if (a.backend != "local" && a.backend != "slurm") {
    throw UnknownNameError("unknown backend '" + a.backend + "'; valid: local, slurm");
  }
  const fs::path out(a.out);
  if (out.empty()) throw InputError({"--out"}, "an empty path; name a folder for the results");
  if (fs::exists(out / "sweep.json") && !a.resume) {
    throw Error(out.string() +
                " already holds a sweep; pass --resume to finish it, or choose another --out");
  }
  const SweepConfig sweep = load_sweep(a.config);
  prepare_output_dir(out, "--out");  // before the runs are resolved and started
  SweepManifest m =
      prepare_sweep(sweep, a.profile, out, run_config_schema(), config_search_paths());
  log::info("sweep '{}' profile '{}': {} runs into {} ({} backend)", sweep.name, a.profile,
            m.runs.size(), out.string(), a.backend);
  RunnerOptions opts;
  opts.jobs = a.jobs;
  opts.resume = a.resume;
  opts.scan_program = a.scan_program;
  const SweepSummary s =
      a.backend == "slurm" ? run_slurm(m, sweep.slurm, out, opts) : run_local(m, out, opts);
  const fs::path csv = collect_results(out);
  fmt::print("{}\nsummary: {}\n", s.brief(), csv.string());
  for (const auto& r : m.runs) {
    if (r.state == RunState::kFailed)
      fmt::print("failed: {} {} {} R={} seed={}: {}\n", r.key, r.spec.method, r.spec.scene,
                 r.spec.robots, r.spec.seed, r.reason);
  }
  return s.failed > 0 ? 3 : 0;
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto* exp = app.add_subcommand("experiment", "run sweeps of scans and collect their results");
  exp->require_subcommand(1);

  auto args = std::make_shared<RunArgs>();
  auto* run = exp->add_subcommand("run", "run every run of a sweep profile (resumable)");
  run->add_option("config", args->config, "sweep YAML (experiments/configs/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--profile", args->profile, "profile of the sweep (quick, full, ...)")
      ->capture_default_str();
  run->add_option("--out", args->out, "result folder")->required();
  run->add_option("--jobs,-j", args->jobs, "parallel runs (local backend)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  run->add_option("--backend", args->backend, "local (worker pool) or slurm (sbatch --array)")
      ->capture_default_str();
  run->add_flag("--resume", args->resume, "keep finished runs of an existing result folder");
  run->add_option("--scan-program", args->scan_program,
                  "program that runs one scan (default: this omtscan)");
  run->callback([args] {
    const int rc = run_sweep(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });

  auto dir = std::make_shared<std::string>();
  auto index = std::make_shared<int>(0);
  auto scan_program = std::make_shared<std::string>();
  auto* one =
      exp->add_subcommand("run-one", "run one array task of a prepared sweep (used by Slurm)");
  one->add_option("dir", *dir, "result folder with sweep.json")->required();
  one->add_option("--index", *index, "array task index")->required();
  one->add_option("--scan-program", *scan_program,
                  "program that runs one scan (default: this omtscan)");
  one->callback([dir, index, scan_program] {
    const SweepManifest m = read_manifest(*dir);
    const std::string key = slurm_task_key(*dir, *index);
    for (const auto& r : m.runs) {
      if (r.key != key) continue;
      RunnerOptions opts;
      opts.scan_program = *scan_program;
      const RunRecord done = execute_run(r, *dir, m, opts);
      fmt::print("{} {}: {}\n", key, to_string(done.state), done.reason);
      if (done.state != RunState::kOk) throw CLI::RuntimeError(3);
      return;
    }
    throw InputError({*dir + "/sweep.json"}, "no run with key " + key);
  });

  auto cdir = std::make_shared<std::string>();
  auto* collect = exp->add_subcommand("collect", "write DIR/summary.csv from the run files");
  collect->add_option("dir", *cdir, "result folder")->required()->check(CLI::ExistingDirectory);
  collect->callback([cdir] { fmt::print("{}\n", collect_results(*cdir).string()); });
}

}  // namespace omtscan::app
