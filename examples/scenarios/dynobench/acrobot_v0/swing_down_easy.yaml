name: acrobot_v0-swing_down_easy
environment:
  min: [-2.5, -2.5] # what to use here?
  max: [2.5, 2.5]
  obstacles: []
robots:
  - type: acrobot_v0
    start: [1.55, 0, 0, 0]
    goal: [0, 0, 0, 0]
