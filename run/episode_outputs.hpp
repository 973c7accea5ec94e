// The files of one scan run (see episode.hpp) and the per-interval dumps for the figure scripts.
#pragma once

#include <filesystem>

#include "core/config.hpp"
#include "robots/sim/ground_truth.hpp"
#include "robots/sim/scene.hpp"
#include "scanner/loop/scan_loop.hpp"
#include "scanner/mapping/planning_maps.hpp"

namespace omtscan {

struct EpisodeOptions;
struct EpisodeReport;

struct EpisodeFiles {
  const ResolvedConfig& config;
  const EpisodeOptions& options;
  const Scene& scene;
  const sim::GroundTruthMap& gt_map;
  const EpisodeReport& report;
  const ScanMaps& maps;
};

/// paths.csv, map.bt, reconstruction.ply, paths.png, then run.json (last: its presence means the
/// run completed). Every file is written atomically.
void write_episode_files(const EpisodeFiles& f);

/// The name run.json is written under: run.interrupted.json for a run stopped by a signal.
const char* run_file_name(Termination t);

/// Before a run: makes `out` a writable folder (io/output_path.hpp) and removes an earlier run's
/// results from it (run.json, run.interrupted.json, paths, map, reconstruction, intervals/), so
/// that a new run, even one interrupted, never sits beside an older one's that looks complete.
/// Refuses (InputError) when one of those files is one of the run's `inputs` (a config, a scene
/// file). Returns how many it removed.
int prepare_episode_out(const std::filesystem::path& out,
                        const std::vector<std::filesystem::path>& inputs = {});

/// The top view of a run: the ground-truth plan, each robot's driven path in its colour, start
/// circles, end dots, task views as arrows (paper Figs. 17/18 style).
void draw_paths_png(const std::filesystem::path& path, const sim::GroundTruthMap& gt_map,
                    const EpisodeResult& r, const std::vector<Pose2>& starts,
                    const std::string& title);

/// Writes DIR/NNN/{tasks.csv, routes.csv, floor.csv, validness_*.csv, meta.json} for interval NNN:
/// the data behind the paper's Figs. 4, 5, 8 and 9.
class IntervalDumper {
 public:
  explicit IntervalDumper(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void dump(const IntervalRecord& record, const IntervalPlan& plan, const PlanningMaps& maps) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace omtscan
