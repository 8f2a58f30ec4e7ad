# errand world: semantic layers (docs/world-format.md)
version: 1
name: oakridge_care_home
rooms:
  - id: reception
    name: reception
    category: room
    outline: [[0, 0], [4, 0], [4, 3.5], [0, 3.5]]
  - id: dining_hall
    name: dining hall
    category: room
    outline: [[4, 0], [8, 0], [8, 3.5], [4, 3.5]]
  - id: lounge
    name: lounge
    category: living_room
    outline: [[8, 0], [12, 0], [12, 3.5], [8, 3.5]]
  - id: therapy_room
    name: therapy room
    category: room
    outline: [[0, 3.5], [4, 3.5], [4, 7], [0, 7]]
  - id: pharmacy
    name: pharmacy
    category: room
    outline: [[4, 3.5], [8, 3.5], [8, 7], [4, 7]]
  - id: staff_room
    name: staff room
    category: room
    outline: [[8, 3.5], [12, 3.5], [12, 7], [8, 7]]
doors:
  - id: door_reception_therapy_room
    name: door between reception and therapy room
    category: doorway
    rooms: [reception, therapy_room]
    passage: [[2.5700000000000003, 3.5], [1.67, 3.5]]
    open: true
  - id: door_dining_hall_lounge
    name: door between dining hall and lounge
    category: doorway
    rooms: [dining_hall, lounge]
    passage: [[8, 0.83], [8, 1.73]]
    open: true
  - id: door_lounge_staff_room
    name: door between lounge and staff room
    category: doorway
    rooms: [lounge, staff_room]
    passage: [[10.17, 3.5], [9.27, 3.5]]
    open: true
  - id: door_therapy_room_pharmacy
    name: door between therapy room and pharmacy
    category: doorway
    rooms: [therapy_room, pharmacy]
    passage: [[4, 5.24], [4, 6.140000000000001]]
    open: true
  - id: door_pharmacy_staff_room
    name: door between pharmacy and staff room
    category: doorway
    rooms: [pharmacy, staff_room]
    passage: [[8, 5.05], [8, 5.95]]
    open: true
