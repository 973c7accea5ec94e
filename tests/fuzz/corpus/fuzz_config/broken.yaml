robots:
  count: [1, 2
