# Shared target settings: C++20, warnings, sanitizers, include root, alias under omtscan::.
include_guard(GLOBAL)
include(GNUInstallDirs)  # CMAKE_INSTALL_INCLUDEDIR is used by every library target below

add_library(omtscan_warnings INTERFACE)
target_compile_options(omtscan_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wnon-virtual-dtor -Wno-psabi>
  # GCC 12 false positives on std::string / std::optional at -O3 (GCC PR 105651, 105562)
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-maybe-uninitialized>
  $<$<BOOL:${OMTSCAN_WERROR}>:-Werror>)

add_library(omtscan_sanitize INTERFACE)
if(OMTSCAN_SANITIZE)
  target_compile_options(omtscan_sanitize INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(omtscan_sanitize INTERFACE -fsanitize=address,undefined)
endif()

# omtscan_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates target omtscan_<name> (alias omtscan::<name>), includes rooted at the project root so
# that headers read "core/geometry.hpp" both in the tree and once installed.
function(omtscan_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target omtscan_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(omtscan::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME omtscan_${name} EXPORT_NAME ${name}
                                             INSTALL_RPATH "$ORIGIN")
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/omtscan>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS}
    $<BUILD_INTERFACE:omtscan_warnings> $<BUILD_INTERFACE:omtscan_sanitize>)
  set_property(GLOBAL APPEND PROPERTY OMTSCAN_LIBRARIES ${target})
endfunction()

# omtscan_executable(<name> SOURCES ... DEPS ...)
function(omtscan_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} omtscan_warnings omtscan_sanitize)
endfunction()
