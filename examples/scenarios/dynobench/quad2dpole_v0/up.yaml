name: quad2dpole_v0-up
environment:
  min: [-3, -3]
  max: [3, 5]
  obstacles: []
robots:
  - type: quad2dpole_v0
    start: [0, 0, 0.0, .0, 0, 0, 0, 0]
    # goal: [0,0,0,0,0,0,0,0]
    goal: [.6, 0, 0, 3.14, 0, 0, 0, 0]
