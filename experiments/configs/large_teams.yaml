# Issue 18: large physical teams where they crowd: 10 and 20 robots on a 300 m^2 apartment, 8 on
# the narrow cross (four 1 m corridors meeting in the middle), with the coordination stage and
# without it (the reactive safety layer alone).
name: large_teams
description: "10 and 20 robots on apartment:7:300, 8 on narrow_cross, physical, with and without coordination"
keep_paths: true
profiles:
  quick:
    methods: [full]
    scenes: [builtin:narrow_cross]
    robots: [4]
    seeds: [1]
    set:
      robots.physical: true
      loop.max_intervals: 8
    timeout_s: 300
  full:
    methods: [full]
    scenes: [apartment:7:300, builtin:narrow_cross]
    robots: [8, 10, 20]
    seeds: [1]
    set:
      robots.physical: true
      robots.start_spread: 2.0  # 20 robots do not fit within 1 m of the start
    timeout_s: 7200
  physical:
    methods: [full]
    scenes: [apartment:7:300]
    robots: [10, 20]
    seeds: [1]
    set:
      robots.physical: true
      robots.start_spread: 2.0  # 20 robots do not fit within 1 m of the start
    timeout_s: 7200
  physical_none:
    methods: [full]
    scenes: [apartment:7:300]
    robots: [10, 20]
    seeds: [1]
    set:
      robots.physical: true
      robots.start_spread: 2.0  # 20 robots do not fit within 1 m of the start
      coordination.backend: none
    timeout_s: 7200
  cross:
    methods: [full]
    scenes: [builtin:narrow_cross]
    robots: [8]
    seeds: [1, 2, 3]
    set:
      robots.physical: true
    timeout_s: 3600
  cross_none:
    methods: [full]
    scenes: [builtin:narrow_cross]
    robots: [8]
    seeds: [1, 2, 3]
    set:
      robots.physical: true
      coordination.backend: none
    timeout_s: 3600
slurm:
  cpus_per_task: 2
  mem: 4G
  time: "02:00:00"
