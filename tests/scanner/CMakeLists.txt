omtscan_test(test_scanner
  SOURCES
    test_depth_edge_filter.cpp
    test_floor_maps.cpp
    test_occupancy_tsdf.cpp
    test_task_sources.cpp
    test_validness.cpp
  DEPS omtscan::scanner omtscan::robots_sim octomap::octomap)
