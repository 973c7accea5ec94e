# Fig. 12 (right): the clustering-refinement distance delta of lloyd_capacity (assignment.delta).
name: delta
description: "assignment.delta study: energy, load balance (COV) and completeness vs delta"
keep_paths: false
profiles:
  quick:
    methods: [full]
    scenes: [apartment:1001:35]
    robots: [3]
    seeds: [1]
    grid:
      assignment.delta: [0.5, 1.0, 2.0]
    set:
      loop.max_intervals: 10
    timeout_s: 300
  full:
    methods: [full]
    scenes: [benchmark:80]
    robots: [10]
    seeds: [1]
    grid:
      assignment.delta: [0.25, 0.5, 1.0, 1.5, 2.0, 3.0]
    timeout_s: 7200
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
