# ROS 1 adapter (added by the top level only when roscpp and friends are found, see
# cmake/OmtscanDependencies.cmake). The library holds the Turtlebot team and its ROS-free parts;
# the two nodes are executables here. For roslaunch the build tree gets a ROS package folder
# (package.xml, the nodes, links to config/ launch/ rviz/): put ros_package/ on ROS_PACKAGE_PATH.
include(${CMAKE_CURRENT_SOURCE_DIR}/ros_cxx20_headers.cmake)
set(OMTSCAN_ROS_CXX20_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/ros_cxx20_include)
omtscan_ros_cxx20_headers(${OMTSCAN_ROS_CXX20_INCLUDE} /usr/include ${ROS_INCLUDE_DIRS})

omtscan_library(turtlebot
  SOURCES
    cloud_projection.cpp
    fake_base.cpp
    pose_filter.cpp
    tracker_safety.cpp
    trajectory_tracker.cpp
    turtlebot_config.cpp
    turtlebot_robot.cpp
    turtlebot_team.cpp
  PUBLIC_DEPS omtscan::scanner omtscan::robots_sim
  PRIVATE_DEPS PkgConfig::ROS)
target_include_directories(omtscan_turtlebot BEFORE PRIVATE ${OMTSCAN_ROS_CXX20_INCLUDE})

set(OMTSCAN_ROS_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/ros_package/omtscan_turtlebot)
file(MAKE_DIRECTORY ${OMTSCAN_ROS_PACKAGE_DIR})
configure_file(package.xml ${OMTSCAN_ROS_PACKAGE_DIR}/package.xml COPYONLY)
foreach(_dir config launch rviz)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${_dir} ${OMTSCAN_ROS_PACKAGE_DIR}/${_dir} SYMBOLIC)
endforeach()

omtscan_executable(omtscan_ros
  SOURCES
    omtscan_ros.cpp
    ros_publishers.cpp
  DEPS omtscan::turtlebot omtscan::run PkgConfig::ROS)
omtscan_executable(omtscan_fake_turtlebot
  SOURCES
    fake_turtlebot.cpp
  DEPS omtscan::turtlebot omtscan::run omtscan::robots_sim PkgConfig::ROS nlohmann_json::nlohmann_json)
foreach(_node omtscan_ros omtscan_fake_turtlebot)
  target_include_directories(${_node} BEFORE PRIVATE ${OMTSCAN_ROS_CXX20_INCLUDE})
  set_target_properties(${_node} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${OMTSCAN_ROS_PACKAGE_DIR}/bin)
  target_compile_definitions(${_node} PRIVATE
    OMTSCAN_TURTLEBOT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/turtlebot2.yaml")
endforeach()
