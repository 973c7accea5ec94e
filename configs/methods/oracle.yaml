description: "Oracle: the known scene's views by greedy set cover over the ground-truth surface, routed once from the starts by the genetic mTSP for the least total length, each route polished, driven without replanning (the energy reference, issue 19)"
base: full.yaml
tasks:
  backend: oracle
  target_pct: 80
assignment:
  backend: null
routing:
  backend: null
dispatch:
  backend: genetic_mtsp
  objective: min_sum  # min_max: the shortest makespan instead
  polish: [two_opt, or_opt]
loop:
  # One plan, driven to its end by every robot (a replan comes when a sensor finds an obstacle on
  # a path, or after 120 s: the coordination stage plans waits over the horizon, and a robot
  # waiting for a teammate that cannot make way must not hold the team for an hour); the scan
  # ends when no oracle view is left above the threshold.
  interval_end: all_finished
  horizon_s: 120
