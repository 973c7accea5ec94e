#include "core/solve_status.hpp"

#include <fmt/format.h>

namespace omtscan {

std::string_view to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::kSuccess:
      return "success";
    case SolveStatus::kApproximate:
      return "approximate";
    case SolveStatus::kNoSolution:
      return "no_solution";
    case SolveStatus::kFailed:
      return "failed";
    case SolveStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

std::string SolveSummary::brief() const {
  std::string s = fmt::format("{}: {} ({} it, {:.3f} ms)", backend.empty() ? "?" : backend,
                              to_string(status), iterations, time_s * 1e3);
  if (!fallback_from.empty()) s += fmt::format(" [fallback from {}]", fallback_from);
  if (!message.empty()) s += " " + message;
  return s;
}

SolveSummary SolveSummary::success(std::string backend, int iterations, std::string message) {
  SolveSummary s;
  s.status = SolveStatus::kSuccess;
  s.backend = std::move(backend);
  s.iterations = iterations;
  s.message = std::move(message);
  return s;
}

SolveSummary SolveSummary::failure(std::string backend, SolveStatus status, std::string message) {
  SolveSummary s;
  s.status = status;
  s.backend = std::move(backend);
  s.message = std::move(message);
  return s;
}

}  // namespace omtscan
