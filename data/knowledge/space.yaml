# Places a robot moves through (the Space hierarchy of errand's thesis, section 3.3.2):
# navigation points, areas and the rooms they form, and the connectors between them.
# Corridors are rooms: in a home they have the features of rooms and are treated the same way.
version: 1
categories:
  - name: space
    synonyms: [place, spatial entity]
    properties:
      navigable: true

  - name: point
    parents: [space]
    synonyms: [waypoint, navigation point, pose point]

  - name: area
    parents: [space]
    synonyms: [region, zone]

  - name: room
    parents: [area]
    properties:
      enclosed: true

  - name: corridor
    parents: [room]
    synonyms: [hallway, hall, passage, passageway, hallways]

  - name: kitchen
    parents: [room]
    synonyms: [kitchenette]
  - name: living_room
    parents: [room]
    synonyms: [lounge, sitting room, family room, den]
  - name: dining_room
    parents: [room]
    synonyms: [dining area]
  - name: bedroom
    parents: [room]
    synonyms: [bed room, sleeping room]
  - name: bathroom
    parents: [room]
    synonyms: [restroom, washroom, toilet room, wc]
  - name: office
    parents: [room]
    synonyms: [study, workroom]
  - name: laundry_room
    parents: [room]
    synonyms: [laundry, utility room]
  - name: entrance_hall
    parents: [room]
    synonyms: [entryway, foyer, vestibule, lobby]

  - name: connector
    parents: [space]
    synonyms: [connection, passage between rooms]
    properties:
      navigable: true

  - name: doorway
    parents: [connector]
    synonyms: [door, doors, door frame, gate]
    properties:
      can_be_closed: true