locations:
  - id: reception_desk
    name: reception desk
    category: desk
    room: reception
    footprint: [[0.1, 0.1], [1.3, 0.1], [1.3, 0.75], [0.1, 0.75]]
    placeable: true
    volumes: [on]
  - id: waiting_bench
    name: waiting bench
    category: bench
    room: reception
    footprint: [[3.45, 0.1], [3.9, 0.1], [3.9, 1.5], [3.45, 1.5]]
    placeable: true
    volumes: [on]
  - id: umbrella_stand
    name: umbrella stand
    category: other_furniture
    room: reception
    footprint: [[3.3, 2.9], [3.9, 2.9], [3.9, 3.4], [3.3, 3.4]]
    placeable: false
    volumes: []
  - id: serving_counter
    name: serving counter
    category: counter
    room: dining_hall
    footprint: [[4.1, 0.1], [5.9, 0.1], [5.9, 0.75], [4.1, 0.75]]
    placeable: true
    volumes: [on]
  - id: dining_table
    name: dining table
    category: dining_table
    room: dining_hall
    footprint: [[6.3, 2.5], [7.9, 2.5], [7.9, 3.4], [6.3, 3.4]]
    placeable: true
    volumes: [on]
  - id: tea_trolley
    name: tea trolley
    category: surface_artifact
    room: dining_hall
    footprint: [[4.8, 2.8], [5.8, 2.8], [5.8, 3.4], [4.8, 3.4]]
    placeable: true
    volumes: [on]
  - id: dining_hall_trash_bin
    name: dining hall trash bin
    category: trash_bin
    room: dining_hall
    footprint: [[4.1, 1.9], [4.5, 1.9], [4.5, 2.3], [4.1, 2.3]]
    placeable: false
    volumes: [in]
  - id: armchair
    name: armchair
    category: armchair
    room: lounge
    footprint: [[9, 0.1], [9.9, 0.1], [9.9, 0.95], [9, 0.95]]
    placeable: true
    volumes: [on]
  - id: bookcase
    name: bookcase
    category: bookshelf
    room: lounge
    footprint: [[11.55, 0.1], [11.9, 0.1], [11.9, 1.1], [11.55, 1.1]]
    placeable: true
    volumes: [on]
  - id: piano
    name: piano
    category: other_furniture
    room: lounge
    footprint: [[11.3, 2.9], [11.9, 2.9], [11.9, 3.4], [11.3, 3.4]]
    placeable: false
    volumes: []
  - id: card_table
    name: card table
    category: table
    room: lounge
    footprint: [[8.1, 2.2], [8.8, 2.2], [8.8, 3.4], [8.1, 3.4]]
    placeable: true
    volumes: [on]
  - id: massage_table
    name: massage table
    category: table
    room: therapy_room
    footprint: [[0.1, 3.6], [1.3, 3.6], [1.3, 4.3], [0.1, 4.3]]
    placeable: true
    volumes: [on]
  - id: exercise_mat
    name: exercise mat
    category: surface_artifact
    room: therapy_room
    footprint: [[3.3, 3.6], [3.9, 3.6], [3.9, 4.6], [3.3, 4.6]]
    placeable: true
    volumes: [on]
  - id: pill_cabinet
    name: pill cabinet
    category: cabinet
    room: pharmacy
    footprint: [[4.1, 3.6], [5.1, 3.6], [5.1, 4.1], [4.1, 4.1]]
    placeable: true
    volumes: [on, in]
  - id: pharmacy_counter
    name: pharmacy counter
    category: counter
    room: pharmacy
    footprint: [[6.1, 6.25], [7.9, 6.25], [7.9, 6.9], [6.1, 6.9]]
    placeable: true
    volumes: [on]
  - id: staff_locker
    name: staff locker
    category: surface_artifact
    room: staff_room
    footprint: [[10.4, 3.6], [11.4, 3.6], [11.4, 4.2], [10.4, 4.2]]
    placeable: true
    volumes: [on]
  - id: staff_fridge
    name: staff fridge
    category: refrigerator
    room: staff_room
    footprint: [[11.2, 4.7], [11.9, 4.7], [11.9, 5.4], [11.2, 5.4]]
    placeable: false
    volumes: [in]
  - id: entrance
    name: entrance
    category: doorway
    footprint: [[-0.1, 1.2999999999999998], [0.1, 1.2999999999999998], [0.1, 2.2], [-0.1, 2.2]]
    placeable: false
    volumes: []
  - id: exit
    name: exit
    category: doorway
    footprint: [[1.5499999999999998, 6.9], [2.45, 6.9], [2.45, 7.1], [1.5499999999999998, 7.1]]
    placeable: false
    volumes: []
