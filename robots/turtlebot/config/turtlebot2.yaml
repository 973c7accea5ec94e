# Turtlebot 2 team for omtscan_ros (and the fake Turtlebots of sim.launch): Kobuki base, an
# Xtion / Kinect v1 depth camera on a pan unit with its optical centre 1.1 m above the floor.
# "{ns}" stands for a robot's namespace. Check a change with the node itself: a wrong key or value
# is an error naming this file, the line and the key.
team:
  namespaces: [tb0, tb1, tb2]
  map_frame: map                                  # the frame every robot localises in
  base_frame: "{ns}/base_link"
  camera_frame: "{ns}/camera_depth_optical_frame" # frame of the clouds (z forward, x right, y down)
  pose_source: tf                                 # tf: map -> base_frame; odometry: topics.odometry (map frame)

topics:
  odometry: "{ns}/odom"
  cloud: "{ns}/camera/depth/points"               # sensor_msgs/PointCloud2, >= the camera model's resolution
  cmd_vel: "{ns}/cmd_vel"                         # Kobuki: remap to {ns}/mobile_base/commands/velocity
  path: "{ns}/omtscan/path"
  goal: "{ns}/move_base_simple/goal"              # robot.control: move_base
  camera_yaw: "{ns}/camera_yaw/command"           # std_msgs/Float64, pan angle relative to the base, rad
  bumper: "{ns}/bumper"                           # std_msgs/Bool; "" when there is none
  range_cloud: "{ns}/range/points"                # sensor_msgs/PointCloud2 of a low lidar (e.g. a VLP-16's velodyne_points); "" when there is none

robot:
  speed: 0.3             # m/s
  radius: 0.18           # m, Kobuki footprint
  mount_height: 1.1      # m, optical centre above the floor
  max_yaw_rate_deg: 90   # camera yaw rate the planner plans with
  camera: pan            # pan | fixed (camera yaw folded into the base heading)
  control: pure_pursuit  # pure_pursuit (cmd_vel) | move_base (task views as goals)

follower:
  lookahead_m: 0.3
  control_rate_hz: 20
  position_tolerance_m: 0.08
  yaw_tolerance_deg: 5
  max_lag_m: 0.3
  rotate_in_place_deg: 50
  task_view_timeout_s: 6
  max_angular_speed_deg: 120

safety:                  # the reactive layer under the plans, on every robot
  enabled: true            # hold while a teammate is within 2 radii + robots.stop_gap ahead
  slow_gap: 0.3            # m beyond that over which the speed falls (0: stop only)
  deadlock_s: 3.0          # held this long by a teammate that stands still: stopped, replanned

robustness:
  stale_after_s: 1.0       # no accepted pose for this long: the robot is stopped and left out
  max_pose_jump_m: 0.5     # a pose farther than speed * gap + this is rejected
  recovery_samples: 5      # consistent poses that re-anchor after rejected ones
  max_cloud_points: 1228800
  cloud_tf_timeout_s: 0.2
  startup_timeout_s: 30

run:
  overrides: []            # e.g. ["loop.horizon_s=20"]
