# Table 3: timings of the full method, one row per scene and robot count: planning time per
# interval (PT, with its stages), interval duration (IT), number of intervals (#I), simulated and
# wall time. The paper reports PT 0.5-2.3 s on a 4-core desktop.
name: timing
description: "Table 3: planning time per interval and its stages, interval time, #intervals, total time"
keep_paths: false
profiles:
  quick:
    methods: [full]
    scenes: [builtin:narrow_cross, apartment:1001:35]
    robots: [2, 4]
    seeds: [1]
    set:
      loop.max_intervals: 10
    timeout_s: 300
  full:
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - apartment:1080:300
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
      - shared:worlds/aws_small_house/worlds/small_house.world
    robots: [2, 4, 6, 8, 10]
    seeds: [1]
    timeout_s: 7200
  paper:  # issue 21, Table 3 beside the paper's: our counterparts of its scenes with 3 and 6 robots (SunCG#1 3, MP3D#1 6, Lab 300 m^2 6)
    methods: [full]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
      - shared:worlds/aws_small_house/worlds/small_house.world
      - shared:worlds/turtlebot3/worlds/turtlebot3_world.world
      - apartment:1021:60    # benchmark-80 members: 60, 119 and 300 m^2
      - apartment:1046:119
      - apartment:1080:300
    robots: [3, 6]
    seeds: [1]
    timeout_s: 3600
slurm:
  cpus_per_task: 4
  mem: 8G
  time: "04:00:00"
  max_parallel: 4
