#include "errand/arena/home_builder.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "errand/arena/home_grid.hpp"
#include "errand/common/text.hpp"

namespace errand::arena {

using world::Box2;
using world::Point2;
using world::Polygon;

std::string id_from_name(std::string_view name) {
  std::string id;
  for (char c : normalize_name(name)) {
    bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || static_cast<unsigned char>(c) >= 0x80;
    if (keep) {
      id += c;
    } else if (!id.empty() && id.back() != '_') {
      id += '_';
    }
  }
  while (!id.empty() && id.back() == '_') id.pop_back();
  return id.empty() ? "entity" : id;
}

namespace {

constexpr double keep_out_depth = 1.0;      // free space in front of a door
constexpr double person_radius = 0.3;       // a person's footprint, kept free of obstacles
constexpr double person_spacing = 0.8;      // between two people
constexpr double near_location = 1.2;       // a person this close to furniture is "at" it
constexpr std::size_t max_growth_steps = 80;

// Gives every entity an id unique across the world.
class IdMaker {
 public:
  std::string make(std::string_view name) {
    std::string base = id_from_name(name);
    std::string id = base;
    for (std::size_t n = 2; used_.count(id) != 0; ++n) id = base + "_" + std::to_string(n);
    used_.insert(id);
    return id;
  }

 private:
  std::unordered_set<std::string> used_;
};

struct Layout {
  FloorPlan plan;
  std::vector<WallSegment> home_door_passages;
  std::vector<std::size_t> home_door_rooms;
  double resolution = 0.05;
  double wall_thickness = 0.1;
  std::vector<std::vector<std::optional<Polygon>>> footprints;  // per room, per furniture piece
};

std::vector<double> default_sizes(std::size_t count, double size) { return std::vector<double>(count, size); }

// Pieces of the outer wall for the doors of the home, spread around the home, on distinct
// pieces long enough for a door.
void place_home_doors(Layout& layout, std::size_t count, double door_width) {
  auto walls = outer_walls(layout.plan);
  std::erase_if(walls, [&](const OuterWall& wall) { return wall.wall.length() < door_width + 0.6; });
  if (walls.empty() || count == 0) return;
  std::set<std::size_t> used;
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t index = i * walls.size() / count;
    while (used.count(index) != 0) index = (index + 1) % walls.size();
    used.insert(index);
    layout.home_door_passages.push_back(centred_passage(walls[index].wall, door_width));
    layout.home_door_rooms.push_back(walls[index].room);
    if (used.size() == walls.size()) used.clear();
  }
}

std::vector<Box2> keep_outs_of_room(const Layout& layout, std::size_t room) {
  std::vector<Box2> boxes;
  for (const auto& door : layout.plan.doors) {
    if (door.room_a == room || door.room_b == room) boxes.push_back(passage_keep_out(door.passage, keep_out_depth));
  }
  for (std::size_t i = 0; i < layout.home_door_passages.size(); ++i) {
    if (layout.home_door_rooms[i] == room) boxes.push_back(passage_keep_out(layout.home_door_passages[i], keep_out_depth));
  }
  return boxes;
}

Layout lay_out(const HomeRecipe& recipe, const std::vector<std::vector<FurnitureSize>>& sizes,
               const LayoutOptions& options, std::vector<double> widths, std::vector<double> heights) {
  Layout layout;
  Random random(options.seed);
  layout.plan = plan_rooms(widths, heights, recipe.rooms.size(), options.shapes, random);
  add_doors(layout.plan, options.door_width, options.extra_door_chance, random);
  place_home_doors(layout, recipe.home_doors.size(), options.door_width);
  layout.resolution = resolution_for(layout.plan.bounds(), options.max_grid_cells);
  layout.wall_thickness = wall_thickness_for(layout.resolution);
  FurnishingOptions furnishing;
  furnishing.wall_offset = layout.wall_thickness / 2 + 0.05;
  furnishing.clearance = 0.5;
  for (std::size_t room = 0; room < layout.plan.rooms.size(); ++room) {
    layout.footprints.push_back(
        place_along_walls(layout.plan.rooms[room].outline, sizes[room], keep_outs_of_room(layout, room), furnishing));
  }
  return layout;
}

// Plans the home; with grow_rooms_to_fit, widens the cells of rooms whose furniture did not fit.
Layout plan_home(const HomeRecipe& recipe, const std::vector<std::vector<FurnitureSize>>& sizes,
                 const LayoutOptions& options) {
  std::vector<double> widths = options.column_widths;
  std::vector<double> heights = options.row_heights;
  if (widths.empty() || heights.empty()) {
    auto columns = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(recipe.rooms.size()))));
    std::size_t rows = (recipe.rooms.size() + columns - 1) / columns;
    widths = default_sizes(columns, 4.0);
    heights = default_sizes(rows, 3.5);
  }
  for (std::size_t step = 0;; ++step) {
    Layout layout = lay_out(recipe, sizes, options, widths, heights);
    if (!options.grow_rooms_to_fit || step == max_growth_steps) return layout;
    bool grown = false;
    for (std::size_t room = 0; room < layout.footprints.size(); ++room) {
      const auto& placed = layout.footprints[room];
      if (std::all_of(placed.begin(), placed.end(), [](const auto& footprint) { return footprint.has_value(); })) continue;
      // Alternate: widen the room's column, then heighten its row, to keep rooms about square.
      const GridCell& cell = layout.plan.rooms[room].cells.front();
      if (widths[cell.column] <= heights[cell.row]) {
        widths[cell.column] += 0.5;
      } else {
        heights[cell.row] += 0.5;
      }
      grown = true;
    }
    if (!grown) return layout;
  }
}

