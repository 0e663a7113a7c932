# Bad input: an infinite world bound.
environment:
  min: [-10, -.inf]
  max: [10, 10]
robots:
  - {type: unicycle2_v0, start: [-8, 0, 0], goal: [8, 8, 0]}
