assignment:
  backend: greedy
  targets: 2
