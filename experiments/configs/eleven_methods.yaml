# Issue 8: the first comparison of all eleven methods on the four reference scenes, 6 robots,
# 3 seeds. quick: one small scene (CI budget); one_seed: the full grid with seed 1 only.
name: eleven_methods
description: "all eleven methods on the four reference scenes, 6 robots, 3 seeds (mean and std)"
keep_paths: false
profiles:
  quick:
    methods: [full, grd]
    scenes: [builtin:empty_square]
    robots: [3]
    seeds: [1]
    timeout_s: 300
  full:
    methods: [full, no_tv, no_tsp, no_lloyd, no_refine, no_po, grd, seg, mtsp, amtsp, ub]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [6]
    seeds: [1, 2, 3]
    timeout_s: 3600
  one_seed:
    methods: [full, no_tv, no_tsp, no_lloyd, no_refine, no_po, grd, seg, mtsp, amtsp, ub]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [6]
    seeds: [1]
    timeout_s: 600
  physical:  # the full grid with physical robots and the coordination stage (issue 18)
    methods: [full, no_tv, no_tsp, no_lloyd, no_refine, no_po, grd, seg, mtsp, amtsp, ub]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [6]
    seeds: [1, 2, 3]
    set:
      robots.physical: true
    timeout_s: 3600
  physical_one_seed:  # physical, seed 1 only: the sweep issue 22 times before and after a change
    methods: [full, no_tv, no_tsp, no_lloyd, no_refine, no_po, grd, seg, mtsp, amtsp, ub]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
    robots: [6]
    seeds: [1]
    set:
      robots.physical: true
    timeout_s: 3600
  one_run:  # one run of each method (a quick check that a change leaves every method's metrics)
    methods: [full, no_tv, no_tsp, no_lloyd, no_refine, no_po, grd, seg, mtsp, amtsp, ub]
    scenes: [builtin:suncg1_like]
    robots: [6]
    seeds: [1]
    timeout_s: 600
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "01:00:00"
