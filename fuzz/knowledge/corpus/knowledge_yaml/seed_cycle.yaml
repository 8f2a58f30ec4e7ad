categories:
  - name: a
    parents: [c]
  - name: c
    parents: [a]
