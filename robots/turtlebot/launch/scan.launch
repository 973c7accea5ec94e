<?xml version="1.0"?>
<!-- The scan on real Turtlebots. Every robot runs its own driver (kobuki_node or turtlebot_bringup),
     depth camera driver (openni2_launch: depth/points in camera_depth_optical_frame) and
     localisation in the common map (map_server + amcl per robot, frames prefixed with its
     namespace), so that TF has map -> tbN/base_link -> tbN/camera_depth_optical_frame. This file
     only starts omtscan_ros (and RViz); see README "Deploy on Turtlebots".
       roslaunch omtscan_turtlebot scan.launch namespaces:=tb0,tb1,tb2 out:=$HOME/scans/run1
     With autostart:=false (the default) the robots stand until
       rosservice call /omtscan/start
     and `rosservice call /omtscan/stop` (or Ctrl-C) ends the scan and writes what it has. -->
<launch>
  <arg name="namespaces" default="tb0,tb1,tb2"/>
  <arg name="method" default="full"/>
  <arg name="seed" default="0"/>
  <arg name="out" default="$(env HOME)/omtscan_scan"/>
  <arg name="config" default="$(find omtscan_turtlebot)/config/turtlebot2.yaml"/>
  <arg name="config_overrides" default="" doc="deployment overrides, 'section.key=value;...'"/>
  <arg name="overrides" default="" doc="run config overrides, 'section.key=value;...'"/>
  <arg name="autostart" default="false"/>
  <arg name="use_sim_time" default="false" doc="true when replaying a bag with - -clock"/>
  <arg name="rviz" default="true"/>

  <param name="use_sim_time" value="$(arg use_sim_time)"/>

  <node name="omtscan_ros" pkg="omtscan_turtlebot" type="omtscan_ros" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="config_overrides" value="$(arg config_overrides)"/>
    <param name="namespaces" value="$(arg namespaces)"/>
    <param name="method" value="$(arg method)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="out" value="$(arg out)"/>
    <param name="overrides" value="$(arg overrides)"/>
    <param name="autostart" value="$(arg autostart)"/>
  </node>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(find omtscan_turtlebot)/rviz/omtscan.rviz"/>
</launch>
