name: acrobot_v0-swing_up
environment:
  min: [-2.5, -2.5] # what to use here?
  max: [2.5, 2.5]
  obstacles: []
robots:
  - type: acrobot_v0
    start: [0, 0, 0, 0]
    goal: [3.1415926, 0, 0, 0]
