name: acrobot_v0-swing_down
environment:
  min: [-2.5, -2.5] # what to use here?
  max: [2.5, 2.5]
  obstacles: []
robots:
  - type: acrobot_v0
    start: [3.141593, 0, 0, 0]
    goal: [0, 0, 0, 0]
