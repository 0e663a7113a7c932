name: quadrotor_ompl-window
environment:
  min: [1, 0.5, 1]
  max: [5, 5.5, 3]
  obstacles:
    - type: box
      center: [4, 3, 2]
      size: [2, .3, 2]
    - type: box
      center: [1.1, 3, 1.9]
      size: [.2, .3, 1]
    # horizontal
    - type: box
      center: [2, 3, 2.7]
      size: [2, .3, .6]
    # horizontal
    - type: box
      center: [2, 3, 1.2]
      size: [2, .3, .4]
robots:
  - type: quad3d_omplapp
    start: [
        4.,
        1.,
        2., #p
        0,
        0,
        0,
        1, #quat
        0,
        0,
        0, #vel
        0,
        0,
        0, #ang vel
      ]

    goal: [
        # 4.19647, 2.42183, 2.08445,
        4.,
        5.,
        2., #p
        0,
        0,
        0,
        1, # quat
        0,
        0,
        0, # vel
        0,
        0,
        0, #ang vel
      ]
