# Bad input: environment.min is not below environment.max on the y axis.
environment:
  min: [-10, 10]
  max: [10, 10]
robots:
  - {type: unicycle2_v0, start: [-8, 0, 0], goal: [8, 8, 0]}
