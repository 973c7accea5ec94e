#include "solvers/smoothing/smoother.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "formulations/smoothing/path_clearance.hpp"
#include "formulations/smoothing/path_metrics.hpp"
#include "formulations/smoothing/smoothing_energy.hpp"
#include "solvers/fallback.hpp"
#include "solvers/smoothing/smoother_common.hpp"

namespace omtscan {

SmoothingResult Smoother::smooth(const SmoothingProblem& problem) const {
  const std::string chosen(name());
  if (auto bad = smoothing_detail::invalid_input(problem, chosen)) return std::move(*bad);

  const std::vector<Point2>& raw = problem.polyline;
  const SmoothingEnergy energy(problem);
  const double e0 = energy.value(raw);
  const ClearanceChecker checker(*problem.eta, problem.clearance, raw, problem.traversable.get());

  // Attempt k: the back-end proper of this smoother (k = 0) or of fallback k, checked and repaired.
  auto try_one = [&](std::size_t k) {
    const Smoother& s = k == 0 ? *this : *fallbacks_[k - 1];
    const std::string backend(s.name());
    solver_detail::ChainAttempt<SmoothingResult> a;
    SmoothingResult& r = a.result;
    try {
      r = s.solve(problem);
    } catch (const std::exception& e) {
      a.why = fmt::format("{}: threw: {}", backend, e.what());
    }
    if (a.why.empty()) {
      const bool finite = std::all_of(r.path.begin(), r.path.end(), [](Point2 p) {
        return std::isfinite(p.x) && std::isfinite(p.y);
      });
      if (!r.summary.usable()) {
        a.why = r.summary.brief();
      } else if (r.path.size() != raw.size()) {
        a.why = fmt::format("{}: returned {} samples instead of {}", backend, r.path.size(),
                            raw.size());
      } else if (!finite) {
        a.why = fmt::format("{}: returned a non-finite path", backend);
      }
    }
    if (a.why.empty()) {
      r.path[0] = raw[0];  // the start is fixed whatever the back-end did
      r.repaired_samples = enforce_clearance(checker, raw, r.path);
      r.energy_after = energy.value(r.path);
      if (r.energy_after > e0 + 1e-9 * (1.0 + std::abs(e0))) {
        a.why =
            fmt::format("{}: raised the energy from {:.6g} to {:.6g}", backend, e0, r.energy_after);
      }
    }
    if (!a.why.empty()) {
      a.stop = r.summary.status == SolveStatus::kInvalidInput;  // no fallback can do better
    } else {
      r.summary.backend = backend;
    }
    return a;
  };
  solver_detail::ChainOutcome<SmoothingResult> chain =
      solver_detail::run_fallback_chain<SmoothingResult>(fallbacks_.size() + 1, try_one);

  SmoothingResult out;
  if (chain.accepted) {
    out = std::move(chain.result);
    if (chain.taken > 0) solver_detail::record_fallback(out.summary, chosen, chain.notes);
  } else {
    // Nothing usable: the raw route (safe by definition) with the failure recorded.
    out.path = raw;
    out.energy_after = e0;
    out.summary = SolveSummary::failure(chosen, SolveStatus::kFailed, chain.notes);
  }
  out.energy_before = e0;
  out.min_clearance = min_clearance(*problem.eta, out.path);
  out.turn_in_place = yaw_ == YawInterpolation::kTurnInPlace;
  CameraOptions camera;
  camera.speed = problem.speed;
  camera.max_yaw_rate = problem.max_yaw_rate;
  camera.interpolation = yaw_;
  std::vector<CameraLook> looks;
  if (problem.unseen && problem.look_ahead > 0.0)
    looks = look_ahead_keys(out.path, problem.tasks, *problem.unseen, problem.look_ahead);
  out.trajectory =
      plan_camera_trajectory(out.path, problem.tasks, problem.start_yaw, camera, looks);
  return out;
}

}  // namespace omtscan
