name: quad2d_v0-empty_1
environment:
  min: [-1, -1]
  max: [2, 2]
  obstacles: []
robots:
  - type: quad2d_v0
    start: [0, 0, 0, 0, 0, 0]
    goal: [1, 1, 0, 0, 0, 0]
