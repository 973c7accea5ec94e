# Fig. 13: how many robots a scene needs. The hand-made narrow cross (corridors, where extra robots
# only get in each other's way) and empty square (open, where they spread out): redundancy (frames),
# energy and load balance against 1-10 robots, and the path pictures.
name: robot_count
description: "1-10 robots on narrow_cross and empty_square: frames, energy, COV, paths"
keep_paths: true
profiles:
  quick:
    methods: [full]
    scenes: [builtin:narrow_cross, builtin:empty_square]
    robots: [1, 4, 10]
    seeds: [1]
    set:
      loop.max_intervals: 15
    timeout_s: 300
  full:
    methods: [full]
    scenes: [builtin:narrow_cross, builtin:empty_square]
    robots: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    timeout_s: 7200
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