std::vector<world::Relation> volumes_of(const std::string& category, bool placeable,
                                        const knowledge::KnowledgeBase& knowledge) {
  std::vector<world::Relation> volumes;
  auto id = knowledge.find(category);
  auto flag = [&](std::string_view key) {
    if (!id) return false;
    const auto* value = knowledge.property(*id, key);
    return value != nullptr && std::holds_alternative<bool>(*value) && std::get<bool>(*value);
  };
  if (flag("has_surface")) volumes.push_back(world::Relation::on);
  if (flag("can_contain")) volumes.push_back(world::Relation::in);
  if (volumes.empty() && placeable) volumes.push_back(world::Relation::on);
  return volumes;
}

std::string category_name(const knowledge::KnowledgeBase& knowledge, std::string_view word, std::string_view fallback) {
  auto id = knowledge.find(word);
  return id ? knowledge.name(*id) : std::string(fallback);
}

// The names of the categories below `root` that have no children themselves (the values a
// command uses: "waving", "sitting", "t shirt").
std::vector<std::string> leaf_categories(const knowledge::KnowledgeBase& knowledge, std::string_view root, bool singular) {
  std::vector<std::string> names;
  auto id = knowledge.find_by_name(root);
  if (!id) return names;
  for (auto child : knowledge.descendants(*id)) {
    if (knowledge.children(child).empty()) names.push_back(singular ? knowledge.singular(child) : knowledge.name(child));
  }
  return names;
}

