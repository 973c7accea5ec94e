description: "Full (the paper): task views, OMT assignment by Lloyd with capacity relaxation and refinement, Christofides paths, Ipopt smoothing"
tasks:
  backend: views
assignment:
  backend: lloyd_capacity
  refine: true
routing:
  backend: christofides
smoothing:
  backend: ipopt
