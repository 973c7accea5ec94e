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
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
