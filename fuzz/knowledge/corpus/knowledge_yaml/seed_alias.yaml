version: 1
categories:
  - &x {name: a, synonyms: [b]}
  - {name: d, parents: *x}
