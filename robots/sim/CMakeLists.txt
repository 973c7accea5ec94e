omtscan_library(robots_sim
  SOURCES
    bodies.cpp
    depth_camera.cpp
    depth_noise.cpp
    ground_truth.cpp
    mesh_builder.cpp
    obj_reader.cpp
    path_follower.cpp
    ply_reader.cpp
    range_sensor.cpp
    ray_caster.cpp
    scene_builtin.cpp
    scene_mesh_loader.cpp
    scene_plan.cpp
    scene_procedural.cpp
    scene_spec.cpp
    scene_world_loader.cpp
    sim_robot.cpp
    sim_team.cpp
    start_positions.cpp
    timed_path.cpp
  PUBLIC_DEPS omtscan::scanner
  PRIVATE_DEPS embree TBB::tbb assimp::assimp sdformat12::sdformat12)
