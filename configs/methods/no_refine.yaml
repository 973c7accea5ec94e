description: "NoRefine ablation: Lloyd with capacity relaxation, no clustering refinement"
base: full.yaml
assignment:
  backend: lloyd_capacity
  refine: false
