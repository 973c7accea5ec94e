# Fig. 12 (left): task views per robot and interval, K = kappa * R (tasks.kappa of the views source).
# Planning time per interval and assigned tasks grow with kappa; completeness saturates.
name: kappa
description: "tasks.kappa study: planning time, assigned tasks, completeness and energy vs kappa"
keep_paths: false
profiles:
  quick:
    methods: [full]
    scenes: [apartment:1001:35]
    robots: [3]
    seeds: [1]
    grid:
      tasks.kappa: [2, 6, 12]
    set:
      loop.max_intervals: 10
    timeout_s: 300
  full:
    methods: [full]
    scenes: [benchmark:80]
    robots: [10]
    seeds: [1]
    grid:
      tasks.kappa: [1, 2, 4, 6, 8, 12]
    timeout_s: 7200
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
