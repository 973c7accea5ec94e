omtscan_library(experiments
  SOURCES
    atomic_file.cpp
  PUBLIC_DEPS omtscan::scanner omtscan::robots_sim)
