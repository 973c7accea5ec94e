# Proves that an installed omtscan is usable from another project through find_package(omtscan):
# installs this build into a temporary prefix, then configures, builds and runs consumer/project.
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_and_consume PROPERTIES LABELS integration TIMEOUT 600)
