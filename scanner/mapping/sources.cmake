list(APPEND OMTSCAN_SCANNER_SOURCES
  mapping/camera_model.cpp
  mapping/depth_edge_filter.cpp
  mapping/map_options.cpp
  mapping/navigation.cpp
  mapping/occupancy_map.cpp
  mapping/planning_maps.cpp
  mapping/scan_state.cpp
  mapping/teammate_filter.cpp
  mapping/traversability.cpp
  mapping/tsdf.cpp
  mapping/uncertainty_map.cpp
  mapping/validness_map.cpp)
