list(APPEND OMTSCAN_SOLVERS_SOURCES
  assignment/register_assigners.cpp)
