description: "NoLloyd baseline: capacity-constrained centroidal power diagrams (Xin et al. 2016)"
base: full.yaml
assignment:
  backend: power_diagram
