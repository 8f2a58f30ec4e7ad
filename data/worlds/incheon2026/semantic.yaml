# errand world: semantic layers (docs/world-format.md)
version: 1
name: incheon2026
rooms:
  - id: bedroom
    name: bedroom
    category: bedroom
    outline: [[0, 0], [4, 0], [4, 5.5], [0, 5.5]]
  - id: kitchen
    name: kitchen
    category: kitchen
    outline: [[4, 0], [9.5, 0], [9.5, 5.5], [4, 5.5]]
  - id: laundry
    name: laundry
    category: laundry_room
    outline: [[0, 5.5], [4, 5.5], [4, 9], [0, 9]]
  - id: living_room
    name: living room
    category: living_room
    outline: [[4, 5.5], [9.5, 5.5], [9.5, 9], [4, 9]]
doors:
  - id: door_bedroom_kitchen
    name: door between bedroom and kitchen
    category: doorway
    rooms: [bedroom, kitchen]
    passage: [[4, 1.57], [4, 2.47]]
    open: true
  - id: door_kitchen_living_room
    name: door between kitchen and living room
    category: doorway
    rooms: [kitchen, living_room]
    passage: [[6.2, 5.5], [5.3, 5.5]]
    open: true
  - id: door_laundry_living_room
    name: door between laundry and living room
    category: doorway
    rooms: [laundry, living_room]
    passage: [[4, 6.67], [4, 7.57]]
    open: true
locations:
  - id: bed
    name: bed
    category: bed
    room: bedroom
    footprint: [[0.1, 0.1], [2.1, 0.1], [2.1, 1.5], [0.1, 1.5]]
    placeable: true
    volumes: [on]
  - id: bedside_table
    name: bedside table
    category: bedside_table
    room: bedroom
    footprint: [[3.45, 0.1], [3.9, 0.1], [3.9, 0.6], [3.45, 0.6]]
    placeable: true
    volumes: [on]
  - id: coat_rack
    name: coat rack
    category: coat_rack
    room: bedroom
    footprint: [[3.4, 4.9], [3.9, 4.9], [3.9, 5.4], [3.4, 5.4]]
    placeable: false
    volumes: []
  - id: cabinet
    name: cabinet
    category: cabinet
    room: kitchen
    footprint: [[4.1, 0.1], [5.1, 0.1], [5.1, 0.6], [4.1, 0.6]]
    placeable: true
    volumes: [on, in]
  - id: refrigerator
    name: refrigerator
    category: refrigerator
    room: kitchen
    footprint: [[8.7, 0.1], [9.4, 0.1], [9.4, 0.8], [8.7, 0.8]]
    placeable: false
    volumes: [in]
  - id: counter
    name: counter
    category: counter
    room: kitchen
    footprint: [[7.6, 4.75], [9.4, 4.75], [9.4, 5.4], [7.6, 5.4]]
    placeable: true
    volumes: [on]
  - id: sink
    name: sink
    category: sink
    room: kitchen
    footprint: [[4.1, 4.6], [4.7, 4.6], [4.7, 5.4], [4.1, 5.4]]
    placeable: false
    volumes: [in]
  - id: cooking_table
    name: cooking table
    category: table
    room: kitchen
    footprint: [[5.6, 0.1], [6.8, 0.1], [6.8, 0.8], [5.6, 0.8]]
    placeable: true
    volumes: [on]
  - id: dishwasher
    name: dishwasher
    category: dishwasher
    room: kitchen
    footprint: [[8.8, 1.3], [9.4, 1.3], [9.4, 1.9], [8.8, 1.9]]
    placeable: true
    volumes: [in]
  - id: kitchen_trash_bin
    name: kitchen trash bin
    category: trash_bin
    room: kitchen
    footprint: [[6.7, 5], [7.1, 5], [7.1, 5.4], [6.7, 5.4]]
    placeable: false
    volumes: [in]
  - id: dinner_table
    name: dinner table
    category: dining_table
    room: kitchen
    footprint: [[8.5, 2.4], [9.4, 2.4], [9.4, 4], [8.5, 4]]
    placeable: true
    volumes: [on]
  - id: laundry_table
    name: laundry table
    category: table
    room: laundry
    footprint: [[0.1, 5.6], [1.3, 5.6], [1.3, 6.3], [0.1, 6.3]]
    placeable: true
    volumes: [on]
  - id: washing_machine
    name: washing machine
    category: washing_machine
    room: laundry
    footprint: [[3.3, 5.6], [3.9, 5.6], [3.9, 6.2], [3.3, 6.2]]
    placeable: true
    volumes: [in]
  - id: shelf
    name: shelf
    category: shelf
    room: laundry
    footprint: [[2.9, 8.5], [3.9, 8.5], [3.9, 8.9], [2.9, 8.9]]
    placeable: true
    volumes: [on]
  - id: laundry_trash_bin
    name: laundry trash bin
    category: trash_bin
    room: laundry
    footprint: [[0.1, 8.5], [0.5, 8.5], [0.5, 8.9], [0.1, 8.9]]
    placeable: true
    volumes: [in]
  - id: tv_stand
    name: tv stand
    category: tv_stand
    room: living_room
    footprint: [[6.4, 5.6], [7.8, 5.6], [7.8, 6.05], [6.4, 6.05]]
    placeable: true
    volumes: [on]
  - id: sofa
    name: sofa
    category: sofa
    room: living_room
    footprint: [[8.5, 5.6], [9.4, 5.6], [9.4, 7.6], [8.5, 7.6]]
    placeable: true
    volumes: [on]
  - id: coffee_table
    name: coffee table
    category: coffee_table
    room: living_room
    footprint: [[8.4, 8.3], [9.4, 8.3], [9.4, 8.9], [8.4, 8.9]]
    placeable: true
    volumes: [on]
  - id: entrance
    name: entrance
    category: doorway
    footprint: [[-0.1, 2.3000000000000003], [0.1, 2.3000000000000003], [0.1, 3.2], [-0.1, 3.2]]
    placeable: false
    volumes: []
  - id: exit
    name: exit
    category: doorway
    footprint: [[1.5499999999999998, 8.9], [2.45, 8.9], [2.45, 9.1], [1.5499999999999998, 9.1]]
    placeable: false
    volumes: []
