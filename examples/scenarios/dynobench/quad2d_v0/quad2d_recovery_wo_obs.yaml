name: quad2d-recovery
environment:
  min: [-1, -2]
  max: [2, 3]
  obstacles: []
robots:
  - type: quad2d_v0
    start: [0., 1., 3.14, 0., 0., 0.] # x,y,theta,v,w
    goal: [1., 1., 0., 0., 0., 0] # x,y,theta,v,w
