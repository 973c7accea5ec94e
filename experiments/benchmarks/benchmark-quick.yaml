# benchmark-quick: a small subset of benchmark-80 for CI (minutes on 2 cores): the two smallest
# apartments of benchmark-80 and the two hand-made scenes. No shared data needed.
name: benchmark-quick
description: "CI subset: two small apartments of benchmark-80 and the hand-made scenes"
scenes:
  - apartment:1001:35
  - apartment:1004:38
  - builtin:narrow_cross
  - builtin:empty_square
