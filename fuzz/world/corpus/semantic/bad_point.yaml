rooms:
  - id: a
    outline: [[0, 0], [1]]
