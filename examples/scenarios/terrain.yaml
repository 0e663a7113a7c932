# Terrain (MuJoCo, MuSHR-like car): 20 x 20 m of smooth hills, a heightfield (terrain.bin) made of
# a seeded sum of Gaussians by tools/make_mujoco_scenes.py: heights 0 to 2 m, the steepest slope
# 0.388 (21 deg). Hills peak near (-4.5, 7.5) and (0, -6.5) (2 m) and (6, 2) (1.7 m); the low
# ground is the south-west and south-east corners. There are no obstacles: the heightfield is
# ground (contact allowed), and `environment` keeps the car's root 1 m inside the field's edges.
# The car climbs the steepest slope (from (6, -6.4) heading west) at throttle 1 at about 0.7 m/s.
#
# Starts and goals [x, y, heading] are on hill tops, saddles and valley floors where the slope is
# at most 0.1 (most below 0.06), with the car resting on the ground under it (checked in MuJoCo:
# placed with its root 0.04937 m above the ground height under it, no obstacle contact, and it
# moves at most 0.06 m in 2 s at zero controls: the throttle servo brakes but does not hold, so
# on a slope s the car creeps downhill at about 0.57 s m/s).
name: terrain
mujoco_model: mujoco/terrain.xml
environment:
  min: [-9, -9]
  max: [9, 9]
robots:
  - type: mushr
    start: [-8.5, -8.5, 0]
    goal: [-4.8, 7.2, 1.5707963267948966]
eps: 0.5
# A 2 m roadmap grid: the scene is 18 x 18 m, and a 1 m grid (1296 milestones) takes minutes.
roadmap: {spacing: 2}
# Headings: 1.5707963267948966 = pi/2, 3.141592653589793 = pi.
queries:
  - {start: [-8.5, -8.5, 0], goal: [-4.8, 7.2, 1.5707963267948966]}
  - {start: [8.5, -8.5, 1.5707963267948966], goal: [5.8, 1.8, 3.141592653589793]}
  - {start: [-1.6, -0.4, 0], goal: [2.6, -0.6, 0]}
  - {start: [0.4, -6.2, 3.141592653589793], goal: [-8.5, -8.5, 3.141592653589793]}
  - {start: [3, 8.5, 0], goal: [0.4, -6.2, -1.5707963267948966]}
  - {start: [5.8, 1.8, 1.5707963267948966], goal: [-1.6, -0.4, 3.141592653589793]}
  - {start: [-4.8, 7.2, 0], goal: [8.5, -8.5, 0]}
  - {start: [2.6, -0.6, 1.5707963267948966], goal: [3, 8.5, 3.141592653589793]}
