description: "SEG baseline: geodesic Voronoi segments of the frontier, nearest first"
base: full.yaml
tasks:
  backend: frontier_points
assignment:
  backend: voronoi_segments
routing:
  backend: nearest
smoothing:
  backend: none
