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
