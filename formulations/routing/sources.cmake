list(APPEND OMTSCAN_FORMULATIONS_SOURCES
  routing/distance_matrix.cpp
  routing/multi_routing_problem.cpp
  routing/routing_problem.cpp)
