# Fig. 15: completeness against frames for 1, 3, 5, 7, 9 robots and four methods; past a few robots
# more robots add frames (redundancy) faster than completeness.
name: diminishing_returns
description: "completeness vs frames for 1, 3, 5, 7, 9 robots with Full, mTSP, SEG and GRD"
keep_paths: false
profiles:
  quick:
    methods: [full, mtsp, seg, grd]
    scenes: [builtin:narrow_cross]
    robots: [1, 5, 9]
    seeds: [1]
    set:
      loop.max_intervals: 8
    timeout_s: 300
  full:
    methods: [full, mtsp, seg, grd]
    scenes: [builtin:suncg1_like, builtin:mp3d1_like, apartment:1060:152, apartment:1080:300]
    robots: [1, 3, 5, 7, 9]
    seeds: [1, 2, 3]
    timeout_s: 7200
  paper:  # issue 21 on this machine: Fig. 15 on two reference scenes and a 152 m^2 apartment, one seed (60 runs)
    methods: [full, mtsp, seg, grd]
    scenes: [builtin:suncg1_like, builtin:mp3d1_like, apartment:1060:152]
    robots: [1, 3, 5, 7, 9]
    seeds: [1]
    timeout_s: 3600
  physical:  # Fig. 15 on suncg1_like with robots that interfere (issue 18)
    methods: [full, mtsp, seg, grd]
    scenes: [builtin:suncg1_like]
    robots: [1, 3, 5, 7, 9]
    seeds: [1, 2]
    set:
      robots.physical: true
    timeout_s: 3600
  pass_through:  # ... the same runs with robots that pass through each other
    methods: [full, mtsp, seg, grd]
    scenes: [builtin:suncg1_like]
    robots: [1, 3, 5, 7, 9]
    seeds: [1, 2]
    timeout_s: 3600
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
