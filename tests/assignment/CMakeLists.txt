omtscan_test(test_assignment
  SOURCES
    test_assigner_contract.cpp
    test_backend_defaults.cpp
    test_behaviour.cpp
    test_exactness.cpp
    test_objective.cpp
  DEPS omtscan::solvers)
omtscan_test(test_assignment_io
  SOURCES test_assignment_io.cpp
  DEPS omtscan::io omtscan::solvers)
