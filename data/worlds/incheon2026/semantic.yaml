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
    passage: [[4, 1.5707295269496866], [4, 2.4707295269496865]]
    open: true
  - id: door_kitchen_living_room
    name: door between kitchen and living room
    category: doorway
    rooms: [kitchen, living_room]
    passage: [[6.200411540748162, 5.5], [5.300411540748161, 5.5]]
    open: true
  - id: door_laundry_living_room
    name: door between laundry and living room
    category: doorway
    rooms: [laundry, living_room]
    passage: [[4, 6.665799036670316], [4, 7.565799036670316]]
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
    footprint: [[8.7, 0.1], [9.4, 0.1], [9.4, 0.7999999999999999], [8.7, 0.7999999999999999]]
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
    footprint: [[5.6000000000000005, 0.1], [6.800000000000001, 0.1], [6.800000000000001, 0.7999999999999999], [5.6000000000000005, 0.7999999999999999]]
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
    footprint: [[6.699999999999999, 5], [7.1, 5], [7.1, 5.4], [6.699999999999999, 5.4]]
    placeable: false
    volumes: [in]
  - id: dinner_table
    name: dinner table
    category: dining_table
    room: kitchen
    footprint: [[8.5, 2.400000000000001], [9.4, 2.400000000000001], [9.4, 4.000000000000001], [8.5, 4.000000000000001]]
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
    footprint: [[6.500000000000001, 5.6], [7.9, 5.6], [7.9, 6.05], [6.500000000000001, 6.05]]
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
    position: [0.268, 5.949999999999999]
  - id: grey_shirt
    name: grey shirt
    category: fabric
    size: [0.444, 0.202, 0.077]
    weight: 0.355
    on: laundry_table
    position: [0.48400000000000004, 5.949999999999999]
  - id: blue_shirt
    name: blue shirt
    category: fabric
    size: [0.41600000000000004, 0.28800000000000003, 0.06]
    weight: 0.435
    on: laundry_table
    position: [0.7000000000000001, 5.949999999999999]
  - id: black_shirt
    name: black shirt
    category: fabric
    size: [0.302, 0.258, 0.051000000000000004]
    weight: 0.305
    on: laundry_table
    position: [0.916, 5.949999999999999]
  - id: hand_towel
    name: hand towel
    category: fabric
    size: [0.41500000000000004, 0.253, 0.079]
    weight: 0.422
    on: laundry_table
    position: [1.1320000000000001, 5.949999999999999]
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
    position: [8.95, 2.600000000000001]
  - id: peach
    name: peach
    category: fruit
    size: [0.11800000000000001, 0.074, 0.056]
    weight: 0.123
    on: dinner_table
    position: [8.95, 2.840000000000001]
  - id: mangostane
    name: mangostane
    category: fruit
    size: [0.079, 0.068, 0.07200000000000001]
    weight: 0.294
    on: dinner_table
    position: [8.95, 3.080000000000001]
  - id: lemon
    name: lemon
    category: fruit
    size: [0.114, 0.06, 0.081]
    weight: 0.083
    on: dinner_table
    position: [8.95, 3.320000000000001]
  - id: yellow_bellpepper
    name: yellow bellpepper
    category: fruit
    size: [0.097, 0.088, 0.066]
    weight: 0.186
    on: dinner_table
    position: [8.95, 3.560000000000001]
  - id: red_bellpepper
    name: red bellpepper
    category: fruit
    size: [0.111, 0.053, 0.053]
    weight: 0.076
    on: dinner_table
    position: [8.95, 3.800000000000001]
  - id: instant_noodles
    name: instant noodles
    category: food
    size: [0.135, 0.07100000000000001, 0.188]
    weight: 0.747
    on: coffee_table
    position: [8.675, 8.600000000000001]
  - id: cornflakes
    name: cornflakes
    category: food
    size: [0.179, 0.082, 0.107]
    weight: 0.34600000000000003
    on: coffee_table
    position: [9.125, 8.600000000000001]
  - id: coke
    name: coke
    category: drink
    size: [0.082, 0.065, 0.306]
    weight: 1.427
    on: cabinet
    position: [4.239999999999999, 0.35]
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
    position: [4.779999999999999, 0.35]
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
    position: [5.840000000000001, 0.44999999999999996]
  - id: sponge
    name: sponge
    category: cleaning_supply
    size: [0.056, 0.048, 0.202]
    weight: 0.368
    on: cooking_table
    position: [6.200000000000001, 0.44999999999999996]
  - id: toothpaste
    name: toothpaste
    category: cleaning_supply
    size: [0.105, 0.08600000000000001, 0.032]
    weight: 0.658
    on: cooking_table
    position: [6.560000000000001, 0.44999999999999996]
  - id: cup
    name: cup
    category: dish
    size: [0.23800000000000002, 0.231, 0.091]
    weight: 0.23900000000000002
    in: dishwasher
    position: [9.100000000000001, 1.375]
  - id: spoon
    name: spoon
    category: dish
    size: [0.1, 0.07, 0.094]
    weight: 0.093
    in: dishwasher
    position: [9.100000000000001, 1.465]
  - id: plate
    name: plate
    category: dish
    size: [0.22, 0.177, 0.08700000000000001]
    weight: 0.254
    in: dishwasher
    position: [9.100000000000001, 1.5550000000000002]
  - id: knife
    name: knife
    category: dish
    size: [0.203, 0.17300000000000001, 0.02]
    weight: 0.17
    in: dishwasher
    position: [9.100000000000001, 1.645]
  - id: fork
    name: fork
    category: dish
    size: [0.27, 0.112, 0.051000000000000004]
    weight: 0.376
    in: dishwasher
    position: [9.100000000000001, 1.735]
  - id: bowl
    name: bowl
    category: dish
    size: [0.224, 0.185, 0.038]
    weight: 0.452
    in: dishwasher
    position: [9.100000000000001, 1.8250000000000002]