objects:
  - id: white_shirt
    name: white shirt
    category: fabric
    size: [0.382, 0.232, 0.079]
    weight: 0.247
    on: laundry_table
    position: [0.268, 5.95]
  - id: grey_shirt
    name: grey shirt
    category: fabric
    size: [0.444, 0.202, 0.077]
    weight: 0.355
    on: laundry_table
    position: [0.484, 5.95]
  - id: blue_shirt
    name: blue shirt
    category: fabric
    size: [0.41600000000000004, 0.28800000000000003, 0.06]
    weight: 0.435
    on: laundry_table
    position: [0.7, 5.95]
  - id: black_shirt
    name: black shirt
    category: fabric
    size: [0.302, 0.258, 0.051]
    weight: 0.305
    on: laundry_table
    position: [0.916, 5.95]
  - id: hand_towel
    name: hand towel
    category: fabric
    size: [0.41500000000000004, 0.253, 0.079]
    weight: 0.422
    on: laundry_table
    position: [1.132, 5.95]
  - id: rubiks_cube
    name: rubiks cube
    category: toy
    size: [0.201, 0.125, 0.1]
    weight: 0.152
    on: bed
    position: [1.1, 0.8]
  - id: pringles
    name: pringles
    category: snack
    size: [0.231, 0.069, 0.183]
    weight: 0.058
    on: shelf
    position: [3.175, 8.7]
  - id: seaweed
    name: seaweed
    category: snack
    size: [0.129, 0.074, 0.164]
    weight: 0.18
    on: shelf
    position: [3.625, 8.7]
  - id: apple
    name: apple
    category: fruit
    size: [0.082, 0.066, 0.077]
    weight: 0.185
    on: dinner_table
    position: [8.95, 2.6]
  - id: peach
    name: peach
    category: fruit
    size: [0.11800000000000001, 0.074, 0.056]
    weight: 0.123
    on: dinner_table
    position: [8.95, 2.84]
  - id: mangostane
    name: mangostane
    category: fruit
    size: [0.079, 0.068, 0.072]
    weight: 0.294
    on: dinner_table
    position: [8.95, 3.08]
  - id: lemon
    name: lemon
    category: fruit
    size: [0.114, 0.06, 0.081]
    weight: 0.083
    on: dinner_table
    position: [8.95, 3.32]
  - id: yellow_bellpepper
    name: yellow bellpepper
    category: fruit
    size: [0.097, 0.088, 0.066]
    weight: 0.186
    on: dinner_table
    position: [8.95, 3.56]
  - id: red_bellpepper
    name: red bellpepper
    category: fruit
    size: [0.111, 0.053, 0.053]
    weight: 0.076
    on: dinner_table
    position: [8.95, 3.8]
  - id: instant_noodles
    name: instant noodles
    category: food
    size: [0.135, 0.07100000000000001, 0.188]
    weight: 0.747
    on: coffee_table
    position: [8.675, 8.6]
  - id: cornflakes
    name: cornflakes
    category: food
    size: [0.179, 0.082, 0.107]
    weight: 0.346
    on: coffee_table
    position: [9.125, 8.6]
  - id: coke
    name: coke
    category: drink
    size: [0.082, 0.065, 0.306]
    weight: 1.427
    on: cabinet
    position: [4.24, 0.35]
  - id: red_bull
    name: red bull
    category: drink
    size: [0.089, 0.074, 0.293]
    weight: 0.379
    on: cabinet
    position: [4.42, 0.35]
  - id: milk
    name: milk
    category: drink
    size: [0.067, 0.067, 0.311]
    weight: 0.804
    on: cabinet
    position: [4.6, 0.35]
  - id: soju
    name: soju
    category: drink
    size: [0.08700000000000001, 0.085, 0.184]
    weight: 0.671
    on: cabinet
    position: [4.78, 0.35]
  - id: pepsi
    name: pepsi
    category: drink
    size: [0.084, 0.07200000000000001, 0.17]
    weight: 1.051
    on: cabinet
    position: [4.96, 0.35]
  - id: dishwasher_tab
    name: dishwasher tab
    category: cleaning_supply
    size: [0.171, 0.041, 0.155]
    weight: 0.786
    on: cooking_table
    position: [5.84, 0.45]
  - id: sponge
    name: sponge
    category: cleaning_supply
    size: [0.056, 0.048, 0.202]
    weight: 0.368
    on: cooking_table
    position: [6.2, 0.45]
  - id: toothpaste
    name: toothpaste
    category: cleaning_supply
    size: [0.105, 0.08600000000000001, 0.032]
    weight: 0.658
    on: cooking_table
    position: [6.56, 0.45]
  - id: cup
    name: cup
    category: dish
    size: [0.23800000000000002, 0.231, 0.091]
    weight: 0.239
    in: dishwasher
    position: [9.1, 1.375]
  - id: spoon
    name: spoon
    category: dish
    size: [0.1, 0.07, 0.094]
    weight: 0.093
    in: dishwasher
    position: [9.1, 1.465]
  - id: plate
    name: plate
    category: dish
    size: [0.22, 0.177, 0.087]
    weight: 0.254
    in: dishwasher
    position: [9.1, 1.555]
  - id: knife
    name: knife
    category: dish
    size: [0.203, 0.17300000000000001, 0.02]
    weight: 0.17
    in: dishwasher
    position: [9.1, 1.645]
  - id: fork
    name: fork
    category: dish
    size: [0.27, 0.112, 0.051]
    weight: 0.376
    in: dishwasher
    position: [9.1, 1.735]
  - id: bowl
    name: bowl
    category: dish
    size: [0.224, 0.185, 0.038]
    weight: 0.452
    in: dishwasher
    position: [9.1, 1.825]
