grid:
  origin: [0, 0]
  resolution: 0.5
  rows:
    - "......"
    - "..#..."
    - "......"
robots:
  - {pose: [0.3, 0.3, 0], speed: 0.3}
  - {pose: [2.7, 1.2, 1.5], speed: 0.6}
capacities: [2.5e71, 1.7e308]
tasks:
  - {view: [1.2, 0.4, 0], importance: 2}
  - {view: [2.4, 0.3, 1], importance: 5}
  - {view: [0.2, 1.2, 3]}
