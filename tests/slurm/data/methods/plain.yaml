robots:
  speed: 0.3
