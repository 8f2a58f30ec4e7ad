categories:
  - {name: a}
  - {name: b, parents: [a], properties: {x: 1, y: 2.5, z: "s", w: [p, q], v: true}}
  - {name: c, parents: [b, a], synonyms: [see]}
