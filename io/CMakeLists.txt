# File readers and writers that solvers' tests and tools need without the simulator: TSPLIB
# instances and tours, saved assignment problems, atomic file writes, output paths checked. Links only what it reads.
omtscan_library(io
  SOURCES
    assignment_io.cpp
    atomic_file.cpp
    output_path.cpp
    tsplib.cpp
  PUBLIC_DEPS omtscan::formulations
  PRIVATE_DEPS nlohmann_json::nlohmann_json yaml-cpp)
