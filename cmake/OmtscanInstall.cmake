# `cmake --install`: libraries, headers, the omtscan program, configs, and an exported
# omtscanConfig.cmake so that other projects can find_package(omtscan) and link omtscan::<lib>.
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(_omtscan_libs GLOBAL PROPERTY OMTSCAN_LIBRARIES)
install(TARGETS ${_omtscan_libs} EXPORT omtscanTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/omtscan)
install(TARGETS omtscan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(omtscan PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

foreach(_dir core formulations solvers io scanner robots/sim run experiments)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/omtscan/${_dir}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/omtscan/core)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/omtscan/configs)

install(EXPORT omtscanTargets NAMESPACE omtscan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omtscan)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/omtscanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/omtscanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omtscan)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/omtscanConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/omtscanConfig.cmake ${PROJECT_BINARY_DIR}/omtscanConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/omtscan)
