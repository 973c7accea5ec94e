// The decorator every registered smoother goes through. It runs a chain of back-ends (the chosen
// one first, then its fallbacks, e.g. ipopt -> cholmod -> none) and takes the first whose result
// is usable, finite and not worse than the raw route; pulls back any sample whose path would enter
// a cell closer than the clearance to an obstacle (enforce_clearance), so whatever the back-end
// the returned path is safe; records the fallback in the summary; and plans the camera trajectory.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "formulations/smoothing/camera_trajectory.hpp"
#include "solvers/smoothing/smoother.hpp"

namespace omtscan {

struct NamedSmoother {
  std::string name;
  std::unique_ptr<Smoother> smoother;
};

class SafeSmoother final : public Smoother {
 public:
  /// chain[0] is the chosen back-end; the others are tried in order when it fails.
  SafeSmoother(std::vector<NamedSmoother> chain, YawInterpolation yaw);
  SmoothingResult smooth(const SmoothingProblem& problem) const override;

 private:
  std::vector<NamedSmoother> chain_;
  YawInterpolation yaw_;
};

}  // namespace omtscan
