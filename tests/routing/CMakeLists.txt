omtscan_test(test_routing
  SOURCES
    test_backend_defaults.cpp
    test_dispatcher_contract.cpp
    test_routing_ground_truth.cpp
    test_routing_problem.cpp
    test_sequencer_contract.cpp
  DEPS omtscan::solvers)
omtscan_test(test_tsplib
  SOURCES
    test_tsplib.cpp
  DEPS omtscan::io omtscan::solvers)

# The `omtscan tsp` command end to end on one TSPLIB instance: prints n, length, time and the gap.
if(EXISTS "${OMTSCAN_SHARED_DATA}/tsplib/berlin52.tsp")
  add_test(NAME cli_tsp_berlin52
           COMMAND omtscan tsp "${OMTSCAN_SHARED_DATA}/tsplib/berlin52.tsp" --polish two_opt,or_opt)
  set_tests_properties(cli_tsp_berlin52 PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "n: 52\nsolver: christofides \\+ two_opt, or_opt\nlength: [0-9]+\ntime: .*\noptimum: 7542 .*\ngap: [0-9.]+%")
  add_test(NAME cli_tsp_unknown_solver COMMAND omtscan tsp "${OMTSCAN_SHARED_DATA}/tsplib/berlin52.tsp" --solver nope)
  set_tests_properties(cli_tsp_unknown_solver PROPERTIES LABELS integration WILL_FAIL TRUE)
endif()
# The routing the method presets resolve to, against exact optima at the planner's sizes.
omtscan_test(test_preset_routing
  SOURCES
    test_preset_routing.cpp
  DEPS omtscan::run)
target_compile_definitions(test_preset_routing PRIVATE OMTSCAN_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
