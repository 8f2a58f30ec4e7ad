version: 1
categories:
  - name: medicine
    singular: medicine
    plural: medicines
    parents: [grippable_object]
    properties:
      usual_places: [pill cabinet]
  - name: beverage
    singular: beverage
    plural: beverages
    parents: [grippable_object]
    properties:
      usual_places: [dining table]
  - name: dessert
    singular: dessert
    plural: desserts
    parents: [grippable_object]
    properties:
      usual_places: [serving counter]
  - name: book
    singular: book
    plural: books
    parents: [grippable_object]
    properties:
      usual_places: [bookcase]
  - name: linen
    singular: linen
    plural: linens
    parents: [grippable_object]
    properties:
      usual_places: [massage table]
  - name: stationery
    singular: stationery
    plural: stationery
    parents: [grippable_object]
  - name: toiletry
    singular: toiletry
    plural: toiletries
    parents: [grippable_object]
    properties:
      usual_places: [staff locker]
  - name: game
    singular: game
    plural: games
    parents: [grippable_object]
    properties:
      usual_places: [card table]
