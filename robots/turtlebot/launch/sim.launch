<?xml version="1.0"?>
<!-- N fake Turtlebots (1..4) on a scene, on accelerated simulated time, scanned by omtscan_ros.
     The fakes are placed like `omtscan scan - -scene S - -robots N - -seed SEED` places its robots,
     so both runs start alike. omtscan_ros is required: when the scan ends, everything stops.
       roslaunch omtscan_turtlebot sim.launch robots:=3 seed:=1 out:=/tmp/scan rviz:=true -->
<launch>
  <arg name="robots" default="3"/>
  <arg name="scene" default="builtin:empty_square"/>
  <arg name="method" default="full"/>
  <arg name="seed" default="0"/>
  <arg name="out" default="/tmp/omtscan_sim"/>
  <arg name="clock_rate" default="4.0" doc="simulated seconds per wall second"/>
  <arg name="config" default="$(find omtscan_turtlebot)/config/turtlebot2.yaml"/>
  <arg name="overrides" default="" doc="run config overrides, 'section.key=value;...' (the fakes take them too: starts, robot height)"/>
  <arg name="config_overrides" default="" doc="deployment overrides for omtscan_ros, e.g. team.pose_source=odometry"/>
  <arg name="physical" default="true" doc="the fakes see and stop at each other (bodies robots.height tall)"/>
  <arg name="rviz" default="false"/>
  <arg name="report_dir" default="" doc="folder for the fakes' JSON reports (collisions, distance)"/>
  <arg name="fault_robot" default="-1" doc="fault injection: this fake stops publishing its pose ..."/>
  <arg name="fault_after" default="-1" doc="... after this many simulated seconds"/>
  <arg name="output" default="screen"/>

  <param name="use_sim_time" value="true"/>

  <!-- One fake per robot; tb0 also publishes /clock, in lockstep with every fake's physics (without
       it time stands still, so it is required). -->
  <node name="fake_tb0" pkg="omtscan_turtlebot" type="omtscan_fake_turtlebot" output="$(arg output)"
        required="true">
    <param name="robot" value="tb0"/> <param name="index" value="0"/>
    <param name="publish_clock" value="true"/> <param name="clock_rate" value="$(arg clock_rate)"/>
    <param name="lockstep" value="$(eval 'tb0,tb1,tb2,tb3'[:4 * int(arg('robots')) - 1])"/>
    <param name="robots" value="$(arg robots)"/> <param name="seed" value="$(arg seed)"/>
    <param name="team" value="$(eval 'tb0,tb1,tb2,tb3'[:4 * int(arg('robots')) - 1])"/>
    <param name="physical" value="$(arg physical)"/> <param name="overrides" value="$(arg overrides)"/>
    <param name="scene" value="$(arg scene)"/> <param name="method" value="$(arg method)"/>
    <param name="config" value="$(arg config)"/>
    <param name="stop_pose_after_s" value="$(eval float(arg('fault_after')) if int(arg('fault_robot')) == 0 else -1.0)"/>
    <param name="report" value="$(eval arg('report_dir') + '/fake_tb0.json' if arg('report_dir') else '')"/>
  </node>
  <node name="fake_tb1" pkg="omtscan_turtlebot" type="omtscan_fake_turtlebot" output="$(arg output)"
        if="$(eval int(arg('robots')) >= 2)">
    <param name="robot" value="tb1"/> <param name="index" value="1"/>
    <param name="robots" value="$(arg robots)"/> <param name="seed" value="$(arg seed)"/>
    <param name="team" value="$(eval 'tb0,tb1,tb2,tb3'[:4 * int(arg('robots')) - 1])"/>
    <param name="physical" value="$(arg physical)"/> <param name="overrides" value="$(arg overrides)"/>
    <param name="scene" value="$(arg scene)"/> <param name="method" value="$(arg method)"/>
    <param name="config" value="$(arg config)"/>
    <param name="stop_pose_after_s" value="$(eval float(arg('fault_after')) if int(arg('fault_robot')) == 1 else -1.0)"/>
    <param name="report" value="$(eval arg('report_dir') + '/fake_tb1.json' if arg('report_dir') else '')"/>
  </node>
  <node name="fake_tb2" pkg="omtscan_turtlebot" type="omtscan_fake_turtlebot" output="$(arg output)"
        if="$(eval int(arg('robots')) >= 3)">
    <param name="robot" value="tb2"/> <param name="index" value="2"/>
    <param name="robots" value="$(arg robots)"/> <param name="seed" value="$(arg seed)"/>
    <param name="team" value="$(eval 'tb0,tb1,tb2,tb3'[:4 * int(arg('robots')) - 1])"/>
    <param name="physical" value="$(arg physical)"/> <param name="overrides" value="$(arg overrides)"/>
    <param name="scene" value="$(arg scene)"/> <param name="method" value="$(arg method)"/>
    <param name="config" value="$(arg config)"/>
    <param name="stop_pose_after_s" value="$(eval float(arg('fault_after')) if int(arg('fault_robot')) == 2 else -1.0)"/>
    <param name="report" value="$(eval arg('report_dir') + '/fake_tb2.json' if arg('report_dir') else '')"/>
  </node>
  <node name="fake_tb3" pkg="omtscan_turtlebot" type="omtscan_fake_turtlebot" output="$(arg output)"
        if="$(eval int(arg('robots')) >= 4)">
    <param name="robot" value="tb3"/> <param name="index" value="3"/>
    <param name="robots" value="$(arg robots)"/> <param name="seed" value="$(arg seed)"/>
    <param name="team" value="$(eval 'tb0,tb1,tb2,tb3'[:4 * int(arg('robots')) - 1])"/>
    <param name="physical" value="$(arg physical)"/> <param name="overrides" value="$(arg overrides)"/>
    <param name="scene" value="$(arg scene)"/> <param name="method" value="$(arg method)"/>
    <param name="config" value="$(arg config)"/>
    <param name="stop_pose_after_s" value="$(eval float(arg('fault_after')) if int(arg('fault_robot')) == 3 else -1.0)"/>
    <param name="report" value="$(eval arg('report_dir') + '/fake_tb3.json' if arg('report_dir') else '')"/>
  </node>

  <!-- The scan, measured against the scene's ground truth; its end ends the launch. -->
  <node name="omtscan_ros" pkg="omtscan_turtlebot" type="omtscan_ros" output="$(arg output)" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="namespaces" value="$(eval 'tb0,tb1,tb2,tb3'[:4 * int(arg('robots')) - 1])"/>
    <param name="method" value="$(arg method)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="out" value="$(arg out)"/>
    <param name="evaluation_scene" value="$(arg scene)"/>
    <param name="overrides" value="$(arg overrides)"/>
    <param name="config_overrides" value="$(arg config_overrides)"/>
  </node>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(find omtscan_turtlebot)/rviz/omtscan.rviz"/>
</launch>
