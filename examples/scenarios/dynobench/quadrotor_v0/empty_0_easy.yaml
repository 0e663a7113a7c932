name: quadrotor_0-empty_0_easy
environment:
  min: [-1, -1, .8]
  max: [1, 1, 3]
  obstacles: []
robots:
  - type: quad3d_v0
    start: [0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
    goal: [0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
