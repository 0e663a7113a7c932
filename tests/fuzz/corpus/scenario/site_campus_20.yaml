name: campus-20x20-seed3
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [5.2445, 5.433], size: [5.313, 5.69]}
    - {type: box, center: [5.245, 14.1825], size: [5.434, 6.579]}
    - {type: box, center: [13.9945, 5.433], size: [6.993, 5.848]}
    - {type: box, center: [13.9945, 14.183], size: [6.389, 6.012]}
robots:
  - type: treaded
eps: 0.5
queries:
  - {start: [9.081, 12.795, 0], goal: [18.627, 1.951, 1.5707963267948966]}
  - {start: [9.123, 13.811, -1.5707963267948966], goal: [1.175, 1.321, 1.5707963267948966]}
