cmake_minimum_required(VERSION 3.25)
project(omtscan VERSION 0.1.0 DESCRIPTION "Multi-robot collaborative dense scanning" LANGUAGES C CXX)

# ---- options -----------------------------------------------------------------------------------
option(BUILD_SHARED_LIBS "Build shared libraries (private dependencies stay private)" ON)
option(OMTSCAN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OMTSCAN_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(OMTSCAN_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(OMTSCAN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(OMTSCAN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(OMTSCAN_WITH_ROS "AUTO" CACHE STRING "Build the ROS 1 adapter: AUTO, ON or OFF")
set_property(CACHE OMTSCAN_WITH_ROS PROPERTY STRINGS AUTO ON OFF)
set(OMTSCAN_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Third-party test data (TSPLIB, Gazebo worlds); tests skip when absent")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(OMTSCAN_CCACHE ccache)
if(OMTSCAN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${OMTSCAN_CCACHE}")
endif()

if(OMTSCAN_FUZZ)
  # Instrument every library for coverage so libFuzzer sees into the code it drives.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(OmtscanHelpers)
include(OmtscanDependencies)

# ---- libraries, in layer order (docs/architecture.md; tests/layers checks the includes) ----------
# core <- formulations <- {solvers, io} <- scanner <- robots/sim <- run <- {robots/turtlebot,
# experiments} <- apps
add_subdirectory(core)
add_subdirectory(formulations)
add_subdirectory(solvers)
add_subdirectory(io)
add_subdirectory(scanner)
add_subdirectory(robots/sim)
add_subdirectory(run)
if(OMTSCAN_HAVE_ROS AND EXISTS ${PROJECT_SOURCE_DIR}/robots/turtlebot/CMakeLists.txt)
  add_subdirectory(robots/turtlebot)
endif()
add_subdirectory(experiments)
add_subdirectory(apps)

if(OMTSCAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OMTSCAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(OMTSCAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(OmtscanInstall)
