omtscan_library(experiments
  SOURCES
    assignment_io.cpp
    atomic_file.cpp
    episode.cpp
    episode_outputs.cpp
    metrics.cpp
    run_spec.cpp
    runner.cpp
    slurm.cpp
    subprocess.cpp
    sweep.cpp
    topview.cpp
    tsplib.cpp
  PUBLIC_DEPS omtscan::scanner omtscan::robots_sim
  PRIVATE_DEPS PkgConfig::CAIRO nlohmann_json::nlohmann_json yaml-cpp)
