rooms:
  - id: a
    outline: [[0, 0], [2, 2], [2, 0], [0, 2]]
  - id: b
    outline: [[1, 1], [3, 1], [3, 3]]
doors:
  - id: d
    rooms: [a, b]
    passage: [2, 1]
