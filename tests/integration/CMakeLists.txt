omtscan_test(test_scan_methods
  SOURCES
    test_scan_methods.cpp
  DEPS omtscan::run TBB::tbb
  LABELS integration)
target_compile_definitions(test_scan_methods PRIVATE OMTSCAN_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

omtscan_test(test_blind_spot
  SOURCES
    test_blind_spot.cpp
  DEPS omtscan::run
  LABELS integration)
target_compile_definitions(test_blind_spot PRIVATE OMTSCAN_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

omtscan_test(test_oracle
  SOURCES
    test_oracle.cpp
  DEPS omtscan::run
  LABELS integration)
target_compile_definitions(test_oracle PRIVATE OMTSCAN_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
