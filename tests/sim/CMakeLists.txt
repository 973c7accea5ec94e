omtscan_test(test_sensing
  SOURCES
    test_depth_camera.cpp
    test_depth_noise.cpp
    test_ground_truth.cpp
    test_path_follower.cpp
    test_physical_team.cpp
    test_range_sensor.cpp
    test_sim_robot.cpp
    test_sim_team.cpp
    test_start_positions.cpp
    test_view_headings.cpp
  DEPS omtscan::robots_sim)
omtscan_test(test_scenes
  SOURCES
    test_mesh_builder.cpp
    test_obj_reader.cpp
    test_ply_reader.cpp
    test_scene_builtin.cpp
    test_scene_mesh_loader.cpp
    test_scene_plan.cpp
    test_scene_procedural.cpp
    test_scene_spec.cpp
    test_scene_world_loader.cpp
  DEPS omtscan::robots_sim)
