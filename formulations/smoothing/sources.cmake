list(APPEND OMTSCAN_FORMULATIONS_SOURCES
  smoothing/camera_trajectory.cpp
  smoothing/path_clearance.cpp
  smoothing/path_metrics.cpp
  smoothing/smoothing_energy.cpp
  smoothing/smoothing_problem.cpp
  smoothing/smoothing_scenes.cpp)
