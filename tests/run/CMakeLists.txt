omtscan_test(test_metrics
  SOURCES
    test_metrics.cpp
  DEPS omtscan::run)
