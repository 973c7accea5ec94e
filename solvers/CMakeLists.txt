# Interchangeable back-ends, one sub-folder per family; each lists its sources in sources.cmake and
# fills its registry explicitly in register_<family>.cpp.
set(OMTSCAN_SOLVERS_SOURCES)
include(assignment/sources.cmake)
include(coordination/sources.cmake)
include(routing/sources.cmake)
include(smoothing/sources.cmake)
omtscan_library(solvers
  SOURCES ${OMTSCAN_SOLVERS_SOURCES}
  PUBLIC_DEPS omtscan::formulations
  PRIVATE_DEPS CGAL::CGAL LEMON::lemon PkgConfig::IPOPT NLopt::nlopt CHOLMOD::CHOLMOD TBB::tbb)
