# The omtscan program as a user meets it: a table of bad inputs to every command (issue 20), run
# against the built binary.
omtscan_test(test_bad_inputs
  SOURCES
    test_bad_inputs.cpp
  LABELS integration)
add_dependencies(test_bad_inputs omtscan)
target_compile_definitions(test_bad_inputs PRIVATE OMTSCAN_PROGRAM="$<TARGET_FILE:omtscan>")
