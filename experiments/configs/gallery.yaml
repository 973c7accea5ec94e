# Fig. 18: the path gallery, 5 scenes x 5 methods with the same seed (same start positions).
# quick: 2 scenes only (CI budget).
name: gallery
description: "path gallery: scenes x methods (Full, GRD, SEG, mTSP, AmTSP), one seed"
keep_paths: true
profiles:
  quick:
    methods: [full, grd, seg, mtsp, amtsp]
    scenes: [builtin:narrow_cross, apartment:1001:35]
    robots: [3]
    seeds: [1]
    set:
      loop.max_intervals: 8
    timeout_s: 300
  full:
    methods: [full, grd, seg, mtsp, amtsp]
    scenes:
      - builtin:suncg1_like
      - builtin:mp3d1_like
      - apartment:1060:152
      - shared:worlds/turtlebot3/worlds/turtlebot3_house.world
      - shared:worlds/aws_small_house/worlds/small_house.world
    robots: [4]
    seeds: [1]
    timeout_s: 7200
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
