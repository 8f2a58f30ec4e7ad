# The vocabulary of the thesis's General Purpose evaluation (section 4.2): locations kitchen,
# office, table and exit; objects juice (a drink) and pringles (a food); persons Carmen, Susi
# and Viktor. Any other name is not understood.
rooms: [kitchen, office]
locations:
  - {name: table, placeable: true}
  - {name: exit, placeable: false}
objects:
  - {name: juice, category: drink}
  - {name: pringles, category: food}
categories:
  - {singular: drink, plurals: [drinks]}
  - {singular: food, plurals: [foods]}
people: [Carmen, Susi, Viktor]
gestures:
  waving: [waving]
  raising_left_arm: ["raising their left arm"]
  raising_right_arm: ["raising their right arm"]
  pointing_left: ["pointing to the left"]
  pointing_right: ["pointing to the right"]
poses:
  sitting: [sitting]
  standing: [standing]
  lying: [lying]
colors:
  blue: [blue]
  yellow: [yellow]
  black: [black]
  white: [white]
  red: [red]
  orange: [orange]
  gray: [gray, grey]
garments:
  - {singular: "t shirt", plurals: ["t shirts"], synonyms: [tshirt, tee]}
  - {singular: shirt, plurals: [shirts]}
  - {singular: blouse, plurals: [blouses]}
  - {singular: sweater, plurals: [sweaters], synonyms: [jumper, pullover]}
  - {singular: coat, plurals: [coats]}
  - {singular: jacket, plurals: [jackets]}
topics:
  self_introduction: ["something about yourself"]
  time: ["the time"]
  date_today: ["what day is today"]
  date_tomorrow: ["what day is tomorrow"]
  team_name: ["your teams name"]
  team_country: ["your teams country"]
  team_affiliation: ["your teams affiliation"]
  weekday: ["the day of the week"]
  day_of_month: ["the day of the month"]
