# One run, assembled: a resolved config turned into a simulated (or any RobotTeam's) episode, its
# metrics, and its files (run.json, paths, map, reconstruction, pictures). Used by `omtscan scan`,
# the experiment runner's child runs and the ROS programs.
omtscan_library(run
  SOURCES
    config_paths.cpp
    episode.cpp
    episode_outputs.cpp
    metrics.cpp
    oracle.cpp
    ply_writer.cpp
    run_spec.cpp
    topview.cpp
  PUBLIC_DEPS omtscan::io omtscan::robots_sim omtscan::scanner
  PRIVATE_DEPS PkgConfig::CAIRO TBB::tbb nlohmann_json::nlohmann_json)
# The source tree's configs/ and the installed share/omtscan/configs, searched for presets.
include(GNUInstallDirs)
set_property(SOURCE config_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  OMTSCAN_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
  OMTSCAN_INSTALL_CONFIG_DIR="${CMAKE_INSTALL_FULL_DATADIR}/omtscan/configs")
