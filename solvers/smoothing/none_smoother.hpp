// `none`: the NoPO ablation. The raw route unchanged (registered with the camera turning in place
// at each task).
#pragma once

#include "solvers/smoothing/smoother.hpp"

namespace omtscan {

class NoneSmoother final : public Smoother {
 public:
  std::string_view name() const override { return "none"; }

 protected:
  SmoothingResult solve(const SmoothingProblem& problem) const override;
};

}  // namespace omtscan
