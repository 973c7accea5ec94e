list(APPEND OMTSCAN_SOLVERS_SOURCES
  smoothing/register_smoothers.cpp)
