// Every task-source back-end is registered here, explicitly, in one place.
#include "scanner/tasks/registries.hpp"
#include "scanner/tasks/task_sources.hpp"

namespace omtscan {

const Registry<TaskSource>& task_source_registry() {
  static const Registry<TaskSource> registry = [] {
    Registry<TaskSource> r(
        "task source",
        "what to scan next: task views, frontier points, known scene, coverage oracle");
    r.add(views_task_source_info(), make_views_task_source);
    r.add(frontier_points_task_source_info(), make_frontier_points_task_source);
    r.add(known_scene_task_source_info(),
          [](const ParamSet& p) { return make_known_scene_task_source(p); });
    r.add(oracle_task_source_info(), [](const ParamSet& p) { return make_oracle_task_source(p); });
    return r;
  }();
  return registry;
}

}  // namespace omtscan
