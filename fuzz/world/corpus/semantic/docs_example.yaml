version: 1
name: tiny flat

rooms:
  - id: kitchen
    name: kitchen
    synonyms: [cookery]
    category: kitchen                 # default: room
    outline: [[0, 0], [4, 0], [4, 3], [0, 3]]
  - id: living_room
    name: living room
    category: living_room
    outline: [[4, 0], [9, 0], [9, 3], [6, 3], [6, 5], [4, 5]]   # any simple polygon

doors:
  - id: kitchen_door
    name: kitchen door
    rooms: [kitchen, living_room]
    passage: [[4, 1], [4, 2]]         # a segment, or one point [4, 1.5], on the shared wall
    open: true                        # default: true

locations:
  - id: counter
    name: counter
    category: counter
    room: kitchen
    footprint: [[0, 0], [2, 0], [2, 0.6], [0, 0.6]]
    placeable: true                   # objects may be put on it; default: false
    volumes: [on]                     # on, in: where it holds objects
  - id: refrigerator
    synonyms: [fridge]
    category: refrigerator
    room: kitchen
    footprint: [[3, 2.2], [3.8, 2.2], [3.8, 3], [3, 3]]
    volumes: [in]
  - id: sofa
    category: sofa
    room: living_room
    footprint: [[5, 0.5], [7, 0.5], [7, 1.5], [5, 1.5]]
    placeable: true
    volumes: [on]
  - id: entrance
    category: doorway                 # a door of the home: may stand outside every room
    footprint: [[9, 1.5]]             # a single point is a point location

objects:
  - id: cola_1
    name: cola
    category: cola
    size: [0.07, 0.07, 0.12]          # length, width, height in metres
    weight: 0.35                      # kilograms
    on: counter                       # or in: LOCATION, or at: [x, y]
    position: [0.5, 0.3]              # optional with on/in
  - id: ball
    category: toy
    at: [7, 1]

people:
  - id: jane
    name: Jane
    pose: sitting                     # knowledge-base pose
    gesture: waving                   # knowledge-base gesture
    clothing:
      - {color: white, garment: shirt}
    position: [6, 1, 1.57]            # x, y and optionally yaw
    at: sofa                          # optional: the location they are at
    answers:                          # optional: what they answer when asked
      what is your favorite drink: cola
