// `known_scene` (the UB method): task views extracted once from a complete reference map of the
// scene, built by the caller from the ground truth, with every occupied voxel as a seed so that
// all surfaces are covered. Each interval returns the cached views whose importance, measured on
// the robots' actual scan, is still above the threshold.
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

class KnownSceneTaskSource final : public TaskSource {
 public:
  KnownSceneTaskSource(const ParamSet& p, std::shared_ptr<const PlanningMaps> reference)
      : reference_(std::move(reference)),
        z_min_(p.get_double("z_min")),
        z_max_(p.get_double("z_max")),
        max_views_(static_cast<std::size_t>(p.get_int("max_views"))) {
    read_view_search_params(p, opts_);
    opts_.max_heads = 0;
    opts_.occlusion_aware = true;
    opts_.score = false;
    imp_.stride_px = static_cast<int>(p.get_int("importance_stride"));
    imp_.count_z_min = z_min_;
    imp_.count_z_max = z_max_;
  }

  std::string name() const override { return "known_scene"; }

  TaskSet extract(const PlanningMaps& maps, const TaskContext& context) override {
    if (!reference_ || !reference_->state || !reference_->validness) {
      throw InvalidArgument(
          "known_scene: created without the maps of the complete scene (give them to "
          "make_known_scene_task_source)");
    }
    const PlanningMaps& ref = *reference_;
    if (ref.state != cached_for_) {
      ViewSearchOptions o = opts_;
      o.max_views = max_views_;
      const Grid2D<std::uint8_t> reach = reachable_cells(ref.floor, context.robots);
      ViewSearchResult r = search_views(ref, surface_seeds(*ref.state, z_min_, z_max_), *ref.state,
                                        context.robots.empty() ? nullptr : &reach, o);
      cached_ = std::move(r.views);
      seeds_without_view_ = r.no_view;
      cached_for_ = ref.state;
    }
    TaskSet out;
    keep_views_worth_it(cached_, *maps.state, maps.options, context.threshold, imp_, out);
    out.unreachable = seeds_without_view_;
    const std::string msg =
        fmt::format("{} of {} known-scene views left ({} surface seeds had no view)",
                    out.tasks.size(), cached_.size(), seeds_without_view_);
    out.summary = out.tasks.empty() ? SolveSummary::failure(name(), SolveStatus::kNoSolution, msg)
                                    : SolveSummary::success(name(), 1, msg);
    return out;
  }

 private:
  std::shared_ptr<const PlanningMaps> reference_;
  double z_min_, z_max_;
  std::size_t max_views_;
  ViewSearchOptions opts_;
  ImportanceOptions imp_;
  const ScanState* cached_for_ = nullptr;
  std::vector<TaskView> cached_;
  int seeds_without_view_ = 0;
};

}  // namespace

BackendInfo known_scene_task_source_info() {
  using P = ParamSpec;
  std::vector<ParamSpec> params = view_search_params();
  params.push_back(P::integer("max_views", 0, 0, 1000000,
                              "stop after this many views (0 = until every surface is covered)"));
  params.push_back(importance_stride_param());
  params.push_back(P::real("z_min", 0.1, 0.0, 10.0, "lowest surface voxel centre to cover, m"));
  params.push_back(P::real("z_max", 1.5, 0.0, 10.0, "highest surface voxel centre to cover, m"));
  return {"known_scene",
          "views covering every surface of the ground-truth map, extracted once (UB)",
          std::move(params)};
}

std::unique_ptr<TaskSource> make_known_scene_task_source(
    const ParamSet& params, std::shared_ptr<const PlanningMaps> reference) {
  return std::make_unique<KnownSceneTaskSource>(params, std::move(reference));
}

}  // namespace omtscan
