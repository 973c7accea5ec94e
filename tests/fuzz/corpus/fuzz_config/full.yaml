robots:
  count: 4
  speed: 0.5
assignment:
  backend: lloyd
  delta: 2
  polish: [two_opt]
