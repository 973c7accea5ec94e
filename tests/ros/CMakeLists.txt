# The ROS adapter (built only when ROS 1 is found). test_turtlebot needs no roscore; the
# end-to-end tests start their own roscore and fake Turtlebots (test_ros_scan.sh), one at a time.
omtscan_test(test_turtlebot
  SOURCES
    test_tracker_safety.cpp
    test_turtlebot.cpp
  DEPS omtscan::turtlebot omtscan::robots_sim
  LABELS ros)
target_compile_definitions(test_turtlebot PRIVATE
  OMTSCAN_TURTLEBOT_CONFIG="${PROJECT_SOURCE_DIR}/robots/turtlebot/config/turtlebot2.yaml")

foreach(_mode scan fault sigint close)
  add_test(NAME ros_end_to_end_${_mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_ros_scan.sh ${_mode} $<TARGET_FILE:omtscan>
            $<TARGET_FILE_DIR:omtscan_ros>)
  set_tests_properties(ros_end_to_end_${_mode} PROPERTIES LABELS ros TIMEOUT 360 RUN_SERIAL TRUE)
endforeach()
