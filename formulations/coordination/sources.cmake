list(APPEND OMTSCAN_FORMULATIONS_SOURCES
  coordination/coordination_problem.cpp)
