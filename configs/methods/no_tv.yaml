description: "NoTV ablation: frontier points instead of task views"
base: full.yaml
tasks:
  backend: frontier_points
