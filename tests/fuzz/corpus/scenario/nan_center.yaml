# Bad input: a NaN obstacle coordinate.
environment:
  min: [-10, -10]
  max: [10, 10]
  obstacles:
    - {type: box, center: [.nan, 0], size: [1, 1]}
robots:
  - {type: unicycle2_v0, start: [-8, 0, 0], goal: [8, 8, 0]}
