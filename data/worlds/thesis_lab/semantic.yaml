# errand world: semantic layers (docs/world-format.md)
version: 1
name: thesis_lab
rooms:
  - id: kitchen
    name: kitchen
    category: kitchen
    outline: [[0, 0], [4, 0], [4, 3.5], [0, 3.5]]
  - id: office
    name: office
    category: office
    outline: [[4, 0], [8, 0], [8, 3.5], [4, 3.5]]
doors:
  - id: door_kitchen_office
    name: door between kitchen and office
    category: doorway
    rooms: [kitchen, office]
    passage: [[4, 1.96], [4, 2.86]]
    open: true
locations:
  - id: table
    name: table
    category: table
    room: kitchen
    footprint: [[0.1, 0.1], [1.3, 0.1], [1.3, 0.8], [0.1, 0.8]]
    placeable: true
    volumes: [on]
  - id: kitchen_counter
    name: kitchen counter
    category: counter
    room: kitchen
    footprint: [[0.1, 1.6], [0.75, 1.6], [0.75, 3.4], [0.1, 3.4]]
    placeable: true
    volumes: [on]
  - id: desk
    name: desk
    category: desk
    room: office
    footprint: [[4.1, 0.1], [5.3, 0.1], [5.3, 0.75], [4.1, 0.75]]
    placeable: true
    volumes: [on]
  - id: entrance
    name: entrance
    category: doorway
    footprint: [[1.5499999999999998, 3.4], [2.45, 3.4], [2.45, 3.6], [1.5499999999999998, 3.6]]
    placeable: false
    volumes: []
  - id: exit
    name: exit
    category: doorway
    footprint: [[7.9, 1.3], [8.1, 1.3], [8.1, 2.2], [7.9, 2.2]]
    placeable: false
    volumes: []
objects:
  - id: juice
    name: juice
    category: drink
    size: [0.093, 0.07200000000000001, 0.237]
    weight: 0.833
    on: kitchen_counter
    position: [0.425, 2.5]
  - id: pringles
    name: pringles
    category: food
    size: [0.233, 0.095, 0.166]
    weight: 0.146
    on: table
    position: [0.7, 0.45]
people:
  - id: carmen
    name: Carmen
    category: person
    pose: standing
    gesture: pointing_right
    clothing:
      - {color: red, garment: shirt}
    position: [1.125, 1.625, 2.246]
    at: kitchen_counter
  - id: susi
    name: Susi
    category: person
    pose: sitting
    gesture: pointing_left
    clothing:
      - {color: yellow, garment: coat}
    position: [5.625, 0.375, 3.088]
    at: desk
  - id: viktor
    name: Viktor
    category: person
    pose: sitting
    gesture: pointing_left
    clothing:
      - {color: blue, garment: blouse}
    position: [1.625, 0.375, 3.061]
    at: table
