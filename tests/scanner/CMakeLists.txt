omtscan_test(test_scanner
  SOURCES
    test_depth_edge_filter.cpp
    test_floor_maps.cpp
    test_occupancy_tsdf.cpp
    test_task_sources.cpp
    test_validness.cpp
  DEPS omtscan::scanner omtscan::robots_sim octomap::octomap)
# The loop and the planner on their own: a scripted team, stub planners and stub back-ends.
omtscan_test(test_loop
  SOURCES
    test_planner.cpp
    test_safety_layer.cpp
    test_scan_loop.cpp
    test_waste_accounting.cpp
  DEPS omtscan::scanner)
