// The schema of a run configuration: fixed sections (run, robots, sensor, range_sensor, maps, loop,
// faults, path) with their DESIGN defaults, one family section per solver family whose keys are
// the chosen back-end's declared parameters, and the rules between values.
#pragma once

#include <vector>

#include "core/config.hpp"

namespace omtscan {

/// The full schema, built from the registries. Cheap; build it where needed.
ConfigSchema run_config_schema();

/// Every registry's family description, for `omtscan list`.
std::vector<FamilyInfo> all_families();

}  // namespace omtscan
