omtscan_test(test_smoothing
  SOURCES
    test_backend_defaults.cpp
    test_camera_trajectory.cpp
    test_path_clearance.cpp
    test_smoother_contract.cpp
    test_smoothing_energy.cpp
    test_smoothing_problem.cpp
  DEPS omtscan::solvers)
