# Indoor: an office floor of 20 m x 13.5 m (x in [-10, 10], y in [-6.75, 6.75]; the world bounds
# are the outer walls) with 14 interior walls, each a box 0.15 m thick. Every door is a 1.5 m gap.
#
#   corridor: y in [-1.425, 1.425] (2.85 m wide), the full width of the floor, between the walls
#             y = 1.5 and y = -1.5; each of them is 4 boxes with 3 doors, one door per room.
#   north wing (y > 1.575), split by walls x = -3.5 and x = 3.5:
#     NW office  x in [-10, -3.575], door to the corridor at x in [-7.5, -6]
#     N meeting  x in [-3.425, 3.425], door to the corridor at x in [-0.75, 0.75], and a door
#                in wall x = 3.5 at y in [4.5, 6] into NE (that wall is 2 boxes)
#     NE office  x in [3.575, 10], door to the corridor at x in [6, 7.5]
#   south wing (y < -1.575), split by walls x = -4 and x = 3:
#     SW office  x in [-10, -4.075], door at x in [-7, -5.5]; a partition y = -3.75, x in
#                [-10, -7], makes a nook above it (y in [-3.675, -1.575]) and walls the SW
#                corner off from the door: from (-9, -5) the way out is east past x = -7, then
#                north.
#     S lab      x in [-3.925, 2.925], door at x in [-0.5, 1]
#     SE office  x in [3.075, 10], door at x in [5, 6.5]
# Boxes: 4 (wall y = 1.5) + 4 (wall y = -1.5) + 1 (x = -3.5) + 2 (x = 3.5) + 1 (x = -4) + 1 (x = 3)
# + 1 (the partition) = 14.
#
# Every query is a configuration [x, y, heading] at least 1 m from any wall and from the world
# bounds and collision free for the 0.9 x 0.6 m (treaded) and 0.9 x 0.5 m (car) footprints; no
# start sees its goal in a straight line, and each goal is reachable from its start by a disc of
# radius 0.6 (more than the treaded body's bounding radius, 0.54), but not by a disc of radius 0.8,
# which no door lets through: every query crosses at least one door (tests/test_scenario.cpp
# checks all of this).
name: indoor
environment:
  min: [-10, -6.75]
  max: [10, 6.75]
  obstacles:
    - {type: box, center: [-8.75, 1.5], size: [2.5, 0.15]}      # wall y = 1.5: x in [-10, -7.5]
    - {type: box, center: [-3.375, 1.5], size: [5.25, 0.15]}    # wall y = 1.5: x in [-6, -0.75]
    - {type: box, center: [3.375, 1.5], size: [5.25, 0.15]}     # wall y = 1.5: x in [0.75, 6]
    - {type: box, center: [8.75, 1.5], size: [2.5, 0.15]}       # wall y = 1.5: x in [7.5, 10]
    - {type: box, center: [-8.5, -1.5], size: [3, 0.15]}        # wall y = -1.5: x in [-10, -7]
    - {type: box, center: [-3, -1.5], size: [5, 0.15]}          # wall y = -1.5: x in [-5.5, -0.5]
    - {type: box, center: [3, -1.5], size: [4, 0.15]}           # wall y = -1.5: x in [1, 5]
    - {type: box, center: [8.25, -1.5], size: [3.5, 0.15]}      # wall y = -1.5: x in [6.5, 10]
    - {type: box, center: [-3.5, 4.125], size: [0.15, 5.25]}    # NW | N meeting: y in [1.5, 6.75]
    - {type: box, center: [3.5, 3], size: [0.15, 3]}            # N meeting | NE: y in [1.5, 4.5]
    - {type: box, center: [3.5, 6.375], size: [0.15, 0.75]}     # N meeting | NE: y in [6, 6.75]
    - {type: box, center: [-4, -4.125], size: [0.15, 5.25]}     # SW | S lab: y in [-6.75, -1.5]
    - {type: box, center: [3, -4.125], size: [0.15, 5.25]}      # S lab | SE: y in [-6.75, -1.5]
    - {type: box, center: [-8.5, -3.75], size: [3, 0.15]}       # SW partition: x in [-10, -7]
robots:
  - type: treaded
    start: [-9, -5, 1.5707963267948966]
    goal: [9, 5, 1.5707963267948966]
eps: 0.5
# Headings: 1.5707963267948966 = pi/2, 3.141592653589793 = pi.
queries:
  # SW -> NE, corner to corner: SW door, the corridor, NE door
  - {start: [-9, -5, 1.5707963267948966], goal: [9, 5, 1.5707963267948966]}
  # NW -> SE: NW door, the corridor, SE door
  - {start: [-7, 4.5, 0], goal: [7, -4.5, 0]}
  # N meeting -> NE: the inner door in wall x = 3.5 (or 2 doors and the corridor)
  - {start: [-2, 4, 3.141592653589793], goal: [8, 3, -1.5707963267948966]}
  # S lab -> the SW nook: S lab door, the corridor, SW door, round the partition
  - {start: [0.5, -5, 3.141592653589793], goal: [-8.5, -2.6, 3.141592653589793]}
  # corridor -> S lab: along the corridor, S lab door
  - {start: [-8.5, 0, 0], goal: [1.5, -5, 3.141592653589793]}
  # SE -> N meeting: SE door, the corridor, N meeting door (or NE door and the inner door)
  - {start: [8.5, -3, 1.5707963267948966], goal: [-1, 5.5, 3.141592653589793]}
