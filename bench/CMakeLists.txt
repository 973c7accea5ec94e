# Google Benchmark programs; timing goals live here, never in tests.
# omtscan_bench(<name> SOURCES ... DEPS ...)
function(omtscan_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark omtscan_warnings)
  target_compile_definitions(${name} PRIVATE OMTSCAN_SHARED_DATA_DEFAULT="${OMTSCAN_SHARED_DATA}")
endfunction()

omtscan_bench(bench_grid SOURCES bench_grid.cpp DEPS omtscan::formulations)
omtscan_bench(bench_routing SOURCES bench_routing.cpp DEPS omtscan::experiments)
omtscan_bench(bench_assignment SOURCES bench_assignment.cpp DEPS omtscan::solvers)
