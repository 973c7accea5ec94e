add_executable(fake_scan fake_scan.cpp)
target_compile_features(fake_scan PRIVATE cxx_std_20)
configure_file(fake_scan_wrapper.sh ${CMAKE_CURRENT_BINARY_DIR}/fake_scan_wrapper.sh COPYONLY)

omtscan_test(test_runner
  SOURCES
    test_runner.cpp
  DEPS omtscan::experiments nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(test_runner fake_scan omtscan)
target_compile_definitions(test_runner PRIVATE
  OMTSCAN_FAKE_SCAN="$<TARGET_FILE:fake_scan>"
  OMTSCAN_FAKE_SCAN_WRAPPER="${CMAKE_CURRENT_BINARY_DIR}/fake_scan_wrapper.sh"
  OMTSCAN_PROGRAM="$<TARGET_FILE:omtscan>")

omtscan_test(test_sweep_scenes
  SOURCES
    test_sweep_scenes.cpp
  DEPS omtscan::experiments)
target_compile_definitions(test_sweep_scenes PRIVATE OMTSCAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# paper_figures on a tiny synthetic results folder: every figure and table, graceful skips.
add_test(NAME paper_figures_synthetic
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/paper_figures/tests/test_synthetic.py ${CMAKE_CURRENT_BINARY_DIR}/figures_synthetic)
set_tests_properties(paper_figures_synthetic PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
# End to end: the quick profile of every shipped sweep, `omtscan figures`, every figure a valid PNG.
add_test(NAME quick_sweeps_end_to_end
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/run-quick-sweeps --fresh --check --jobs 2 --omtscan $<TARGET_FILE:omtscan>
          --out ${CMAKE_CURRENT_BINARY_DIR}/quick_sweeps)
set_tests_properties(quick_sweeps_end_to_end PROPERTIES LABELS integration TIMEOUT 3600)
