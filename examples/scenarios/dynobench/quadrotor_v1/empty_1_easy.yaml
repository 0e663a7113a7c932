name: quadrotor_ompl-empty_1
environment:
  min: [-1, -1, .8]
  max: [1, 1, 2.5]
  obstacles: []
robots:
  - type: quad3d_omplapp
    start: [0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
    goal: [0.5, 0.5, 2., 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]
