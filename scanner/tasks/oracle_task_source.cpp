// `oracle`: the coverage oracle's task views (issue 19), chosen by the caller from the ground truth
// by greedy weighted set cover (run/oracle.hpp) and handed to the source when it is made. Each
// interval returns the views whose importance, measured on the robots' actual scan, is still
// above the threshold: after the one drive through all of them nothing is left, and the scan ends.
#include <fmt/format.h>

#include <memory>
#include <utility>

#include "core/error.hpp"
#include "scanner/mapping/planning_maps.hpp"
#include "scanner/tasks/importance.hpp"
#include "scanner/tasks/task_sources.hpp"
#include "scanner/tasks/view_search.hpp"

namespace omtscan {

namespace {

class OracleTaskSource final : public TaskSource {
 public:
  OracleTaskSource(const ParamSet& p, std::shared_ptr<const std::vector<TaskView>> views)
      : views_(std::move(views)) {
    imp_.stride_px = static_cast<int>(p.get_int("importance_stride"));
  }

  std::string name() const override { return "oracle"; }

  TaskSet extract(const PlanningMaps& maps, const TaskContext& context) override {
    if (!views_) {
      throw InvalidArgument(
          "oracle: created without its views (the run layer chooses them from the ground truth: "
          "make_oracle_task_source)");
    }
    TaskSet out;
    keep_views_worth_it(*views_, *maps.state, maps.options, context.threshold, imp_, out);
    const std::string msg =
        fmt::format("{} of the oracle's {} views left", out.tasks.size(), views_->size());
    out.summary = out.tasks.empty() ? SolveSummary::failure(name(), SolveStatus::kNoSolution, msg)
                                    : SolveSummary::success(name(), 1, msg);
    return out;
  }

 private:
  std::shared_ptr<const std::vector<TaskView>> views_;
  ImportanceOptions imp_;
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
  return {"oracle",
          "the coverage oracle: views chosen from the ground truth by greedy set cover, driven "
          "once (the energy reference)",
          std::move(params)};
}

std::unique_ptr<TaskSource> make_oracle_task_source(
    const ParamSet& params, std::shared_ptr<const std::vector<TaskView>> views) {
  return std::make_unique<OracleTaskSource>(params, std::move(views));
}

}  // namespace omtscan
