// `oracle`: the coverage oracle's task views (issue 19), chosen by the caller from the ground truth
// by greedy weighted set cover (run/oracle.hpp) and handed to the source when it is made. Each
// interval returns the views still worth it, re-scored on the robots' actual scan:
// - rescore: importance - by their importance (the uncertainty they would reduce) against the
//   threshold: after the one drive through all of them nothing is left, and the scan ends;
// - rescore: ground_truth - by the ground-truth surface they would add that the reconstruction does
//   not cover yet (what the completeness metric counts), kept above the threshold (m^2 of
//   surface, as importance is); the scan ends as soon as the target area is covered.
#include <fmt/format.h>

#include <memory>
#include <utility>

#include "core/error.hpp"
#include "core/near_points.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/tasks/importance.hpp"
#include "scanner/tasks/task_sources.hpp"
#include "scanner/tasks/view_search.hpp"

namespace omtscan {

namespace {

class OracleTaskSource final : public TaskSource {
 public:
  OracleTaskSource(const ParamSet& p, std::shared_ptr<const std::vector<TaskView>> views,
                   std::shared_ptr<const OracleTruth> truth)
      : views_(std::move(views)), truth_(std::move(truth)) {
    imp_.stride_px = static_cast<int>(p.get_int("importance_stride"));
    by_truth_ = p.get_string("rescore") == "ground_truth";
  }

  std::string name() const override { return "oracle"; }

  TaskSet extract(const PlanningMaps& maps, const TaskContext& context) override {
    if (!views_) {
      throw InvalidArgument(
          "oracle: created without its views (the run layer chooses them from the ground truth: "
          "make_oracle_task_source)");
    }
    TaskSet out;
    if (by_truth_) return by_ground_truth(maps, context.threshold);
    keep_views_worth_it(*views_, *maps.state, maps.options, context.threshold, imp_, out);
    const std::string msg =
        fmt::format("{} of the oracle's {} views left", out.tasks.size(), views_->size());
    out.summary = out.tasks.empty() ? SolveSummary::failure(name(), SolveStatus::kNoSolution, msg)
                                    : SolveSummary::success(name(), 1, msg);
    return out;
  }

 private:
  TaskSet by_ground_truth(const PlanningMaps& maps, double threshold) const {
    if (!truth_ || truth_->view_samples.size() != views_->size() ||
        truth_->areas.size() != truth_->samples.size()) {
      throw InvalidArgument(
          "oracle: rescore ground_truth needs the ground truth and one sample list per view "
          "(make_oracle_task_source)");
    }
    const std::vector<Vec3> reconstruction = maps.state->tsdf().surface_positions();
    const std::vector<char> covered =
        has_point_within(truth_->samples, reconstruction, truth_->inlier_distance);
    double covered_area = 0.0;
    for (std::size_t i = 0; i < covered.size(); ++i)
      if (covered[i]) covered_area += truth_->areas[i];
    TaskSet out;
    out.heads_examined = static_cast<int>(views_->size());
    if (covered_area < truth_->target_area) {
      for (std::size_t v = 0; v < views_->size(); ++v) {
        double gain = 0.0;
        for (std::uint32_t i : truth_->view_samples[v])
          if (!covered[i]) gain += truth_->areas[i];
        if (gain > threshold) {
          TaskView t = (*views_)[v];
          t.importance = gain;
          out.tasks.push_back(t);
        } else {
          ++out.dropped_low_importance;
        }
      }
    }
    const std::string msg =
        fmt::format("{} of the oracle's {} views left; {:.1f} of the target's {:.1f} m^2 covered",
                    out.tasks.size(), views_->size(), covered_area, truth_->target_area);
    out.summary = out.tasks.empty() ? SolveSummary::failure(name(), SolveStatus::kNoSolution, msg)
                                    : SolveSummary::success(name(), 1, msg);
    return out;
  }

  std::shared_ptr<const std::vector<TaskView>> views_;
  std::shared_ptr<const OracleTruth> truth_;
  ImportanceOptions imp_;
  bool by_truth_ = false;
};

}  // namespace

BackendInfo oracle_task_source_info() {
  using P = ParamSpec;
  std::vector<ParamSpec> params;
  params.push_back(importance_stride_param());
  params.push_back(P::real("target_pct", 80.0, 0.0, 100.0,
                           "cover this share of the scannable ground-truth surface, %"));
  params.push_back(P::real("spacing", 0.4, 0.05, 5.0, "candidate view positions' spacing, m"));
  params.push_back(P::integer("yaws", 12, 1, 360, "candidate camera yaws per position"));
  params.push_back(P::real("max_angle_deg", 60.0, 1.0, 90.0,
                           "a surface sample counts as scanned up to this incidence angle, deg"));
  params.push_back(P::real("min_gain", 0.05, 0.0, 1e6,
                           "stop adding views that cover less new surface than this, m^2"));
  params.push_back(P::text("cover_by", "valid_scans", {"valid_scans", "metric"},
                           "choose views by what they validly scan first (range, angle), or "
                           "straight by what the completeness metric counts"));
  params.push_back(P::text("rescore", "importance", {"importance", "ground_truth"},
                           "each interval, keep the views whose importance is above the "
                           "threshold (importance), or those that would add uncovered "
                           "ground-truth surface, stopping at the target (ground_truth)"));
  return {"oracle",
          "the coverage oracle: views chosen from the ground truth by greedy set cover, driven "
          "once (the energy reference)",
          std::move(params)};
}

std::unique_ptr<TaskSource> make_oracle_task_source(
    const ParamSet& params, std::shared_ptr<const std::vector<TaskView>> views,
    std::shared_ptr<const OracleTruth> truth) {
  return std::make_unique<OracleTaskSource>(params, std::move(views), std::move(truth));
}

}  // namespace omtscan
