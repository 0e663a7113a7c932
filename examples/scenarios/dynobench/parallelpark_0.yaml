name: unicycle2_v0-parallelpark_0
environment:
  min: [0.0, -0.5]
  max: [3.0, 1.5]
  obstacles:
    - type: box
      center: [0.3, 0.2]
      size: [0.5, 0.25]
    - type: box
      center: [1.1, 0.2]
      size: [0.5, 0.25]
    - type: box
      center: [2.7, 0.2]
      size: [0.5, 0.25]
robots:
  - type: unicycle2_v0
    start: [0.7, 0.7, 0, 0, 0] # x,y,theta,v,w
    goal: [1.9, 0.2, 0, 0, 0] # x,y,theta,v,w
