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
slurm:
  cpus_per_task: 4
  mem: 8G
  time: "04:00:00"
  max_parallel: 4
