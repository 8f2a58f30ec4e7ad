version: 1
name: tiny flat
rooms:
  - id: kitchen
    synonyms: [cookery]
    outline: [[0, 0], [4, 0], [4, 3], [0, 3]]
  - id: hall
    name: entrance hall
    category: entrance_hall
    outline: [[4, 0], [6, 0], [6, 3], [4, 3]]
doors:
  - id: kitchen_door
    rooms: [kitchen, hall]
    passage: [4, 1.5]
    open: false
locations:
  - id: counter
    category: counter
    room: kitchen
    footprint: [[0, 0], [2, 0], [2, 0.6], [0, 0.6]]
    placeable: true
    volumes: [on]
objects:
  - id: cup
    category: cup
    size: [0.08, 0.08, 0.1]
    weight: 0.2
    on: counter
  - id: ball
    category: toy
    at: [1, 2]
people:
  - id: ann
    name: Ann
    pose: standing
    gesture: waving
    clothing:
      - {color: red, garment: t shirt}
    position: [3, 2]
    answers:
      what is your name: Ann
