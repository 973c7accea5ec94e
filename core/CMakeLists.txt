omtscan_library(core
  SOURCES
    config.cpp
    error.cpp
    file_text.cpp
    geometry.cpp
    log.cpp
    near_points.cpp
    param.cpp
    registry.cpp
    rng.cpp
    solve_status.cpp
    text.cpp
    yaml_documents.cpp
  PUBLIC_DEPS fmt::fmt spdlog::spdlog
  PRIVATE_DEPS yaml-cpp)

configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/core/version.hpp @ONLY)
target_include_directories(omtscan_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
