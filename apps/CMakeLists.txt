omtscan_executable(omtscan
  SOURCES
    cmd_assign.cpp
    cmd_config.cpp
    cmd_experiment.cpp
    cmd_figures.cpp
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
# omtscan figures: paper_figures/make_all.py from the source tree, or installed beside the configs.
target_compile_definitions(omtscan PRIVATE OMTSCAN_SOURCE_FIGURES_DIR="${PROJECT_SOURCE_DIR}/paper_figures" OMTSCAN_INSTALL_FIGURES_DIR="${CMAKE_INSTALL_FULL_DATADIR}/omtscan/paper_figures")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/paper_figures/ DESTINATION ${CMAKE_INSTALL_DATADIR}/omtscan/paper_figures PATTERN "__pycache__" EXCLUDE)
