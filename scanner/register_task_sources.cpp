// Every task-source back-end is registered here, explicitly, in one place.
#include "scanner/registries.hpp"

namespace omtscan {

const Registry<TaskSource>& task_source_registry() {
  static const Registry<TaskSource> registry = [] {
    Registry<TaskSource> r("task source", "what to scan next: task views, frontier points, known scene");
    return r;
  }();
  return registry;
}

}  // namespace omtscan
