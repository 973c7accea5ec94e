omtscan_library(experiments
  SOURCES
    atomic_file.cpp
    topview.cpp
    tsplib.cpp
  PUBLIC_DEPS omtscan::scanner omtscan::robots_sim
  PRIVATE_DEPS PkgConfig::CAIRO)
