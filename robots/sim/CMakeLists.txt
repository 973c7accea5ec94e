omtscan_library(robots_sim
  SOURCES
    depth_camera.cpp
    depth_noise.cpp
    ground_truth.cpp
    path_follower.cpp
    ray_caster.cpp
    sim_defaults.cpp
    sim_robot.cpp
    start_positions.cpp
    timed_path.cpp
  PUBLIC_DEPS omtscan::scanner
  PRIVATE_DEPS embree TBB::tbb)
