# Bad input: environment.obstacles[3].size has 3 numbers.
environment:
  min: [-10, -10]
  max: [10, 10]
  obstacles:
    - {type: box, center: [0, 0], size: [1, 1]}
    - {type: box, center: [2, 0], size: [1, 1]}
    - {type: box, center: [4, 0], size: [1, 1]}
    - {type: box, center: [6, 0], size: [1, 1, 1]}
robots:
  - {type: unicycle2_v0, start: [-8, 0, 0], goal: [8, 8, 0]}
