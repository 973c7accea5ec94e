# Issue 8: `full` on the four reference scenes with 3 and 6 robots (the paper's Table 3 layout).
# quick: one small scene (CI budget).
name: four_scenes
description: "full on suncg1_like, mp3d1_like, small_house.world, turtlebot3_house.world with 3 and 6 robots"
keep_paths: true
profiles:
  quick:
    methods: [full]
    scenes: [builtin:empty_square]
    robots: [3]
    seeds: [1]
    timeout_s: 300
  full:
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1]
    timeout_s: 3600
  three_seeds:  # the 24-run sweep that results and refactors are compared on (physical robots)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    timeout_s: 3600
  physical:  # the same 24 runs with physical robots and the coordination stage (issue 18)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      robots.physical: true
    timeout_s: 3600
  physical_none:  # ... with the coordination stage off (the reactive safety layer alone)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      robots.physical: true
      coordination.backend: none
    timeout_s: 3600
  pass_through:  # ... with robots that pass through and do not see each other (the paper's simulation)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      robots.physical: false
    timeout_s: 3600
  all_finished:  # ... with intervals that end when every robot is done (issue 19 A/B)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      loop.interval_end: all_finished
    timeout_s: 3600
  threshold_3:  # ... with the termination threshold at 3 m^2 (issue 19 A/B)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      loop.termination_threshold: 3.0
    timeout_s: 3600
  view_distance_2_5:  # ... with task views chosen 2.5 m from their targets where equally valid (issue 19 A/B)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      tasks.preferred_distance: 2.5
    timeout_s: 3600
  kappa_3:  # ... with 3 task views per robot and interval (issue 19 A/B)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      tasks.kappa: 3
    timeout_s: 3600
  keep_margin_0_25:  # ... with robots that keep the rest of their plans unless a new one is 25 % better per metre (issue 19 A/B)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      loop.keep_margin: 0.25
    timeout_s: 3600
  recheck_views_1:  # ... with each robot's next view re-scored every second and dropped when covered on the way (issue 19 A/B)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      loop.recheck_views_s: 1.0
    timeout_s: 3600
  kappa_12:  # ... with 12 task views per robot and interval (issue 19 A/B)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      tasks.kappa: 12
    timeout_s: 3600
  delta_2:  # ... with the refinement distance delta at 2.0 m (issue 19 A/B)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      assignment.delta: 2.0
    timeout_s: 3600
  delta_0_5:  # ... with the refinement distance delta at 0.5 m (issue 19 A/B)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [3, 6]
    seeds: [1, 2, 3]
    set:
      assignment.delta: 0.5
    timeout_s: 3600
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "01:00:00"
