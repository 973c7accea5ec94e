// `nearest`: always go to the closest remaining task (the NoTSP ablation). A fixed end is kept for
// last; a closed tour returns to the start from wherever the walk ends.
#pragma once

#include <memory>

#include "core/param.hpp"
#include "solvers/routing/sequencer.hpp"

namespace omtscan {

BackendInfo nearest_backend_info();
std::unique_ptr<Sequencer> make_nearest_sequencer(const ParamSet& params);

}  // namespace omtscan
