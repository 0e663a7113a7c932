name: unicycle1_v0-park
environment:
  min: [0.0, 0.0]
  max: [3.0, 1.2]
  obstacles:
    - type: box
      center: [0.3, 0.3]
      size: [0.5, 0.25]
    - type: box
      center: [1.1, 0.3]
      size: [0.5, 0.25]
    - type: box
      center: [2.7, 0.3]
      size: [0.5, 0.25]
robots:
  - type: unicycle1_v0
    start: [0.7, 0.8, 0] # x,y,theta
    goal: [1.9, 0.3, 0] # x,y,theta
