# What `errand world generate` furnishes procedural homes with. Room kinds are drawn by weight;
# each room of a kind gets its furniture in order as far as it fits along the walls. Names repeat
# across a big home with a number ("kitchen 2", "sink 5"). Categories are knowledge-base names;
# the object categories below that the default knowledge base lacks are written to the generated
# world's knowledge.yaml (parent grippable_object), with usual_places from `places`.
version: 1

home_doors: [entrance, back door]

rooms:
  - {name: kitchen, category: kitchen, weight: 2,
     furniture: [{name: counter, placeable: true}, {name: sink}, {name: refrigerator, placeable: true},
                 {name: cabinet, placeable: true}, {name: dishwasher, placeable: true}, {name: trash bin}]}
  - {name: living room, category: living_room, weight: 2,
     furniture: [{name: sofa, placeable: true}, {name: coffee table, placeable: true}, {name: tv stand, placeable: true},
                 {name: bookshelf, placeable: true}, {name: armchair}]}
  - {name: bedroom, category: bedroom, weight: 3,
     furniture: [{name: bed, placeable: true}, {name: bedside table, placeable: true}, {name: wardrobe},
                 {name: desk, placeable: true}]}
  - {name: bathroom, category: bathroom, weight: 2,
     furniture: [{name: sink, placeable: true}, {name: bathtub}, {name: toilet}, {name: shelf, placeable: true}]}
  - {name: dining room, category: dining_room, weight: 1,
     furniture: [{name: dining table, placeable: true}, {name: cabinet, placeable: true}, {name: bench, placeable: true}]}
  - {name: office, category: office, weight: 1,
     furniture: [{name: desk, placeable: true}, {name: bookshelf, placeable: true}, {name: chair}]}
  - {name: laundry, category: laundry_room, weight: 1,
     furniture: [{name: washing machine, placeable: true}, {name: dryer}, {name: shelf, placeable: true},
                 {name: basket, placeable: true}]}
  - {name: hallway, category: corridor, weight: 2,
     furniture: [{name: coat rack}, {name: side table, placeable: true}, {name: plant}]}

object_categories:
  - {name: drink, plural: drinks, places: [refrigerator, cabinet],
     objects: [cola, orange juice, milk, water bottle, iced tea, lemonade, apple juice, energy drink]}
  - {name: food, plural: food, places: [cabinet, counter],
     objects: [cereal box, pasta, rice bag, soup can, tomato sauce, peanut butter, crackers]}
  - {name: fruit, plural: fruits, places: [dining table, counter],
     objects: [apple, banana, orange, pear, lemon, peach, plum]}
  - {name: dish, plural: dishes, places: [dishwasher, cabinet, dining table],
     objects: [cup, plate, bowl, mug, fork, knife, spoon]}
  - {name: toy, plural: toys, places: [bed, bookshelf, coffee table],
     objects: [teddy bear, toy car, building blocks, rubber duck, yo yo]}
  - {name: book, plural: books, places: [bookshelf, bedside table, desk],
     objects: [novel, cookbook, comic book, dictionary, atlas]}
  - {name: cleaning supply, plural: cleaning supplies, places: [shelf, washing machine, sink],
     objects: [sponge, detergent, dish soap, scrub brush, spray bottle]}
  - {name: fabric, plural: fabrics, places: [basket, bed, sofa],
     objects: [bath towel, dish towel, sock, pillowcase, blanket]}

people: [Alex, Blake, Casey, Dana, Eden, Finley, Harper, Jordan, Kai, Logan, Micah, Noa, Quinn, Riley, Sasha, Taylor]
