omtscan_test(test_grid_fields
  SOURCES
    test_distance_field.cpp
    test_geodesic.cpp
  DEPS omtscan::formulations)
omtscan_test(test_set_cover
  SOURCES
    test_set_cover.cpp
  DEPS omtscan::formulations)
