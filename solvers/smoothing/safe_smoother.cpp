#include "solvers/smoothing/safe_smoother.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include "core/error.hpp"
#include "formulations/smoothing/path_clearance.hpp"
#include "formulations/smoothing/path_metrics.hpp"
#include "formulations/smoothing/smoothing_energy.hpp"
#include "solvers/smoothing/smoother_common.hpp"

namespace omtscan {

SafeSmoother::SafeSmoother(std::vector<NamedSmoother> chain, YawInterpolation yaw)
    : chain_(std::move(chain)), yaw_(yaw) {
  if (chain_.empty()) throw InvalidArgument("SafeSmoother: the chain of back-ends is empty");
  for (const NamedSmoother& s : chain_) {
    if (!s.smoother) throw InvalidArgument("SafeSmoother: back-end '" + s.name + "' is null");
  }
}

SmoothingResult SafeSmoother::smooth(const SmoothingProblem& problem) const {
  const std::string& chosen = chain_.front().name;
  if (auto bad = smoothing_detail::invalid_input(problem, chosen)) return std::move(*bad);

  const std::vector<Point2>& raw = problem.polyline;
  const SmoothingEnergy energy(problem);
  const double e0 = energy.value(raw);
  const ClearanceChecker checker(*problem.eta, problem.clearance, raw, problem.traversable.get());

  SmoothingResult out;
  bool found = false;
  std::string notes;  // why earlier back-ends were passed over
  for (std::size_t k = 0; k < chain_.size() && !found; ++k) {
    const std::string& name = chain_[k].name;
    SmoothingResult r;
    std::string why;
    try {
      r = chain_[k].smoother->smooth(problem);
    } catch (const std::exception& e) {
      why = fmt::format("{}: threw: {}", name, e.what());
    }
    if (why.empty()) {
      const bool finite = std::all_of(r.path.begin(), r.path.end(), [](Point2 p) {
        return std::isfinite(p.x) && std::isfinite(p.y);
      });
      if (!r.summary.usable()) {
        why = r.summary.brief();
      } else if (r.path.size() != raw.size()) {
        why = fmt::format("{}: returned {} samples instead of {}", name, r.path.size(), raw.size());
      } else if (!finite) {
        why = fmt::format("{}: returned a non-finite path", name);
      }
    }
    if (why.empty()) {
      r.path[0] = raw[0];  // the start is fixed whatever the back-end did
      r.repaired_samples = enforce_clearance(checker, raw, r.path);
      r.energy_after = energy.value(r.path);
      if (r.energy_after > e0 + 1e-9 * (1.0 + std::abs(e0))) {
        why = fmt::format("{}: raised the energy from {:.6g} to {:.6g}", name, e0, r.energy_after);
      }
    }
    if (!why.empty()) {
      notes += (notes.empty() ? "" : "; ") + why;
      if (r.summary.status == SolveStatus::kInvalidInput) break;  // no fallback can do better
      continue;
    }
    out = std::move(r);
    out.summary.backend = name;
    if (k > 0) {
      out.summary.fallback_from = chosen;
      out.summary.message = "fallback after " + notes +
                            (out.summary.message.empty() ? "" : "; " + out.summary.message);
    }
    found = true;
  }
  if (!found) {
    // Nothing usable: the raw route (safe by definition) with the failure recorded.
    out = SmoothingResult{};
    out.path = raw;
    out.energy_after = e0;
    out.summary = SolveSummary::failure(chosen, SolveStatus::kFailed, notes);
  }
  out.energy_before = e0;
  out.min_clearance = min_clearance(*problem.eta, out.path);
  out.turn_in_place = yaw_ == YawInterpolation::kTurnInPlace;
  CameraOptions camera;
  camera.speed = problem.speed;
  camera.max_yaw_rate = problem.max_yaw_rate;
  camera.interpolation = yaw_;
  out.trajectory = plan_camera_trajectory(out.path, problem.tasks, problem.start_yaw, camera);
  return out;
}

}  // namespace omtscan
