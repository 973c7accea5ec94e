# Fig. 10: paths with and without the clustering refinement of lloyd_capacity, 3 and 6 robots.
name: refinement
description: "assignment.refine true/false with 3 and 6 robots: paths, energy, COV"
keep_paths: true
profiles:
  quick:
    methods: [full]
    scenes: [apartment:1001:35]
    robots: [3, 6]
    seeds: [1]
    grid:
      assignment.refine: [true, false]
    set:
      loop.max_intervals: 12
    timeout_s: 300
  full:
    methods: [full]
    scenes: [builtin:suncg1_like, builtin:mp3d1_like]
    robots: [3, 6]
    seeds: [1, 2, 3, 4, 5]
    grid:
      assignment.refine: [true, false]
    timeout_s: 7200
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
