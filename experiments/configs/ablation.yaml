# Table 1 and Fig. 11: the full method against its ablations (DESIGN section 6).
# quick: CI scale (a minute or two on 2 cores); full: the paper's scale, benchmark-80 with 2-10 robots.
name: ablation
description: "Full vs NoTV, NoTSP, NoLloyd, NoRefine, NoPO: completeness/accuracy vs frames, energy and COV vs robots"
keep_paths: true
profiles:
  quick:
    methods: [full, no_tv, no_tsp, no_lloyd, no_refine, no_po]
    scenes: [builtin:narrow_cross]
    robots: [2, 4]
    seeds: [1, 2]
    set:
      loop.max_intervals: 6
    timeout_s: 300
  full:
    methods: [full, no_tv, no_tsp, no_lloyd, no_refine, no_po]
    scenes: [benchmark:80]
    robots: [2, 4, 6, 8, 10]
    seeds: [1]
    timeout_s: 7200
  paper:  # issue 21 on this machine: 10 robots, benchmark-paper (20 apartments spanning 35-300 m^2 and the four reference scenes), seeds 1-3
    methods: [full, no_tv, no_tsp, no_lloyd, no_refine, no_po]
    scenes: [benchmark:paper]
    robots: [10]
    seeds: [1, 2, 3]
    timeout_s: 3600
  paper_cluster:  # the same at the paper's scale, for --backend slurm: benchmark-80, seeds 1-10
    methods: [full, no_tv, no_tsp, no_lloyd, no_refine, no_po]
    scenes: [benchmark:80]
    robots: [10]
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    timeout_s: 7200
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
