# Bad input: no environment key.
robots:
  - {type: unicycle2_v0, start: [-8, 0, 0], goal: [8, 8, 0]}
