// The task-source back-ends and their declared parameters. Registered in register_task_sources.cpp.
#pragma once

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

/// `oracle`: the coverage oracle's views (issue 19), chosen by the caller from the ground truth
/// (run/oracle.hpp); without them (as the registry creates it) extract() throws InvalidArgument.
BackendInfo oracle_task_source_info();
std::unique_ptr<TaskSource> make_oracle_task_source(
    const ParamSet& params, std::shared_ptr<const std::vector<TaskView>> views = nullptr);

}  // namespace omtscan
