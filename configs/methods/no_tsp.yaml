description: "NoTSP ablation: nearest remaining task instead of the TSP order"
base: full.yaml
routing:
  backend: nearest
