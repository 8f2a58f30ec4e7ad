rooms:
  - {name: kitchen, category: kitchen, furniture: [{name: sink, placeable: true}]}
object_categories:
  - {name: cup, objects: [mug]}
people: [Ann]
