version: 1
categories:
  - name: drink
    singular: drink
    plural: drinks
    parents: [grippable_object]
    properties:
      usual_places: [kitchen counter]
  - name: food
    singular: food
    plural: foods
    parents: [grippable_object]
    properties:
      usual_places: [table]
