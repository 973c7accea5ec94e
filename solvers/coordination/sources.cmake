list(APPEND OMTSCAN_SOLVERS_SOURCES
  coordination/coordinator.cpp
  coordination/none_coordinator.cpp
  coordination/priority_reservations.cpp
  coordination/register_coordinators.cpp)
