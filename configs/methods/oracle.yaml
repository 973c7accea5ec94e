description: "Oracle: views chosen from the ground truth by greedy set cover of what the completeness metric counts, shared out and routed once from the starts by AmTSP (k-means, Christofides per cluster, Hungarian matching; 10 restarts), re-scored at every replan (the energy reference, issue 19)"
base: full.yaml
tasks:
  backend: oracle
  target_pct: 80
  # Session 12: choosing by valid scans first took 79 views for 80 % on suncg1_like with 3 robots,
  # by the metric 50; the genetic mTSP routed them 10-30 % longer than AmTSP (docs/results_issue19.md).
  cover_by: metric
  # ground_truth (stop at the target, drop views the reconstruction covers) measured 10-30 % more
  # metres than importance on 14 of the 24 four-scene runs (docs/results_issue19.md).
  rescore: importance
assignment:
  backend: null
routing:
  backend: null
dispatch:
  backend: amtsp
  restarts: 10
  objective: min_sum  # min_max: the shortest makespan instead
loop:
  # One plan, driven to its end by every robot (a replan comes when a sensor finds an obstacle on
  # a path, or after 120 s: the coordination stage plans waits over the horizon, and a robot
  # waiting for a teammate that cannot make way must not hold the team for an hour).
  interval_end: all_finished
  horizon_s: 120