people:
  - id: adel
    name: Adel
    category: person
    pose: standing
    clothing:
      - {color: black, garment: blouse}
    position: [2.875, 5.125, 0.032]
    at: coat_rack
  - id: angel
    name: Angel
    category: person
    pose: lying
    gesture: pointing_right
    clothing:
      - {color: yellow, garment: jacket}
    position: [7.125, 0.375, 3.061]
    at: cooking_table
  - id: axel
    name: Axel
    category: person
    pose: lying
    gesture: raising_right_arm
    clothing:
      - {color: yellow, garment: shirt}
    position: [2.875, 5.625, 0.363]
    at: washing_machine
  - id: charlie
    name: Charlie
    category: person
    pose: lying
    gesture: pointing_right
    clothing:
      - {color: gold, garment: jacket}
    position: [8.125, 6.375, 0.266]
    at: sofa
  - id: jane
    name: Jane
    category: person
    pose: sitting
    clothing:
      - {color: brown, garment: sweater}
    position: [0.375, 1.875, -0.977]
    at: bed
  - id: jules
    name: Jules
    category: person
    pose: lying
    gesture: waving
    clothing:
      - {color: green, garment: shirt}
    position: [5.625, 1.125, -0.865]
    at: cooking_table
  - id: morgan
    name: Morgan
    category: person
    pose: standing
    gesture: pointing_left
    clothing:
      - {color: white, garment: trousers}
    position: [3.125, 8.125, 1.125]
    at: shelf
  - id: paris
    name: Paris
    category: person
    pose: sitting
    gesture: pointing_right
    clothing:
      - {color: beige, garment: blouse}
    position: [8.125, 7.375, -0.754]
    at: sofa
  - id: robin
    name: Robin
    category: person
    pose: standing
    gesture: raising_left_arm
    clothing:
      - {color: gray, garment: skirt}
    position: [1.375, 1.875, -1.821]
    at: bed
  - id: simone
    name: Simone
    category: person
    pose: standing
    gesture: pointing_right
    clothing:
      - {color: brown, garment: coat}
    position: [6.375, 5.125, 0.142]
    at: kitchen_trash_bin
