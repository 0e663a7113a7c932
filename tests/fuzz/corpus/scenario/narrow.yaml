# Narrow: a 20 m x 20 m world crossed by four walls, 2 m thick, centred at x = -6, -2, 2, 6.
# Each wall spans y in [-8, 8] and has exactly one 2 m gap, at a different height per wall:
#   wall x = -6: gap y in [ 2,  4] (centre  3)
#   wall x = -2: gap y in [-2,  0] (centre -1)
#   wall x =  2: gap y in [ 0,  2] (centre  1)
#   wall x =  6: gap y in [-4, -2] (centre -3)
# so every wall is two boxes. The strips |y| > 8 stay open: there are routes around the walls, but
# the gaps are close enough to the middle that the shortest plans thread every gap (query 0: about
# 24 m through the gaps against about 35 m around). Free corridors between walls are 2 m wide
# (x in [-5, -3], [-1, 1], [3, 5]); the outer regions are 3 m wide (x in [-10, -7] and [7, 10]).
#
# Every query is a configuration [x, y, heading] at least 1 m from any wall and collision free for
# the 0.9 x 0.6 m and 0.5 x 0.25 m rectangle footprints (tests/test_scenario.cpp checks this).
name: narrow
environment:
  min: [-10, -10]
  max: [10, 10]
  obstacles:
    - {type: box, center: [-6, -3.0], size: [2, 10]}   # wall x = -6, below its gap: y in [-8, 2]
    - {type: box, center: [-6, 6.0], size: [2, 4]}     # wall x = -6, above its gap: y in [4, 8]
    - {type: box, center: [-2, -5.0], size: [2, 6]}    # wall x = -2, below its gap: y in [-8, -2]
    - {type: box, center: [-2, 4.0], size: [2, 8]}     # wall x = -2, above its gap: y in [0, 8]
    - {type: box, center: [2, -4.0], size: [2, 8]}     # wall x = 2, below its gap: y in [-8, 0]
    - {type: box, center: [2, 5.0], size: [2, 6]}      # wall x = 2, above its gap: y in [2, 8]
    - {type: box, center: [6, -6.0], size: [2, 4]}     # wall x = 6, below its gap: y in [-8, -4]
    - {type: box, center: [6, 3.0], size: [2, 10]}     # wall x = 6, above its gap: y in [-2, 8]
robots:
  - type: treaded
    start: [-8.5, 0, 0]
    goal: [8.5, 0, 0]
eps: 0.5
# Headings: 1.5707963267948966 = pi/2, 3.141592653589793 = pi.
queries:
  - {start: [-8.5, 0, 0], goal: [8.5, 0, 0]}                                       # 4 walls
  - {start: [-8.5, -6, 1.5707963267948966], goal: [0, 0, 0]}                       # 2 walls
  - {start: [-4, 0, 0], goal: [4, 0, 3.141592653589793]}                           # 2 walls
  - {start: [8.5, 5, 3.141592653589793], goal: [-8.5, -5, 3.141592653589793]}      # 4 walls
  - {start: [0, -6, 1.5707963267948966], goal: [8.5, 6, 0]}                        # 2 walls
  - {start: [-4, 6, -1.5707963267948966], goal: [0, -6, 0]}                        # 1 wall
  - {start: [4, -2, 0], goal: [8.5, -2, 0]}                                        # 1 wall
  - {start: [-8.5, 9, 0], goal: [8.5, -9, 0]}                                      # 4 walls (or around)
