omtscan_library(experiments
  SOURCES
    runner.cpp
    slurm.cpp
    subprocess.cpp
    sweep.cpp
  PUBLIC_DEPS omtscan::run
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
# Sweep scene specs: shared:/${OMTSCAN_SHARED_DATA} and benchmark:NAME (experiments/benchmarks).
include(GNUInstallDirs)
set_property(SOURCE sweep.cpp APPEND PROPERTY COMPILE_DEFINITIONS OMTSCAN_SHARED_DATA_DEFAULT="${OMTSCAN_SHARED_DATA}" OMTSCAN_SOURCE_BENCHMARK_DIR="${CMAKE_CURRENT_SOURCE_DIR}/benchmarks" OMTSCAN_INSTALL_BENCHMARK_DIR="${CMAKE_INSTALL_FULL_DATADIR}/omtscan/experiments/benchmarks")
install(DIRECTORY configs benchmarks DESTINATION ${CMAKE_INSTALL_DATADIR}/omtscan/experiments)
