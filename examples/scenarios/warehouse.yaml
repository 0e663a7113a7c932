# Warehouse: a hall of 24 m x 16 m (x in [-12, 12], y in [-8, 8]; the world bounds are the walls)
# with 10 shelves, each a box 1.4 m x 5.2 m with its long side along y, in two rows of five at
# x = -6, -2.4, 1.2, 4.8, 8.4, and 11 crates of 0.5 m x 0.5 m.
#
#   north row: shelves y in [0.8, 6]; the 2.2 m aisles between them (x in [-5.3, -3.1],
#              [-1.7, 0.5], [1.9, 4.1], [5.5, 7.7]; N1..N4 from west to east) are open at both
#              ends: to the north perimeter aisle y in [6, 8] (2 m) and to the main aisle.
#   main aisle: y in [-2.8, 0.8], 3.6 m wide, across the hall.
#   south row: shelves y in [-8, -2.8], backed against the south wall, so the aisles between them
#              (same x, S1..S4) are dead ends 5.2 m deep, open only to the main aisle.
#   loading area: x in [-12, -6.7], 5.3 m wide, west of the rows; east aisle x in [9.1, 12].
# Crates stand against a shelf side or end, a wall, or alone, and always leave at least 1.4 m of
# free width beside them: one in N1, N3, S2 and S4 (against a shelf side: 1.7 m left of the aisle),
# two at shelf ends and one alone in the main aisle (1.55 m on either side), three in the loading
# area and one against the east wall.
#
# Every query is a configuration [x, y, heading] at least 1 m from any obstacle and from the walls
# and collision free for the 0.9 x 0.6 m (treaded) and 0.9 x 0.5 m (car) footprints; no start sees
# its goal in a straight line, and each goal is reachable from its start by a disc of radius 0.6
# (more than the treaded body's bounding radius, 0.54); a disc of radius 0.7 reaches the whole
# hall (tests/test_scenario.cpp checks all of this).
name: warehouse
environment:
  min: [-12, -8]
  max: [12, 8]
  obstacles:
    # North row: y in [0.8, 6].
    - {type: box, center: [-6, 3.4], size: [1.4, 5.2]}
    - {type: box, center: [-2.4, 3.4], size: [1.4, 5.2]}
    - {type: box, center: [1.2, 3.4], size: [1.4, 5.2]}
    - {type: box, center: [4.8, 3.4], size: [1.4, 5.2]}
    - {type: box, center: [8.4, 3.4], size: [1.4, 5.2]}
    # South row: y in [-8, -2.8], against the south wall.
    - {type: box, center: [-6, -5.4], size: [1.4, 5.2]}
    - {type: box, center: [-2.4, -5.4], size: [1.4, 5.2]}
    - {type: box, center: [1.2, -5.4], size: [1.4, 5.2]}
    - {type: box, center: [4.8, -5.4], size: [1.4, 5.2]}
    - {type: box, center: [8.4, -5.4], size: [1.4, 5.2]}
    # Crates.
    - {type: box, center: [-5.05, 4], size: [0.5, 0.5]}      # N1, against the west shelf
    - {type: box, center: [3.85, 3], size: [0.5, 0.5]}       # N3, against the east shelf
    - {type: box, center: [-1.45, -5], size: [0.5, 0.5]}     # S2, against the west shelf
    - {type: box, center: [7.45, -7.75], size: [0.5, 0.5]}   # S4, in the back corner
    - {type: box, center: [-2.4, -2.55], size: [0.5, 0.5]}   # main aisle, at a south shelf's end
    - {type: box, center: [4.8, 0.55], size: [0.5, 0.5]}     # main aisle, at a north shelf's end
    - {type: box, center: [2, -1], size: [0.5, 0.5]}         # main aisle, alone
    - {type: box, center: [-9.5, 3], size: [0.5, 0.5]}       # loading area
    - {type: box, center: [-10, -2], size: [0.5, 0.5]}       # loading area
    - {type: box, center: [-8.5, -5.5], size: [0.5, 0.5]}    # loading area
    - {type: box, center: [11.75, -1], size: [0.5, 0.5]}     # east aisle, against the wall
robots:
  - type: treaded
    start: [-10, 0.5, 0]
    goal: [10.5, 5, 1.5707963267948966]
eps: 0.5
# Headings: 1.5707963267948966 = pi/2, 3.141592653589793 = pi.
queries:
  # loading area -> east aisle: across the hall, main aisle then north
  - {start: [-10, 0.5, 0], goal: [10.5, 5, 1.5707963267948966]}
  # N1 -> N4: out of one aisle (past the N1 crate), along the main or the perimeter aisle, into N4
  - {start: [-4.2, 2.5, 1.5707963267948966], goal: [6.6, 4.5, -1.5707963267948966]}
  # dead end S2 -> dead end S3: back out past the S2 crate, main aisle, drive in
  - {start: [-0.6, -6.5, 1.5707963267948966], goal: [3, -5.5, -1.5707963267948966]}
  # loading area, south-west corner -> north perimeter aisle
  - {start: [-10.5, -6.5, 0], goal: [0, 7, 3.141592653589793]}
  # east aisle, south -> loading area, north: across the hall
  - {start: [10.5, -6, 1.5707963267948966], goal: [-10, 5, 3.141592653589793]}
  # main aisle, facing the lone crate -> N3, past its crate
  - {start: [-0.5, -1, 0], goal: [3, 4.5, 1.5707963267948966]}
  # N4 -> dead end S1: across the main aisle, 7 m west
  - {start: [6.6, 2, -1.5707963267948966], goal: [-4.2, -6, 1.5707963267948966]}
  # dead end S4 (past its corner crate) -> N2
  - {start: [6.6, -5, -1.5707963267948966], goal: [-0.6, 3.5, 1.5707963267948966]}
