<?xml version="1.0"?>
<!-- Lets roslaunch find the omtscan nodes (no catkin: CMake copies this into the build tree's
     ros_package/omtscan_turtlebot/ next to the executables). -->
<package format="2">
  <name>omtscan_turtlebot</name>
  <version>0.1.0</version>
  <description>omtscan on Turtlebots: the scan loop over ROS 1 (omtscan_ros) and a fake Turtlebot for tests (omtscan_fake_turtlebot)</description>
  <maintainer email="omtscan@example.org">omtscan</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
