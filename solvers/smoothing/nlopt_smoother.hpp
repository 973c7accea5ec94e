// `nlopt`: NLopt on the same energy. Default L-BFGS on the unconstrained energy (clearance then by
// the safety pass); MMA or SLSQP add the clearance constraints eta(p_i) >= clearance + margin.
#pragma once

#include "solvers/smoothing/smoother.hpp"

namespace omtscan {

enum class NloptAlgorithm { kLbfgs, kMma, kSlsqp };

struct NloptSmootherOptions {
  NloptAlgorithm algorithm = NloptAlgorithm::kLbfgs;
  int max_evaluations = 3000;
  double tolerance = 1e-8;  // relative change of the energy (ftol_rel)
  int memory = 10;          // L-BFGS / MMA-SLSQP vector storage
};

class NloptSmoother final : public Smoother {
 public:
  explicit NloptSmoother(NloptSmootherOptions options = {}) : options_(options) {}
  std::string_view name() const override { return "nlopt"; }

 protected:
  SmoothingResult solve(const SmoothingProblem& problem) const override;

 private:
  NloptSmootherOptions options_;
};

}  // namespace omtscan
