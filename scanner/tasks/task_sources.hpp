// The task-source back-ends and their declared parameters. Registered in register_task_sources.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/param.hpp"
#include "scanner/tasks/task_source.hpp"

namespace omtscan {

/// `views`: the paper's task views (priority-queue extraction of kappa * R views).
BackendInfo views_task_source_info();
std::unique_ptr<TaskSource> make_views_task_source(const ParamSet& params);

/// `frontier_points`: frontier cells clustered into goal points (NoTV, SEG, AmTSP).
BackendInfo frontier_points_task_source_info();
std::unique_ptr<TaskSource> make_frontier_points_task_source(const ParamSet& params);

/// `known_scene`: views covering every surface of a complete reference map (UB). `reference`
/// holds the maps of the complete scene, built by the caller from the ground truth; without it
/// (as the registry creates it) extract() throws InvalidArgument.
BackendInfo known_scene_task_source_info();
std::unique_ptr<TaskSource> make_known_scene_task_source(
    const ParamSet& params, std::shared_ptr<const PlanningMaps> reference = nullptr);

/// What the oracle knows of the ground truth, for `rescore: ground_truth`: the scannable surface
/// samples, how much of their area is the target, and per oracle view the samples its frame
/// covers as the completeness metric counts them (run/oracle.hpp, OracleCover::view_samples).
struct OracleTruth {
  std::vector<Vec3> samples;
  std::vector<double> areas;  // m^2, per sample
  double target_area = 0.0;   // m^2: the scan stops once this much is covered
  double inlier_distance = 0.15;
  std::vector<std::vector<std::uint32_t>> view_samples;  // per view of the oracle's list
};

/// `oracle`: the coverage oracle's views (issue 19), chosen by the caller from the ground truth
/// (run/oracle.hpp); without them (as the registry creates it) extract() throws InvalidArgument,
/// as it does with `rescore: ground_truth` and no `truth` (or one that does not match the views).
BackendInfo oracle_task_source_info();
std::unique_ptr<TaskSource> make_oracle_task_source(
    const ParamSet& params, std::shared_ptr<const std::vector<TaskView>> views = nullptr,
    std::shared_ptr<const OracleTruth> truth = nullptr);

}  // namespace omtscan
