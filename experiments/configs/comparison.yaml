# Table 2 and Fig. 14: the full method against the baselines GRD, SEG, mTSP, AmTSP and the upper
# bound UB (the known scene). Same structure as the ablation sweep.
name: comparison
description: "Full vs GRD, SEG, mTSP, AmTSP and UB: completeness/accuracy vs frames, energy and COV vs robots"
keep_paths: true
profiles:
  quick:
    methods: [full, grd, seg, mtsp, amtsp, ub]
    scenes: [builtin:narrow_cross]
    robots: [2, 4]
    seeds: [1, 2]
    set:
      loop.max_intervals: 6
    timeout_s: 300
  full:
    methods: [full, grd, seg, mtsp, amtsp, ub]
    scenes: [benchmark:80]
    robots: [2, 4, 6, 8, 10]
    seeds: [1]
    timeout_s: 7200
  paper:  # issue 21 on this machine: 10 robots, benchmark-paper (20 apartments spanning 35-300 m^2 and the four reference scenes), seeds 1-3
    methods: [full, grd, seg, mtsp, amtsp, ub]
    scenes: [benchmark:paper]
    robots: [10]
    seeds: [1, 2, 3]
    timeout_s: 3600
  paper_cluster:  # the same at the paper's scale, for --backend slurm: benchmark-80, seeds 1-10
    methods: [full, grd, seg, mtsp, amtsp, ub]
    scenes: [benchmark:80]
    robots: [10]
    seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    timeout_s: 7200
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
