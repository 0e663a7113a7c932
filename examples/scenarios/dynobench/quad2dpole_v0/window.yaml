name: quad2dpole_v0-window
environment:
  min: [-1, 0]
  max: [5, 3.5]
  obstacles:
    # - type: box
    #   center: [2, 0]
    #   size: [.4,4]
    #
    # - type: box
    #   center: [2, 4]
    #   size: [.4,2]
    #

    - type: box
      center: [2, -0.5]
      size: [.4, 4.5]

    - type: box
      center: [2, 4]
      size: [.4, 2]

robots:
  - type: quad2dpole_v0
    # start: [0,0,0.0,.1,0,0,0,0]
    start: [0, 1, 0, 0., 0, 0, 0, 0]
    # goal: [0,0,0,0,0,0,0,0]
    goal: [3.5, 1, 0, 3.14, 0, 0, 0, 0]
