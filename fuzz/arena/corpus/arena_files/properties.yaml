# Plausible physical properties errand gives the objects and furniture of imported and generated
# homes, where the arena data says nothing about them. Keys are knowledge-base categories (names,
# singulars or synonyms); an object or a piece of furniture takes the entry of its own category,
# else of its nearest listed ancestor. Each object gets a value inside each [min, max] range,
# chosen from a hash of its name, so the same object always has the same size and weight and
# "the heaviest drink" has one true answer. Edit the ranges to match your team's real objects.
version: 1

# Locations that are doors of the home rather than furniture in a room, when no rooms file says
# where things stand.
home_door_names: [entrance, exit, front door, back door, main door, main entrance, garden door, way out]

# Objects: bounding box in metres (length >= width, height free) and weight in kilograms.
objects:
  grippable_object: {length: [0.06, 0.20], width: [0.04, 0.12], height: [0.03, 0.20], weight: [0.05, 0.90]}
  # Incheon 2026 and other RoboCup@Home arenas
  fabric:          {length: [0.25, 0.45], width: [0.20, 0.35], height: [0.02, 0.08], weight: [0.10, 0.45]}
  toy:             {length: [0.05, 0.25], width: [0.05, 0.20], height: [0.05, 0.20], weight: [0.05, 0.60]}
  snack:           {length: [0.08, 0.25], width: [0.05, 0.10], height: [0.10, 0.28], weight: [0.04, 0.30]}
  fruit:           {length: [0.05, 0.12], width: [0.05, 0.10], height: [0.05, 0.10], weight: [0.07, 0.35]}
  food:            {length: [0.10, 0.25], width: [0.06, 0.15], height: [0.05, 0.30], weight: [0.10, 0.75]}
  drink:           {length: [0.06, 0.10], width: [0.06, 0.10], height: [0.12, 0.32], weight: [0.25, 1.60]}
  cleaning_supply: {length: [0.05, 0.20], width: [0.03, 0.10], height: [0.02, 0.25], weight: [0.02, 0.80]}
  dish:            {length: [0.08, 0.27], width: [0.02, 0.27], height: [0.01, 0.12], weight: [0.03, 0.60]}
  # The Oakridge care home test arena and common extras
  medicine:        {length: [0.04, 0.12], width: [0.02, 0.08], height: [0.02, 0.15], weight: [0.02, 0.30]}
  beverage:        {length: [0.06, 0.10], width: [0.06, 0.10], height: [0.10, 0.30], weight: [0.20, 1.50]}
  dessert:         {length: [0.06, 0.20], width: [0.06, 0.20], height: [0.03, 0.10], weight: [0.08, 0.60]}
  book:            {length: [0.18, 0.32], width: [0.12, 0.24], height: [0.01, 0.06], weight: [0.15, 1.40]}
  linen:           {length: [0.30, 0.60], width: [0.25, 0.45], height: [0.02, 0.12], weight: [0.05, 1.20]}
  stationery:      {length: [0.05, 0.20], width: [0.01, 0.15], height: [0.01, 0.06], weight: [0.01, 0.40]}
  toiletry:        {length: [0.05, 0.20], width: [0.02, 0.08], height: [0.03, 0.22], weight: [0.02, 0.50]}
  game:            {length: [0.09, 0.45], width: [0.06, 0.45], height: [0.02, 0.08], weight: [0.08, 1.00]}

# Furniture: footprint against a wall, length along it and depth away from it, in metres.
furniture:
  artifact:           {length: 0.80, depth: 0.50}
  surface_artifact:   {length: 1.00, depth: 0.60}
  other_furniture:    {length: 0.60, depth: 0.50}
  container:          {length: 0.80, depth: 0.50}
  table:              {length: 1.20, depth: 0.70}
  dining_table:       {length: 1.60, depth: 0.90}
  coffee_table:       {length: 1.00, depth: 0.60}
  bedside_table:      {length: 0.50, depth: 0.45}
  side_table:         {length: 0.50, depth: 0.50}
  desk:               {length: 1.20, depth: 0.65}
  counter:            {length: 1.80, depth: 0.65}
  shelf:              {length: 1.00, depth: 0.40}
  bookshelf:          {length: 1.00, depth: 0.35}
  tv_stand:           {length: 1.40, depth: 0.45}
  bed:                {length: 2.00, depth: 1.40}
  sofa:               {length: 2.00, depth: 0.90}
  bench:              {length: 1.40, depth: 0.45}
  cabinet:            {length: 1.00, depth: 0.50}
  dresser:            {length: 1.00, depth: 0.50}
  wardrobe:           {length: 1.20, depth: 0.60}
  refrigerator:       {length: 0.70, depth: 0.70}
  dishwasher:         {length: 0.60, depth: 0.60}
  washing_machine:    {length: 0.60, depth: 0.60}
  dryer:              {length: 0.60, depth: 0.60}
  oven:               {length: 0.60, depth: 0.60}
  microwave:          {length: 0.50, depth: 0.40}
  sink:               {length: 0.80, depth: 0.60}
  trash_bin:          {length: 0.40, depth: 0.40}
  basket:             {length: 0.50, depth: 0.40}
  chair:              {length: 0.50, depth: 0.50}
  armchair:           {length: 0.90, depth: 0.85}
  coat_rack:          {length: 0.50, depth: 0.50}
  lamp:               {length: 0.40, depth: 0.40}
  plant:              {length: 0.50, depth: 0.50}
  television:         {length: 1.20, depth: 0.30}
  bathtub:            {length: 1.70, depth: 0.75}
  shower:             {length: 0.90, depth: 0.90}
  toilet:             {length: 0.45, depth: 0.70}
