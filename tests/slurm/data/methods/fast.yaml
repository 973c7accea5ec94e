robots:
  speed: 0.6
