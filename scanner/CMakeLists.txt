omtscan_library(scanner
  SOURCES
    camera_model.cpp
    register_task_sources.cpp
    run_config.cpp
  PUBLIC_DEPS omtscan::solvers)
