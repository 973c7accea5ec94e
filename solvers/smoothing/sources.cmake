list(APPEND OMTSCAN_SOLVERS_SOURCES
  smoothing/cholmod_smoother.cpp
  smoothing/ipopt_smoother.cpp
  smoothing/nlopt_smoother.cpp
  smoothing/none_smoother.cpp
  smoothing/register_smoothers.cpp
  smoothing/smoother.cpp
  smoothing/smoother_common.cpp)
