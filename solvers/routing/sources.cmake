list(APPEND OMTSCAN_SOLVERS_SOURCES
  routing/register_dispatchers.cpp
  routing/register_sequencers.cpp)
