list(APPEND OMTSCAN_FORMULATIONS_SOURCES
  grid/distance_field.cpp
  grid/geodesic.cpp)
