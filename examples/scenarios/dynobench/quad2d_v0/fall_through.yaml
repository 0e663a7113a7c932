name: fall_through-quad2d_v0
environment:
  min: [0.0, 0.0]
  max: [6, 6]
  obstacles:
    # difficult:
    - type: box
      center: [1, 3]
      size: [3.4, .3]
    - type: box
      center: [5, 3]
      size: [3.4, .3]

    # easy:
    # - type: box
    #   center: [1, 3]
    #   size: [3.2,.3]
    # - type: box
    #   center: [5, 3]
    #   size: [3.2,.3]

    # - type: box
    #   center: [5, 3]
    #   size: [.4,.4]
    # - type: box
    #   center: [3, 2]
    #   size: [.4,.4]
    # - type: box
    #   center: [1, 3]
    #   size: [.4,.4]
robots:
  - type: quad2d_v0
    start: [1., 4, 0., 0., 0., 0.] # x,y,theta,v,w
    goal: [4., 1., 0., 0., 0., 0] # x,y,theta,v,w
    # goal: [3,3.,1.57,0.,0., 0] # x,y,theta,v,w
