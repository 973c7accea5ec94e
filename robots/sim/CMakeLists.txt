omtscan_library(robots_sim
  SOURCES
    sim_defaults.cpp
  PUBLIC_DEPS omtscan::scanner)
