omtscan_test(test_sensing
  SOURCES
    test_depth_camera.cpp
    test_depth_noise.cpp
    test_ground_truth.cpp
    test_path_follower.cpp
    test_sim_robot.cpp
    test_start_positions.cpp
  DEPS omtscan::robots_sim)
