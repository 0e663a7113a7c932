name: wall
environment:
  min: [0.0, 0.0]
  max: [5.0, 6.0]
  obstacles:
    - type: box
      center: [2.5, 2.5]
      # size: [0.2, 2.0]
      size: [0.2, 1.4]

robots:
  - type: unicycle1_v2
    start: [1.5, 2.5, 0] # x,y,theta
    goal: [4, 2.5, 0] # x,y,theta
