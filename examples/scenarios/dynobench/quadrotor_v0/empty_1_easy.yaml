name: quadrotor_v0-empty_2
environment:
  min: [-1, -1, .8]
  max: [1, 1, 2.5]
  obstacles: []
robots:
  - type: quad3d_v0
    start: [0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
    goal: [0.5, 0.5, 2., 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
