# Bad input: a flow list that is never closed.
environment:
  min: [-10, -10
  max: [10, 10]
robots:
  - {type: unicycle2_v0, start: [0, 0, 0], goal: [1, 1, 0]}
