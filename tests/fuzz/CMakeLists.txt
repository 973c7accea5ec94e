# libFuzzer targets (clang only): built with OMTSCAN_FUZZ=ON, run for a bounded time by
# scripts/fuzz with their seed corpora in corpus/<name>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "OMTSCAN_FUZZ needs clang (use the 'fuzz' preset)")
endif()
add_custom_target(fuzzers)
# omtscan_fuzzer(<name> SOURCES ... DEPS ...)
function(omtscan_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  add_dependencies(fuzzers ${name})
endfunction()

omtscan_fuzzer(fuzz_config SOURCES fuzz_config.cpp DEPS omtscan::core)
