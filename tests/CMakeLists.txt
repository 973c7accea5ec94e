# GoogleTest suites. Labels: unit (fast, no services), integration (whole pipelines, installs),
# ros (needs roscore), slurm (needs the Slurm daemons), fuzz (bounded libFuzzer runs).
include(GoogleTest)

# omtscan_test(<name> SOURCES ... [DEPS ...] [LABELS ...])
function(omtscan_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock
                        omtscan_warnings omtscan_sanitize)
  target_compile_definitions(${name} PRIVATE OMTSCAN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             OMTSCAN_SHARED_DATA_DEFAULT="${OMTSCAN_SHARED_DATA}")
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}"
               ENVIRONMENT "OMTSCAN_SHARED_DATA=${OMTSCAN_SHARED_DATA}"
               SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

# The tree's own rules: includes respect the layers (docs/architecture.md), code is clang-formatted.
add_test(NAME layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-layers ${PROJECT_SOURCE_DIR})
add_test(NAME clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format ${PROJECT_SOURCE_DIR})
# energy_vs_oracle at the same completeness (scripts/oracle-pairs) on synthetic curves.
add_test(NAME oracle_pairs_self_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/oracle-pairs --self-test)
set_tests_properties(layers clang_format oracle_pairs_self_test PROPERTIES LABELS unit)

add_subdirectory(core)
add_subdirectory(formulations)
add_subdirectory(routing)
add_subdirectory(assignment)
add_subdirectory(sim)
add_subdirectory(run)
add_subdirectory(scanner)
add_subdirectory(consumer)
add_subdirectory(smoothing)
add_subdirectory(coordination)
add_subdirectory(experiments)
add_subdirectory(apps)
add_subdirectory(integration)
add_subdirectory(slurm)
if(OMTSCAN_HAVE_ROS)
  add_subdirectory(ros)
endif()
