version: 1
categories:
  - name: fabric
    singular: fabric
    plural: fabrics
    parents: [grippable_object]
    properties:
      usual_places: [laundry table]
  - name: toy
    singular: toy
    plural: toys
    parents: [grippable_object]
    properties:
      usual_places: [bed]
  - name: snack
    singular: snack
    plural: snacks
    parents: [grippable_object]
    properties:
      usual_places: [shelf]
  - name: fruit
    singular: fruit
    plural: fruits
    parents: [grippable_object]
    properties:
      usual_places: [dinner table]
  - name: food
    singular: food
    plural: food
    parents: [grippable_object]
    properties:
      usual_places: [coffee table]
  - name: drink
    singular: drink
    plural: drinks
    parents: [grippable_object]
    properties:
      usual_places: [cabinet]
  - name: cleaning_supply
    singular: cleaning supply
    plural: cleaning supplies
    parents: [grippable_object]
    properties:
      usual_places: [cooking table]
  - name: dish
    singular: dish
    plural: dishes
    parents: [grippable_object]
    properties:
      usual_places: [dishwasher]
