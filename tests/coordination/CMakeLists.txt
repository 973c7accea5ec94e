omtscan_test(test_coordination
  SOURCES
    test_backend_defaults.cpp
    test_coordinator_contract.cpp
  DEPS omtscan::solvers)
