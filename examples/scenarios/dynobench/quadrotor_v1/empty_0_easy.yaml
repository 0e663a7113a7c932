name: quadrotor_ompl-empty_0
environment:
  min: [-1, -1, .8]
  max: [1, 1, 3]
  obstacles: []
robots:
  - type: quad3d_omplapp
    start: [0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
    goal: [0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
