# Fig. 16: the termination threshold (stop when no reachable task view has more importance, m^2).
# No interval cap below the default safety cap: the threshold is what ends these runs.
name: termination
description: "loop.termination_threshold 0.5-3: completeness, frames and time vs threshold"
keep_paths: false
profiles:
  quick:
    methods: [full]
    scenes: [apartment:1001:35]
    robots: [2]
    seeds: [1]
    grid:
      loop.termination_threshold: [0.5, 1.5, 3.0]
    set:
      loop.max_intervals: 40
    timeout_s: 300
  full:
    methods: [full]
    scenes: [benchmark:80]
    robots: [10]
    seeds: [1]
    grid:
      loop.termination_threshold: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
    timeout_s: 7200
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
