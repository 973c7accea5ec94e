# The mathematics, solver-independent. Each area lists its own sources (sorted) in sources.cmake.
set(OMTSCAN_FORMULATIONS_SOURCES)
include(assignment/sources.cmake)
include(coordination/sources.cmake)
include(coverage/sources.cmake)
include(grid/sources.cmake)
include(routing/sources.cmake)
include(smoothing/sources.cmake)
omtscan_library(formulations
  SOURCES ${OMTSCAN_FORMULATIONS_SOURCES}
  PUBLIC_DEPS omtscan::core Eigen3::Eigen
  PRIVATE_DEPS TBB::tbb)
