name: slurm_fake
description: 4 runs of the fake scan program (runner bookkeeping through Slurm)
profiles:
  quick:
    methods: [plain, fast]
    scenes: ["builtin:empty_square"]
    robots: [2]
    seeds: [1, 2]
    timeout_s: 60
slurm:
  mem: 500M
  time: "00:10:00"
