# Things in a home (the Artifact hierarchy of errand's thesis, section 3.3.2) and common
# household furniture. An interactive artifact is one the robot can change (move it, open it,
# fill it); a non-interactive one it cannot. Surface artifacts have a flat surface that holds
# objects, which is where the planner looks for them. Arena-specific object categories (drinks,
# foods, ...) are not here: they come with a world's own knowledge.yaml.
#
# Many pieces of furniture are both a kind of furniture and a container or a surface: they have
# two parents, the first one being the primary (see docs/knowledge-format.md).
# usual_places lists the rooms where a piece of furniture usually stands.
version: 1
categories:
  - name: artifact
    synonyms: [object, thing, item, artefact]

  - name: interactive_artifact
    parents: [artifact]
    synonyms: [InteractiveArtifact, interactive object]
    properties:
      interactive: true

  - name: container
    parents: [interactive_artifact]
    synonyms: [receptacle]
    properties:
      can_contain: true
      has_surface: false

  - name: grippable_object
    parents: [interactive_artifact]
    synonyms: [GrippableObject, graspable object, grippable, graspable, manipulable object]
    properties:
      graspable: true

  - name: non_interactive_artifact
    parents: [artifact]
    synonyms: [NonInteractiveArtifact, non interactive object]
    properties:
      interactive: false
      graspable: false

  - name: surface_artifact
    parents: [non_interactive_artifact]
    synonyms: [SurfaceArtifact, surface, placement surface, placement location]
    properties:
      has_surface: true

  - name: other_furniture
    parents: [non_interactive_artifact, furniture]
    synonyms: [OtherFurniture]
    properties:
      has_surface: false

  - name: furniture
    singular: piece of furniture
    plural: furniture
    parents: [artifact]
    synonyms: [furnishing, furnishings, pieces of furniture]
    properties:
      graspable: false
      movable_by_robot: false

  - name: appliance
    parents: [artifact]
    synonyms: [household appliance, home appliance, machine]
    properties:
      graspable: false
      powered: true

  # Surfaces
  - name: table
    parents: [surface_artifact, furniture]
    properties:
      typical_height_m: 0.75
  - name: dining_table
    parents: [table]
    synonyms: [dinner table, kitchen table, dining tables, dinner tables]
    properties:
      usual_places: [dining room, kitchen]
  - name: coffee_table
    parents: [table]
    synonyms: [low table, cocktail table]
    properties:
      typical_height_m: 0.45
      usual_places: [living room]
  - name: side_table
    parents: [table]
    synonyms: [end table]
    properties:
      usual_places: [living room, bedroom]
  - name: bedside_table
    parents: [table]
    synonyms: [nightstand, night stand, night table, bedside cabinet]
    properties:
      typical_height_m: 0.55
      usual_places: [bedroom]
  - name: desk
    parents: [surface_artifact, furniture]
    synonyms: [writing desk, work desk, computer desk]
    properties:
      typical_height_m: 0.75
      usual_places: [office, bedroom]
  - name: counter
    parents: [surface_artifact, furniture]
    synonyms: [countertop, kitchen counter, worktop, work surface, kitchen island]
    properties:
      typical_height_m: 0.9
      usual_places: [kitchen]
  - name: shelf
    parents: [surface_artifact, furniture]
    synonyms: [shelving, shelving unit, rack]
    properties:
      usual_places: [living room, kitchen, office]
  - name: bookshelf
    parents: [shelf]
    synonyms: [bookcase, book shelf, bookshelves, bookcases]
    properties:
      usual_places: [living room, office]
  - name: tv_stand
    singular: tv stand
    parents: [surface_artifact, furniture]
    synonyms: [tv table, tv cabinet, television stand, tv bench, media console]
    properties:
      usual_places: [living room]
  - name: bed
    parents: [surface_artifact, furniture]
    synonyms: [double bed, single bed]
    properties:
      usual_places: [bedroom]
  - name: sofa
    parents: [surface_artifact, furniture]
    synonyms: [couch, settee, sofas, couches]
    properties:
      usual_places: [living room]
  - name: bench
    parents: [surface_artifact, furniture]
    properties:
      usual_places: [entrance hall, dining room]

  # Containers
  - name: cabinet
    parents: [container, furniture]
    synonyms: [cupboard, cupboards, kitchen cabinet]
    properties:
      openable: true
      has_surface: true
      usual_places: [kitchen, living room]
  - name: drawer
    parents: [container, furniture]
    properties:
      openable: true
  - name: dresser
    parents: [container, furniture]
    synonyms: [chest of drawers, commode, bureau]
    properties:
      openable: true
      has_surface: true
      usual_places: [bedroom]
  - name: wardrobe
    parents: [container, furniture]
    synonyms: [closet, armoire, clothes closet]
    properties:
      openable: true
      usual_places: [bedroom]
  - name: refrigerator
    parents: [container, appliance]
    synonyms: [fridge, freezer, fridges, icebox]
    properties:
      openable: true
      usual_places: [kitchen]
  - name: dishwasher
    parents: [container, appliance]
    synonyms: [dish washer, dishwashing machine]
    properties:
      openable: true
      usual_places: [kitchen]
  - name: washing_machine
    parents: [container, appliance]
    synonyms: [washer, washing machines, clothes washer]
    properties:
      openable: true
      usual_places: [laundry, bathroom]
  - name: dryer
    parents: [container, appliance]
    synonyms: [tumble dryer, clothes dryer]
    properties:
      openable: true
      usual_places: [laundry]
  - name: oven
    parents: [container, appliance]
    properties:
      openable: true
      usual_places: [kitchen]
  - name: microwave
    parents: [container, appliance]
    synonyms: [microwave oven]
    properties:
      openable: true
      has_surface: true
      usual_places: [kitchen]
  - name: sink
    parents: [container, furniture]
    synonyms: [washbasin, wash basin, basin, kitchen sink]
    properties:
      usual_places: [kitchen, bathroom]
  - name: trash_bin
    parents: [container]
    synonyms: [trash can, garbage can, garbage bin, waste bin, wastebasket, waste basket, rubbish bin, dustbin, bin, trash]
    properties:
      usual_places: [kitchen, office, bathroom]
  - name: basket
    parents: [container]
    synonyms: [laundry basket, hamper]
  - name: box
    parents: [container]
    synonyms: [crate, storage box]

  # Other furniture
  - name: chair
    parents: [other_furniture]
    synonyms: [seat, stool, dining chair, chairs]
    properties:
      usual_places: [dining room, kitchen, office]
  - name: armchair
    parents: [other_furniture]
    synonyms: [arm chair, easy chair, recliner]
    properties:
      usual_places: [living room]
  - name: coat_rack
    parents: [other_furniture]
    synonyms: [coat stand, coat hanger, hat stand, clothes rack]
    properties:
      usual_places: [entrance hall, bedroom]
  - name: lamp
    parents: [other_furniture]
    synonyms: [floor lamp, standing lamp, table lamp]
  - name: plant
    parents: [other_furniture]
    synonyms: [potted plant, houseplant, flower pot]
  - name: television
    parents: [other_furniture, appliance]
    synonyms: [tv, tv set, telly]
    properties:
      usual_places: [living room]
  - name: bathtub
    parents: [other_furniture]
    synonyms: [bath, tub, bath tub]
    properties:
      usual_places: [bathroom]
  - name: shower
    parents: [other_furniture]
    properties:
      usual_places: [bathroom]
  - name: toilet
    parents: [other_furniture]
    synonyms: [loo, lavatory]
    properties:
      usual_places: [bathroom]
  - name: mirror
    parents: [other_furniture]
  - name: radiator
    parents: [other_furniture]
    synonyms: [heater]
