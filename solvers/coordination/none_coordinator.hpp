// The `none` coordinator (today's behaviour, for ablation): every robot follows its smoothed
// trajectory as planned; conflicts are counted and left to the reactive safety layer.
#pragma once

#include "solvers/coordination/coordinator.hpp"

namespace omtscan {

class NoneCoordinator final : public Coordinator {
 public:
  std::string_view name() const override { return "none"; }

 protected:
  CoordinationResult solve(const CoordinationProblem& problem) const override;
};

}  // namespace omtscan
