# Fig. 17: the paths of the full method under 5 random initialisations (robots start within
# robots.start_spread of the start point; a seed is an initialisation). Paths kept.
name: initialisations
description: "Full under 5 seeds (start positions): paths and the spread of the metrics"
keep_paths: true
profiles:
  quick:
    methods: [full]
    scenes: [apartment:1001:35]
    robots: [3]
    seeds: [1, 2, 3, 4, 5]
    set:
      loop.max_intervals: 12
    timeout_s: 300
  full:
    methods: [full]
    scenes: [builtin:suncg1_like, builtin:mp3d1_like]
    robots: [3, 6]
    seeds: [1, 2, 3, 4, 5]
    timeout_s: 7200
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
