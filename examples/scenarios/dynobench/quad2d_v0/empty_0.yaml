name: quad2d_v0-empty_0
environment:
  min: [-1, -1]
  max: [1, 2]
  obstacles: []
robots:
  - type: quad2d_v0
    start: [0, 0, 0, 0, 0, 0]
    goal: [0, 1, 0, 0, 0, 0]
