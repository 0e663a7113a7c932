name: quad2dpole_v0-obstacles
environment:
  #original
  min: [-2, -1]
  max: [2, 4]
  #for visualization
  # min: [-2, -1.5]
  # max: [3, 4]
  obstacles:
    - type: "box"
      size: [3, .2]
      center: [-1, 1]
robots:
  - type: quad2dpole_v0
    start: [0, 0, 0.0, .1, 0, 0, 0, 0]
    # goal: [0,0,0,0,0,0,0,0]
    goal: [0, 2, 0, 3.14, 0, 0, 0, 0]
