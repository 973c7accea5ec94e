// Registries owned by the scanner (task sources). Solver families live in solvers/registries.hpp.
#pragma once

#include "core/registry.hpp"
#include "scanner/tasks/task_source.hpp"

namespace omtscan {

const Registry<TaskSource>& task_source_registry();

}  // namespace omtscan