objects:
  - id: pill_bottle
    name: pill bottle
    category: medicine
    size: [0.108, 0.067, 0.041]
    weight: 0.19
    on: pill_cabinet
    position: [4.24, 3.85]
  - id: cough_syrup
    name: cough syrup
    category: medicine
    size: [0.073, 0.042, 0.13]
    weight: 0.088
    on: pill_cabinet
    position: [4.42, 3.85]
  - id: vitamin_box
    name: vitamin box
    category: medicine
    size: [0.077, 0.062, 0.131]
    weight: 0.217
    on: pill_cabinet
    position: [4.6, 3.85]
  - id: eye_drops
    name: eye drops
    category: medicine
    size: [0.08600000000000001, 0.067, 0.098]
    weight: 0.108
    on: pill_cabinet
    position: [4.78, 3.85]
  - id: bandage_roll
    name: bandage roll
    category: medicine
    size: [0.098, 0.035, 0.148]
    weight: 0.139
    on: pill_cabinet
    position: [4.96, 3.85]
  - id: orange_juice
    name: orange juice
    category: beverage
    size: [0.074, 0.073, 0.261]
    weight: 1.158
    on: dining_table
    position: [6.5, 2.95]
  - id: green_tea
    name: green tea
    category: beverage
    size: [0.097, 0.082, 0.27]
    weight: 1.476
    on: dining_table
    position: [6.74, 2.95]
  - id: water_bottle
    name: water bottle
    category: beverage
    size: [0.099, 0.079, 0.232]
    weight: 1.123
    on: dining_table
    position: [6.98, 2.95]
  - id: soda_can
    name: soda can
    category: beverage
    size: [0.073, 0.064, 0.239]
    weight: 1.302
    on: dining_table
    position: [7.22, 2.95]
  - id: hot_cocoa
    name: hot cocoa
    category: beverage
    size: [0.096, 0.082, 0.204]
    weight: 0.476
    on: dining_table
    position: [7.46, 2.95]
  - id: pudding_cup
    name: pudding cup
    category: dessert
    size: [0.19, 0.125, 0.096]
    weight: 0.244
    on: serving_counter
    position: [4.352, 0.425]
  - id: brownie
    name: brownie
    category: dessert
    size: [0.186, 0.116, 0.059]
    weight: 0.415
    on: serving_counter
    position: [4.676, 0.425]
  - id: cheesecake
    name: cheesecake
    category: dessert
    size: [0.088, 0.085, 0.061]
    weight: 0.511
    on: serving_counter
    position: [5, 0.425]
  - id: jelly
    name: jelly
    category: dessert
    size: [0.188, 0.188, 0.033]
    weight: 0.216
    on: serving_counter
    position: [5.324, 0.425]
  - id: crossword_book
    name: crossword book
    category: book
    size: [0.224, 0.188, 0.048]
    weight: 0.759
    on: bookcase
    position: [11.725, 0.263]
  - id: novel
    name: novel
    category: book
    size: [0.278, 0.121, 0.039]
    weight: 1.228
    on: bookcase
    position: [11.725, 0.488]
  - id: photo_album
    name: photo album
    category: book
    size: [0.199, 0.197, 0.018]
    weight: 0.795
    on: bookcase
    position: [11.725, 0.713]
  - id: atlas
    name: atlas
    category: book
    size: [0.266, 0.217, 0.054]
    weight: 0.907
    on: bookcase
    position: [11.725, 0.938]
  - id: pillowcase
    name: pillowcase
    category: linen
    size: [0.43, 0.372, 0.09]
    weight: 0.535
    on: massage_table
    position: [0.295, 3.95]
  - id: bath_towel
    name: bath towel
    category: linen
    size: [0.539, 0.315, 0.047]
    weight: 0.288
    on: massage_table
    position: [0.565, 3.95]
  - id: blanket
    name: blanket
    category: linen
    size: [0.503, 0.398, 0.106]
    weight: 0.274
    on: massage_table
    position: [0.835, 3.95]
  - id: napkin
    name: napkin
    category: linen
    size: [0.494, 0.333, 0.03]
    weight: 0.19
    on: massage_table
    position: [1.105, 3.95]
  - id: notepad
    name: notepad
    category: stationery
    size: [0.101, 0.07, 0.039]
    weight: 0.246
    on: staff_locker
    position: [10.525, 3.9]
  - id: ballpoint_pen
    name: ballpoint pen
    category: stationery
    size: [0.078, 0.015, 0.012]
    weight: 0.139
    on: dining_table
    position: [7.7, 2.95]
  - id: envelope
    name: envelope
    category: stationery
    size: [0.14300000000000002, 0.058, 0.039]
    weight: 0.067
    on: staff_locker
    position: [10.675, 3.9]
  - id: stapler
    name: stapler
    category: stationery
    size: [0.069, 0.063, 0.049]
    weight: 0.061
    on: serving_counter
    position: [5.648, 0.425]
  - id: sticky_notes
    name: sticky notes
    category: stationery
    size: [0.132, 0.073, 0.011]
    weight: 0.238
    on: pharmacy_counter
    position: [7, 6.575]
  - id: hand_soap
    name: hand soap
    category: toiletry
    size: [0.149, 0.021, 0.058]
    weight: 0.358
    on: staff_locker
    position: [10.825, 3.9]
  - id: shampoo
    name: shampoo
    category: toiletry
    size: [0.177, 0.036000000000000004, 0.22]
    weight: 0.049
    on: staff_locker
    position: [10.975, 3.9]
  - id: hairbrush
    name: hairbrush
    category: toiletry
    size: [0.07200000000000001, 0.059000000000000004, 0.215]
    weight: 0.441
    on: staff_locker
    position: [11.125, 3.9]
  - id: lip_balm
    name: lip balm
    category: toiletry
    size: [0.153, 0.062, 0.209]
    weight: 0.204
    on: staff_locker
    position: [11.275, 3.9]
  - id: playing_cards
    name: playing cards
    category: game
    size: [0.395, 0.197, 0.061]
    weight: 0.115
    on: card_table
    position: [8.45, 2.395]
  - id: chess_set
    name: chess set
    category: game
    size: [0.146, 0.089, 0.077]
    weight: 0.928
    on: card_table
    position: [8.45, 2.665]
  - id: jigsaw_puzzle
    name: jigsaw puzzle
    category: game
    size: [0.263, 0.256, 0.058]
    weight: 0.685
    on: card_table
    position: [8.45, 2.935]
  - id: dominoes
    name: dominoes
    category: game
    size: [0.384, 0.164, 0.039]
    weight: 0.589
    on: card_table
    position: [8.45, 3.205]
