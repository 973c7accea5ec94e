list(APPEND OMTSCAN_SCANNER_SOURCES
  loop/planner.cpp
  loop/run_config.cpp
  loop/safety_layer.cpp
  loop/scan_loop.cpp
  loop/waste_accounting.cpp)
