omtscan_library(robots_sim
  SOURCES
    camera_model.cpp
  PUBLIC_DEPS omtscan::scanner)
