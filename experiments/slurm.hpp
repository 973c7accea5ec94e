// The Slurm back-end of the runner: one `sbatch --array` job, one array task per pending run; each
// task runs `omtscan experiment run-one DIR --index I`, which executes exactly as a local worker
// does and writes the same files. The submitting process waits for the array to leave the queue.
#pragma once

#include <filesystem>
#include <string>

#include "experiments/runner.hpp"

namespace omtscan {

struct SlurmRun {
  std::filesystem::path script;  // DIR/slurm/array.sbatch
  std::string job_id;
};

/// Writes DIR/slurm/pending.txt (keys of the runs to do) and the sbatch script. No submission.
/// Array tasks call `omtscan_program experiment run-one`; a non-empty scan_program is passed on.
SlurmRun write_slurm_array(const SweepManifest& manifest, const SlurmOptions& slurm,
                           const std::filesystem::path& out_dir,
                           const std::filesystem::path& omtscan_program,
                           const std::filesystem::path& scan_program, bool resume);

/// Submits with sbatch, waits until squeue no longer lists the job, then reads the run states.
/// Throws Error when sbatch fails. `poll_s` is the squeue interval.
SweepSummary run_slurm(SweepManifest& manifest, const SlurmOptions& slurm,
                       const std::filesystem::path& out_dir, const RunnerOptions& options,
                       double poll_s = 2.0);

/// The key of array task `index` (a line of DIR/slurm/pending.txt). Throws InputError.
std::string slurm_task_key(const std::filesystem::path& out_dir, int index);

}  // namespace omtscan
