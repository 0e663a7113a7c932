name: quad2dpole_v0-move_with_up
environment:
  min: [-1, -1]
  max: [2, 2]
  obstacles: []
robots:
  - type: quad2dpole_v0
    start: [0, 0, 0, 3.14, 0, 0, 0, 0]
    goal: [1, 0, 0, 3.14, 0, 0, 0, 0]
