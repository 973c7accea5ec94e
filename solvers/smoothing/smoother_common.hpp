// Helpers shared by the smoother back-ends: the free variables (samples 1 .. N-1 as x0 y0 x1 y1
// ...), validation into a result, and clearance projection.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "formulations/smoothing/smoothing_problem.hpp"
#include "solvers/smoothing/smoother.hpp"

namespace omtscan::smoothing_detail {

/// Samples 1 .. N-1 flattened; p_0 is fixed.
std::vector<double> to_variables(std::span<const Point2> path);
/// Writes the variables back into path (path[0] untouched).
void from_variables(std::span<const double> x, std::vector<Point2>& path);

/// Empty when the problem is valid, else a result with SolveStatus::kInvalidInput and the message.
std::optional<SmoothingResult> invalid_input(const SmoothingProblem& problem,
                                             const std::string& backend);

/// Moves each sample i >= 1 with eta(p_i) < bound[i] uphill along grad eta (a few Newton steps on
/// the bilinear field, each at most half a cell). Returns whether any sample moved. With eta_out,
/// also stores eta of every final sample (floored at problem.eta_floor; [0] included).
bool project_clearance(const SmoothingProblem& problem, std::span<const double> bound,
                       std::vector<Point2>& path, std::vector<double>* eta_out = nullptr);

}  // namespace omtscan::smoothing_detail
