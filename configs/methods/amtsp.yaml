description: "AmTSP baseline (Faigl et al. 2012): frontier goals, k-means with K = R and per-cluster TSP costs"
base: full.yaml
tasks:
  backend: frontier_points
assignment:
  backend: null
routing:
  backend: null
dispatch:
  backend: amtsp
smoothing:
  backend: none
