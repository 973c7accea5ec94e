description: "NoPO ablation: raw grid route, the camera turns in place at each task"
base: full.yaml
smoothing:
  backend: none
