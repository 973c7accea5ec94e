description: "GRD baseline: greedy best importance per distance, one target per robot"
base: full.yaml
assignment:
  backend: greedy
routing:
  backend: nearest
smoothing:
  backend: none
