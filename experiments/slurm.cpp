#include "experiments/slurm.hpp"

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

#include "core/error.hpp"
#include "core/log.hpp"
#include "experiments/subprocess.hpp"
#include "io/atomic_file.hpp"

namespace omtscan {
namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a command and returns its stdout; exit status in *rc.
std::string capture(const std::string& cmd, int* rc) {
  std::array<char, 4096> buf{};
  std::string out;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) throw Error("cannot run: " + cmd);
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) out += buf.data();
  *rc = ::pclose(p);
  return out;
}

}  // namespace

SlurmRun write_slurm_array(const SweepManifest& manifest, const SlurmOptions& slurm,
                           const fs::path& out_dir, const fs::path& omtscan_program,
                           const fs::path& scan_program, bool resume) {
  const fs::path dir = fs::absolute(out_dir);
  std::string keys;
  int n = 0;
  for (const auto& r : manifest.runs) {
    if (resume && read_run_state(dir, r.key) == RunState::kOk) continue;
    keys += r.key + "\n";
    ++n;
  }
  write_file_atomic(dir / "slurm" / "pending.txt", keys);
  SlurmRun run;
  run.script = dir / "slurm" / "array.sbatch";
  std::string s = "#!/bin/bash\n";
  s += fmt::format("#SBATCH --job-name=omtscan-{}\n", manifest.sweep);
  if (n > 0)
    s += fmt::format("#SBATCH --array=0-{}{}\n", n - 1,
                     slurm.max_parallel > 0 ? fmt::format("%{}", slurm.max_parallel) : "");
  s += fmt::format("#SBATCH --cpus-per-task={}\n", slurm.cpus_per_task);
  s += fmt::format("#SBATCH --mem={}\n", slurm.mem);
  s += fmt::format("#SBATCH --time={}\n", slurm.time);
  s += fmt::format("#SBATCH --output={}/slurm/task_%a.out\n", dir.string());
  if (!slurm.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", slurm.partition);
  for (const auto& e : slurm.extra) s += "#SBATCH " + e + "\n";
  s += "set -eu\n";
  s += fmt::format("exec {} experiment run-one {} --index \"$SLURM_ARRAY_TASK_ID\"{}\n",
                   shell_quote(fs::absolute(omtscan_program).string()), shell_quote(dir.string()),
                   scan_program.empty()
                       ? ""
                       : " --scan-program " + shell_quote(fs::absolute(scan_program).string()));
  write_file_atomic(run.script, s);
  fs::permissions(run.script,
                  fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  return run;
}

std::string slurm_task_key(const fs::path& out_dir, int index) {
  const fs::path p = out_dir / "slurm" / "pending.txt";
  std::ifstream in(p);
  if (!in) throw InputError({p.string()}, "cannot open");
  std::string line;
  for (int i = 0; std::getline(in, line); ++i) {
    if (i == index) return line;
  }
  throw InputError({p.string()}, fmt::format("no array task {}", index));
}

SweepSummary run_slurm(SweepManifest& manifest, const SlurmOptions& slurm, const fs::path& out_dir,
                       const RunnerOptions& options, double poll_s) {
  const auto t0 = std::chrono::steady_clock::now();
  SlurmRun run = write_slurm_array(manifest, slurm, out_dir, self_executable(),
                                   options.scan_program, options.resume);
  SweepSummary sum;
  sum.total = static_cast<int>(manifest.runs.size());
  std::ifstream pending(fs::absolute(out_dir) / "slurm" / "pending.txt");
  int n = 0;
  for (std::string l; std::getline(pending, l);) ++n;
  if (n > 0) {
    int rc = 0;
    const std::string out = capture("sbatch --parsable " + shell_quote(run.script.string()), &rc);
    if (rc != 0) throw Error("sbatch failed: " + out);
    run.job_id = out.substr(0, out.find_first_of(";\n"));
    log::info("submitted Slurm array job {} ({} tasks)", run.job_id, n);
    while (true) {
      const std::string q = capture("squeue -h -j " + run.job_id + " -o %i", &rc);
      if (rc != 0 || q.find_first_not_of(" \n") == std::string::npos) break;
      std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
    }
  }
  for (auto& r : manifest.runs) {
    r.state = read_run_state(out_dir, r.key, &r.reason);
    if (r.state == RunState::kPending) {
      r.state = RunState::kFailed;
      r.reason = "the Slurm task left no status (see slurm/task_*.out)";
    }
    (r.state == RunState::kOk ? sum.ok : sum.failed)++;
  }
  sum.skipped = sum.total - n;
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace omtscan
