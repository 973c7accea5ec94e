description: "Full (the paper): task views, OMT assignment by Lloyd with capacity relaxation and refinement, Christofides paths polished by 2-opt and Or-opt, Ipopt smoothing"
tasks:
  backend: views
assignment:
  backend: lloyd_capacity
  refine: true
routing:
  backend: christofides
  # The paper's rule alone (farthest task as the end) is 3-7 % above the optimum on the 3-8 tasks a
  # robot gets per interval, worse than nearest-first; polished it is within 0.1 % (bench_routing,
  # tests/routing/test_preset_routing.cpp).
  polish: [two_opt, or_opt]
smoothing:
  backend: ipopt
