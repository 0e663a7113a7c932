name: quadrotor_v0-recovery_with_obstacles
environment:
  min: [-2, -2, -2] # TODO: add position bounds as constraints?
  max: [2, 2, 3]
  obstacles:
    - type: box
      center: [.25, .25, 1.5]
      size: [1.5, 1.5, .3]
robots:
  - type: quad3d_v0
    # self.x0 = np.array([0., 0., 1.,
    #                     0., 0., 0.,
    #                     0.0436194, -0.9990482, 0., 0.,
    #                     0., 0., 0.],
    #                     dtype=np.float64)
    #
    # self.xf = np.array([0., 0.15 , 1.,
    #                     0., 0., 0.,
    #                     1., 0., 0., 0.,
    #                     0., 0., 0.], dtype=np.float64)
    start:
      [0.0, 0.0, 0.8, -0.9990482, 0., 0., 0.0436194, 0., 0., 0., 0., 0., 0.]
    goal: [0., 00, 2.5, 0., 0., 0., 1., 0., 0., 0., 0., 0., 0.]
