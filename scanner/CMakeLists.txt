omtscan_library(scanner
  SOURCES
    register_task_sources.cpp
    run_config.cpp
  PUBLIC_DEPS omtscan::solvers)
