// The result vocabulary shared by every solver family (cf. OMPL PlannerStatus, Ceres Summary).
#pragma once

#include <string>
#include <string_view>

namespace omtscan {

enum class SolveStatus {
  kSuccess,       // converged / optimal within the back-end's own criteria
  kApproximate,   // usable, but stopped on an iteration cap or stall before converging
  kNoSolution,    // ordinary outcome: nothing feasible (e.g. no reachable task)
  kFailed,        // the back-end broke down (numerical failure, library error)
  kInvalidInput,  // the problem failed validation
};

std::string_view to_string(SolveStatus s);

/// A result that may be used: converged, or stopped early with a usable point.
inline bool usable(SolveStatus s) {
  return s == SolveStatus::kSuccess || s == SolveStatus::kApproximate;
}

struct SolveSummary {
  SolveStatus status = SolveStatus::kFailed;
  std::string message;
  std::string backend;  // which back-end produced the result (after any fallback)
  int iterations = 0;
  double time_s = 0.0;        // filled by the caller that timed the call; solvers own no clock
  std::string fallback_from;  // non-empty when a simpler back-end took over from this one

  bool usable() const { return omtscan::usable(status); }
  /// One line: "backend: status (iterations, time) message".
  std::string brief() const;

  static SolveSummary success(std::string backend, int iterations = 0, std::string message = {});
  static SolveSummary failure(std::string backend, SolveStatus status, std::string message);
};

}  // namespace omtscan
