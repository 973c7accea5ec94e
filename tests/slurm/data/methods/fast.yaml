# A runnable config (a config without planner back-ends is refused at load time).
robots:
  speed: 0.6
assignment:
  backend: greedy
routing:
  backend: nearest
