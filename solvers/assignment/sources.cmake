list(APPEND OMTSCAN_SOLVERS_SOURCES
  assignment/assigner.cpp
  assignment/greedy.cpp
  assignment/hungarian.cpp
  assignment/lloyd_capacity.cpp
  assignment/min_cost_flow.cpp
  assignment/power_diagram.cpp
  assignment/quotas.cpp
  assignment/register_assigners.cpp
  assignment/transport.cpp
  assignment/voronoi_segments.cpp)