people:
  - id: beatrice
    name: Beatrice
    category: person
    pose: lying
    gesture: pointing_right
    clothing:
      - {color: white, garment: jacket}
    position: [3.125, 0.375, 0.658]
    at: waiting_bench
  - id: cedric
    name: Cedric
    category: person
    pose: sitting
    gesture: raising_left_arm
    clothing:
      - {color: yellow, garment: sweater}
    position: [6.375, 2.125, 0.85]
    at: dining_table
  - id: dolores
    name: Dolores
    category: person
    pose: standing
    gesture: waving
    clothing:
      - {color: green, garment: coat}
    position: [11.125, 0.375, 0.359]
    at: bookcase
  - id: emeka
    name: Emeka
    category: person
    pose: lying
    gesture: waving
    clothing:
      - {color: orange, garment: jacket}
    position: [2.875, 3.625, 0.58]
    at: exercise_mat
  - id: farida
    name: Farida
    category: person
    pose: standing
    gesture: pointing_right
    clothing:
      - {color: purple, garment: sweater}
    position: [6.125, 5.875, 0.675]
    at: pharmacy_counter
  - id: gustavo
    name: Gustavo
    category: person
    pose: sitting
    gesture: pointing_left
    clothing:
      - {color: brown, garment: sweater}
    position: [10.875, 4.875, 0.254]
    at: staff_fridge
  - id: hiroshi
    name: Hiroshi
    category: person
    pose: lying
    clothing:
      - {color: purple, garment: jacket}
    position: [1.625, 0.375, 3.088]
    at: reception_desk
  - id: ingrid
    name: Ingrid
    category: person
    pose: lying
    clothing:
      - {color: white, garment: coat}
    position: [4.875, 2.375, 1.041]
    at: tea_trolley
  - id: kwame
    name: Kwame
    category: person
    pose: sitting
    clothing:
      - {color: brown, garment: sweater}
    position: [11.125, 1.375, -0.912]
    at: bookcase
  - id: lucia
    name: Lucia
    category: person
    pose: standing
    gesture: waving
    clothing:
      - {color: blue, garment: t shirt}
    position: [1.625, 3.625, 2.804]
    at: massage_table
