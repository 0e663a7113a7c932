name: quadrotor_0-recovery
environment:
  min: [-1, -1, -2] # TODO: add position bounds as constraints?
  max: [1, 2, 2]
  obstacles: []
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
      [0.0, 0.0, 1.0, -0.9990482, 0., 0., 0.0436194, 0., 0., 0., 0., 0., 0.]
    goal: [0., .8, 1., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0.]