Point2 box_centre(const Box2& box) { return {(box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2}; }

double millimetres(double value) { return std::round(value * 1000) / 1000; }

// Objects on a location: spread along its longer side.
std::vector<Point2> spots_on(const Polygon& footprint, std::size_t count) {
  Box2 box = world::bounding_box(footprint);
  Point2 centre = box_centre(box);
  bool along_x = box.max.x - box.min.x >= box.max.y - box.min.y;
  double span = (along_x ? box.max.x - box.min.x : box.max.y - box.min.y) * 0.9;
  std::vector<Point2> spots;
  for (std::size_t k = 0; k < count; ++k) {
    double offset = -span / 2 + span * (static_cast<double>(k) + 0.5) / static_cast<double>(count);
    Point2 spot = along_x ? Point2{centre.x + offset, centre.y} : Point2{centre.x, centre.y + offset};
    spots.push_back({millimetres(spot.x), millimetres(spot.y)});
  }
  return spots;
}

bool area_free(const world::OccupancyGrid& grid, Point2 centre, double radius) {
  for (double dx : {-radius, 0.0, radius}) {
    for (double dy : {-radius, 0.0, radius}) {
      if (grid.state_at({centre.x + dx, centre.y + dy}) != world::CellState::free) return false;
    }
  }
  return true;
}

class HomeAssembler {
 public:
  HomeAssembler(const HomeRecipe& recipe, const knowledge::KnowledgeBase& knowledge, const PropertyTable& properties,
                const LayoutOptions& options)
      : recipe_(recipe), knowledge_(knowledge), properties_(properties), options_(options) {}

  BuiltHome build() {
    if (recipe_.rooms.empty()) throw std::invalid_argument("a home needs at least one room");
    std::vector<std::vector<FurnitureSize>> sizes;
    for (const auto& room : recipe_.rooms) {
      auto& room_sizes = sizes.emplace_back();
      for (const auto& piece : room.furniture) {
        auto footprint = properties_.furniture_footprint(piece.category, knowledge_);
        room_sizes.push_back({footprint.length, footprint.depth});
      }
    }
    layout_ = plan_home(recipe_, sizes, options_);
    home_.map.name = recipe_.name;
    add_rooms_and_doors();
    add_furniture();
    add_home_doors();
    add_objects();
    home_.grid = draw_home_grid(home_.map, inner_passages_, layout_.home_door_passages,
                                {layout_.resolution, layout_.wall_thickness, 1.0, 0.8});
    add_people();
    return std::move(home_);
  }

 private:
  void add_rooms_and_doors() {
    for (std::size_t i = 0; i < recipe_.rooms.size(); ++i) {
      world::Room room;
      room.id = ids_.make(recipe_.rooms[i].name);
      room.name = recipe_.rooms[i].name;
      room.category = recipe_.rooms[i].category;
      room.outline = layout_.plan.rooms[i].outline;
      room_ids_.push_back(room.id);
      home_.map.rooms.push_back(std::move(room));
    }
    doorway_ = category_name(knowledge_, "doorway", "door");
    for (const auto& planned : layout_.plan.doors) {
      world::Door door;
      door.id = ids_.make("door " + room_ids_[planned.room_a] + " " + room_ids_[planned.room_b]);
      door.name = "door between " + recipe_.rooms[planned.room_a].name + " and " + recipe_.rooms[planned.room_b].name;
      door.category = doorway_;
      door.room_a = room_ids_[planned.room_a];
      door.room_b = room_ids_[planned.room_b];
      door.passage = {planned.passage.from, planned.passage.to};
      inner_passages_.push_back(planned.passage);
      home_.map.doors.push_back(std::move(door));
    }
  }

  void add_furniture() {
    room_locations_.resize(recipe_.rooms.size());
    for (std::size_t r = 0; r < recipe_.rooms.size(); ++r) {
      const auto& room = recipe_.rooms[r];
      for (std::size_t f = 0; f < room.furniture.size(); ++f) {
        const auto& piece = room.furniture[f];
        const auto& footprint = layout_.footprints[r][f];
        if (!footprint) {
          if (options_.report_dropped || options_.grow_rooms_to_fit) {
            note("furniture_left_out", piece.name,
                 "'" + piece.name + "' does not fit along the walls of '" + room.name + "' and was left out");
          }
          continue;
        }
        world::Location location;
        location.id = ids_.make(piece.name);
        location.name = piece.name;
        location.category = piece.category;
        location.room = room_ids_[r];
        location.footprint = *footprint;
        location.placeable = piece.placeable;
        location.volumes = volumes_of(piece.category, piece.placeable, knowledge_);
        room_locations_[r].push_back(home_.map.locations.size());
        location_kinds_.push_back(piece.kind.empty() ? piece.name : piece.kind);
        home_.map.locations.push_back(std::move(location));
      }
    }
  }

  void add_home_doors() {
    for (std::size_t i = 0; i < recipe_.home_doors.size() && i < layout_.home_door_passages.size(); ++i) {
      const WallSegment& passage = layout_.home_door_passages[i];
      world::Location door;
      door.id = ids_.make(recipe_.home_doors[i]);
      door.name = recipe_.home_doors[i];
      door.category = doorway_;
      // A slab across the outer wall, as wide as the passage.
      Box2 box = passage_keep_out(passage, layout_.wall_thickness);
      bool vertical = std::abs(passage.from.x - passage.to.x) < std::abs(passage.from.y - passage.to.y);
      if (vertical) {
        box.min.y += 0.2;
        box.max.y -= 0.2;
      } else {
        box.min.x += 0.2;
        box.max.x -= 0.2;
      }
      door.footprint = box_polygon(box);
      location_kinds_.push_back(door.name);
      home_.map.locations.push_back(std::move(door));
    }
    if (layout_.home_door_passages.size() < recipe_.home_doors.size()) {
      note("home_door_left_out", recipe_.name, "the home has too little outer wall for all its doors");
    }
  }

  // Placeable locations where objects of the category usually go, else every placeable one.
  const std::vector<std::size_t>& candidates_for(const std::string& category) {
    auto cached = candidates_.find(category);
    if (cached != candidates_.end()) return cached->second;
    std::vector<std::size_t> preferred;
    if (auto places = recipe_.category_places.find(category); places != recipe_.category_places.end()) {
      for (const auto& kind : places->second) {
        for (std::size_t i = 0; i < home_.map.locations.size(); ++i) {
          if (home_.map.locations[i].placeable && same_name(location_kinds_[i], kind)) preferred.push_back(i);
        }
      }
    }
    if (preferred.empty()) preferred = placeable_;
    return candidates_[category] = std::move(preferred);
  }

  void add_objects() {
    for (std::size_t i = 0; i < home_.map.locations.size(); ++i) {
      if (home_.map.locations[i].placeable) placeable_.push_back(i);
    }
    Random random(options_.seed ^ 0x6f626a656374ULL);
    std::vector<std::vector<std::size_t>> on_location(home_.map.locations.size());
    std::map<std::string, TieCounts> weights_taken;  // grams, per category
    std::map<std::string, TieCounts> volumes_taken;  // cubic millimetres, per category
    for (const auto& recipe : recipe_.objects) {
      world::Object object;
      object.id = ids_.make(recipe.name);
      object.name = recipe.name;
      object.category = recipe.category;
      if (auto properties = properties_.object_properties(recipe.category, knowledge_)) {
        auto [size, weight] = size_and_weight_for(recipe.name, *properties);
        break_weight_tie(weight, weights_taken[recipe.category]);
        break_volume_tie(size, volumes_taken[recipe.category]);
        object.size = size;
        object.weight = weight;
      }
      const auto& candidates = candidates_for(recipe.category);
      if (candidates.empty()) {
        // A home without placeable furniture: the object lies in the middle of the first room.
        object.placement.position = world::interior_point(home_.map.rooms.front().outline);
        note("object_on_floor", object.id, "no placeable location for '" + object.name + "'; it lies on the floor");
      } else {
        std::size_t chosen = candidates[candidates.size() == 1 ? 0 : random.below(candidates.size())];
        const auto& location = home_.map.locations[chosen];
        object.placement.location = location.id;
        object.placement.relation = location.has_volume(world::Relation::on) || location.volumes.empty()
                                        ? world::Relation::on
                                        : world::Relation::in;
        on_location[chosen].push_back(home_.map.objects.size());
      }
      home_.map.objects.push_back(std::move(object));
    }
    for (std::size_t i = 0; i < on_location.size(); ++i) {
      if (on_location[i].empty()) continue;
      auto spots = spots_on(home_.map.locations[i].footprint, on_location[i].size());
      for (std::size_t k = 0; k < spots.size(); ++k) home_.map.objects[on_location[i][k]].placement.position = spots[k];
    }
  }

  // Two objects of one category never weigh the same, nor have the same volume, so that "the
  // heaviest drink" has one answer: an equal value gets a few micro-units more, one per earlier
  // object with that value (constant time, so homes of 100 000 objects stay quick).
  using TieCounts = std::unordered_map<std::int64_t, std::int64_t>;
  static void break_weight_tie(double& weight, TieCounts& counts) {
    auto& earlier = counts[std::llround(weight * 1000)];
    weight = std::round((weight + static_cast<double>(earlier) * 1e-6) * 1e6) / 1e6;
    ++earlier;
  }
  static void break_volume_tie(world::Size3& size, TieCounts& counts) {
    auto& earlier = counts[std::llround(size.volume() * 1e9)];
    size.height = std::round((size.height + static_cast<double>(earlier) * 1e-6) * 1e6) / 1e6;
    ++earlier;
  }

  void add_people() {
    if (recipe_.people.empty()) return;
    const auto& looks_table = properties_.people;
    auto poses = looks(looks_table.poses, "pose", false);
    auto gestures = looks(looks_table.gestures, "gesture", false);
    auto garments = looks(looks_table.garments, "garment", true);
    auto colors = looks(looks_table.colors, "color", false);
    if (poses.empty() || gestures.empty() || garments.empty() || colors.empty()) {
      note("people_without_looks", recipe_.name,
           "the knowledge base lists no poses, gestures, garments or colours; people get none");
    }
    const std::size_t rooms = home_.map.rooms.size();
    const std::size_t people = recipe_.people.size();
    taken_spots_.assign(rooms, {});
    for (std::size_t i = 0; i < people; ++i) {
      const std::string& name = recipe_.people[i];
      Random looks(stable_hash(normalize_name(name)) ^ options_.seed);
      world::Person person;
      person.id = ids_.make(name);
      person.name = name;
      if (!poses.empty()) person.pose = poses[looks.below(poses.size())];
      // About one person in six makes no gesture.
      if (!gestures.empty() && looks.below(6) != 0) person.gesture = gestures[looks.below(gestures.size())];
      if (!garments.empty() && !colors.empty()) {
        person.clothing.push_back({colors[looks.below(colors.size())], garments[looks.below(garments.size())]});
      }
      std::size_t room = people <= rooms ? i * rooms / people : i % rooms;
      if (!stand_in_room(person, room, looks)) {
        note("person_without_spot", person.id, "no free spot for '" + name + "' in '" + home_.map.rooms[room].name + "'");
        person.position = {world::interior_point(home_.map.rooms[room].outline).x,
                           world::interior_point(home_.map.rooms[room].outline).y, 0.0};
      }
      home_.map.people.push_back(std::move(person));
    }
  }

  // The listed names the knowledge base knows below `root` (as it names them), else all its
  // leaf categories there.
  std::vector<std::string> looks(const std::vector<std::string>& listed, std::string_view root, bool singular) {
    if (listed.empty()) return leaf_categories(knowledge_, root, singular);
    std::vector<std::string> names;
    auto root_id = knowledge_.find_by_name(root);
    for (const auto& word : listed) {
      auto id = knowledge_.find(word);
      if (!id || !root_id || !knowledge_.is_a(*id, *root_id)) {
        note("unknown_look", word, "'" + word + "' is no " + std::string(root) + " of the knowledge base; left out");
        continue;
      }
      names.push_back(singular ? knowledge_.singular(*id) : knowledge_.name(*id));
    }
    return names;
  }

  // A free spot in the room for the person, next to one of its pieces of furniture when it has
  // some; false when the room has no free spot at all.
  bool stand_in_room(world::Person& person, std::size_t room, Random& random) {
    const auto& outline = home_.map.rooms[room].outline;
    const auto& furniture = room_locations_[room];
    std::optional<std::size_t> target;
    if (!furniture.empty()) target = furniture[random.below(furniture.size())];
    Point2 goal = target ? world::centroid(home_.map.locations[*target].footprint) : world::interior_point(outline);
    Box2 box = world::bounding_box(outline);
    const double step = std::max(0.25, home_.grid.resolution());
    std::optional<Point2> best;
    double best_distance = 0;
    for (std::size_t row = 0; box.min.y + (static_cast<double>(row) + 0.5) * step < box.max.y; ++row) {
      for (std::size_t column = 0; box.min.x + (static_cast<double>(column) + 0.5) * step < box.max.x; ++column) {
        Point2 spot{millimetres(box.min.x + (static_cast<double>(column) + 0.5) * step),
                    millimetres(box.min.y + (static_cast<double>(row) + 0.5) * step)};
        double distance = target ? world::distance_to_area(home_.map.locations[*target].footprint, spot)
                                 : world::distance(spot, goal);
        if (best && distance >= best_distance) continue;
        if (!world::covers(outline, spot) || !area_free(home_.grid, spot, person_radius)) continue;
        const auto& taken = taken_spots_[room];
        if (std::any_of(taken.begin(), taken.end(),
                        [&](Point2 other) { return world::distance(other, spot) < person_spacing; })) {
          continue;
        }
        best = spot;
        best_distance = distance;
      }
    }
    if (!best) return false;
    taken_spots_[room].push_back(*best);
    double yaw = std::atan2(goal.y - best->y, goal.x - best->x);
    person.position = {best->x, best->y, std::round(yaw * 1000) / 1000};
    if (target && best_distance <= near_location) person.location = home_.map.locations[*target].id;
    return true;
  }

  void note(std::string code, std::string entity, std::string message) {
    home_.notes.push_back({Severity::warning, std::move(entity), std::move(code), std::move(message), {}});
  }

  const HomeRecipe& recipe_;
  const knowledge::KnowledgeBase& knowledge_;
  const PropertyTable& properties_;
  const LayoutOptions& options_;
  Layout layout_;
  BuiltHome home_;
  IdMaker ids_;
  std::string doorway_;
  std::vector<std::string> room_ids_;
  std::vector<WallSegment> inner_passages_;
  std::vector<std::vector<std::size_t>> room_locations_;  // furniture (location indexes) per room
  std::vector<std::string> location_kinds_;                // per location
  std::vector<std::size_t> placeable_;
  std::map<std::string, std::vector<std::size_t>> candidates_;
  std::vector<std::vector<Point2>> taken_spots_;  // where people stand, per room
};

}  // namespace

BuiltHome build_home(const HomeRecipe& recipe, const knowledge::KnowledgeBase& knowledge,
                     const PropertyTable& properties, const LayoutOptions& options) {
  return HomeAssembler(recipe, knowledge, properties, options).build();
}

}  // namespace errand::arena
