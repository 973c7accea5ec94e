# The scan-and-plan loop and what it reads. Each concept lists its own sources (sorted) in its
# sources.cmake: mapping/ (fusion and the maps derived from it), tasks/ (task sources), loop/ (the
# planner, the loop and the run-config schema). Include order: mapping <- tasks <- loop.
set(OMTSCAN_SCANNER_SOURCES)
include(mapping/sources.cmake)
include(tasks/sources.cmake)
include(loop/sources.cmake)
omtscan_library(scanner
  SOURCES ${OMTSCAN_SCANNER_SOURCES}
  PUBLIC_DEPS omtscan::solvers
  PRIVATE_DEPS octomap::octomap TBB::tbb)
