# Good input in the Dynobench layout, with keys rogue does not know (ignored) and a full-state goal.
name: bugtrap_like
environment:
  max: [6, 6]
  min: [0, 0]
  obstacles:
    - center: [3, 1]
      size: [2, 0.5]
      type: box
    - {center: [4, 3], size: [0.5, 4], type: box}
robots:
  - type: unicycle2_v0
    start: [1, 1, 0, 0, 0]
    goal: [5, 5, 1.57, 0, 0]
    notes: not a key rogue reads
meta: {author: someone, version: 3}
