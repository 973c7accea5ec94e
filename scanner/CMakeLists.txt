omtscan_library(scanner
  SOURCES
    camera_model.cpp
    depth_edge_filter.cpp
    frontier_task_source.cpp
    importance.cpp
    known_scene_task_source.cpp
    map_options.cpp
    occupancy_map.cpp
    planning_maps.cpp
    planner.cpp
    register_task_sources.cpp
    run_config.cpp
    scan_loop.cpp
    scan_state.cpp
    termination.cpp
    traversability.cpp
    tsdf.cpp
    uncertainty_map.cpp
    validness_map.cpp
    view_search.cpp
    views_task_source.cpp
  PUBLIC_DEPS omtscan::solvers
  PRIVATE_DEPS octomap::octomap TBB::tbb)
