description: "mTSP baseline: genetic multi-robot TSP assigns and routes jointly"
base: full.yaml
assignment:
  backend: null
routing:
  backend: null
dispatch:
  backend: genetic_mtsp
