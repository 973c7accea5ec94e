omtscan_executable(omtscan
  SOURCES
    cmd_assign.cpp
    cmd_config.cpp
    cmd_experiment.cpp
    cmd_list.cpp
    cmd_plan_once.cpp
    cmd_scan.cpp
    cmd_scene.cpp
    cmd_smooth_demo.cpp
    cmd_tsp.cpp
    main.cpp
  DEPS omtscan::experiments CLI11::CLI11)
target_include_directories(omtscan PRIVATE ${PROJECT_SOURCE_DIR})
include(GNUInstallDirs)
target_compile_definitions(omtscan PRIVATE
  OMTSCAN_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
  OMTSCAN_INSTALL_CONFIG_DIR="${CMAKE_INSTALL_FULL_DATADIR}/omtscan/configs")
