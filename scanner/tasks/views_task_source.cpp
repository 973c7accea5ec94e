// `views`: frontier and poorly scanned voxels seed the priority-queue extraction of kappa * R task
// views (DESIGN section 5).
#include <fmt/format.h>

#include <algorithm>

#include "scanner/tasks/task_sources.hpp"
#include "scanner/tasks/view_search.hpp"

namespace omtscan {

namespace {

class ViewsTaskSource final : public TaskSource {
 public:
  explicit ViewsTaskSource(const ParamSet& p)
      : kappa_(static_cast<int>(p.get_int("kappa"))),
        poor_weight_(p.get_double("poor_weight")),
        z_min_(p.get_double("z_min")),
        z_max_(p.get_double("z_max")) {
    read_view_search_params(p, opts_);
    opts_.max_heads = static_cast<std::size_t>(p.get_int("max_heads"));
    opts_.occlusion_aware = p.get_bool("occlusion_aware");
    opts_.importance.stride_px = static_cast<int>(p.get_int("importance_stride"));
    opts_.importance.count_z_min = z_min_;
    opts_.importance.count_z_max = z_max_;
  }

  std::string name() const override { return "views"; }

  TaskSet extract(const PlanningMaps& maps, const TaskContext& context) override {
    TaskSet out;
    ViewSearchOptions o = opts_;
    o.max_views =
        static_cast<std::size_t>(kappa_) * std::max<std::size_t>(1, context.robots.size());
    o.threshold = context.threshold;
    const Grid2D<std::uint8_t> reach = reachable_cells(maps.floor, context.robots);
    std::vector<SeedVoxel> seeds = uncertain_seeds(*maps.state, z_min_, z_max_, poor_weight_);
    const std::size_t n_seeds = seeds.size();
    ViewSearchResult r = search_views(maps, std::move(seeds), *maps.state,
                                      context.robots.empty() ? nullptr : &reach, o);
    out.tasks = std::move(r.views);
    out.heads_examined = r.heads;
    out.dropped_low_importance = r.dropped;
    out.unreachable = r.no_view;
    const std::string msg =
        fmt::format("{} views from {} seeds ({} heads, {} without a view, {} below {} m^2)",
                    out.tasks.size(), n_seeds, r.heads, r.no_view, r.dropped, context.threshold);
    out.summary = out.tasks.empty() ? SolveSummary::failure(name(), SolveStatus::kNoSolution, msg)
                                    : SolveSummary::success(name(), r.heads, msg);
    return out;
  }

 private:
  int kappa_;
  double poor_weight_, z_min_, z_max_;
  ViewSearchOptions opts_;
};

}  // namespace

BackendInfo views_task_source_info() {
  using P = ParamSpec;
  std::vector<ParamSpec> params{
      P::integer("kappa", 6, 1, 1000, "task views per robot and interval (K = kappa * R)"),
      P::real("poor_weight", 3.0, 0.0, 1e6,
              "surface voxels seen by fewer frames than this are poorly scanned")};
  for (ParamSpec& v : view_search_params()) params.push_back(std::move(v));
  params.push_back(P::integer("max_heads", 4000, 0, 1000000000,
                              "queue heads examined per extraction at most (0 = no cap)"));
  params.push_back(P::boolean("occlusion_aware", true,
                              "frustum removal only removes voxels the view actually sees"));
  params.push_back(importance_stride_param());
  params.push_back(P::real("z_min", 0.1, 0.0, 10.0,
                           "lowest voxel centre that seeds views and counts for importance, m"));
  params.push_back(P::real("z_max", 1.5, 0.0, 10.0,
                           "highest voxel centre that seeds views and counts for importance, m"));
  return {
      "views",
      "task views by priority-queue extraction over frontier and poorly scanned voxels (the paper)",
      std::move(params)};
}

std::unique_ptr<TaskSource> make_views_task_source(const ParamSet& params) {
  return std::make_unique<ViewsTaskSource>(params);
}

}  // namespace omtscan
