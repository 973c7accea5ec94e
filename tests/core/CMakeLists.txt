omtscan_test(test_core
  SOURCES
    test_config.cpp
    test_geometry.cpp
    test_grid2d.cpp
    test_near_points.cpp
    test_param_registry.cpp
    test_rng.cpp
  DEPS omtscan::core)
omtscan_test(test_run_config
  SOURCES
    test_run_config.cpp
  DEPS omtscan::scanner)
