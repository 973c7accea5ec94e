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
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "01:00:00"
