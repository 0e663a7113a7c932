name: quad2d_v0-column
environment:
  min: [0., 0.]
  max: [6., 5.]
  obstacles:
    - type: box
      center: [3, 1]
      size: [.4, 4]
robots:
  - type: quad2d_v0
    start: [2., 1., 0., 0., 0., 0.] # x,y,theta,v,w
    goal: [4., 1., 0., 0., 0., 0] # x,y,theta,v,w