people:
  - id: adel
    name: Adel
    category: person
    pose: standing
    clothing:
      - {color: pink, garment: blouse}
    position: [2.875, 5.125, 0.032]
    at: coat_rack
  - id: angel
    name: Angel
    category: person
    pose: lying
    gesture: pointing_right
    clothing:
      - {color: purple, garment: jacket}
    position: [5.625, 1.125, -0.865]
    at: cooking_table
  - id: axel
    name: Axel
    category: person
    pose: lying
    gesture: raising_right_arm
    clothing:
      - {color: gray, garment: shirt}
    position: [2.875, 5.625, 0.363]
    at: washing_machine
  - id: charlie
    name: Charlie
    category: person
    pose: lying
    gesture: pointing_right
    clothing:
      - {color: red, garment: jacket}
    position: [8.125, 5.875, 0.721]
    at: sofa
  - id: jane
    name: Jane
    category: person
    pose: sitting
    clothing:
      - {color: pink, garment: sweater}
    position: [0.375, 1.875, -0.977]
    at: bed
  - id: jules
    name: Jules
    category: person
    pose: lying
    gesture: waving
    clothing:
      - {color: blue, garment: shirt}
    position: [6.625, 1.125, -2.133]
    at: cooking_table
  - id: morgan
    name: Morgan
    category: person
    pose: standing
    gesture: pointing_left
    clothing:
      - {color: yellow, garment: blouse}
    position: [3.125, 8.125, 1.125]
    at: shelf
  - id: paris
    name: Paris
    category: person
    pose: sitting
    gesture: pointing_right
    clothing:
      - {color: blue, garment: blouse}
    position: [8.125, 6.875, -0.322]
    at: sofa
  - id: robin
    name: Robin
    category: person
    pose: standing
    gesture: raising_left_arm
    clothing:
      - {color: blue, garment: shirt}
    position: [1.375, 1.875, -1.821]
    at: bed
  - id: simone
    name: Simone
    category: person
    pose: standing
    gesture: pointing_right
    clothing:
      - {color: gray, garment: coat}
    position: [6.375, 5.125, 0.142]
    at: kitchen_trash_bin
