dynamics: "unicycle1"
max_vel: 0.5
min_vel: 0.25
max_angular_vel: 0.5
min_angular_vel: -0.5
size: [.5, .25]
distance_weights: [1, .5]
shape: "box"
dt: .1
