#include "errand/arena/robocup_import.hpp"

#include <algorithm>
#include <map>
#include <memory>

#include "errand/common/atomic_file.hpp"
#include "errand/common/text.hpp"
#include "errand/world/world.hpp"
#include "errand/world/world_folder.hpp"

namespace errand::arena {

namespace {

using knowledge::CategoryId;
using knowledge::KnowledgeBase;

std::string join_words(const std::vector<std::string>& words, std::size_t from) {
  std::string text;
  for (std::size_t i = from; i < words.size(); ++i) text += (text.empty() ? "" : " ") + words[i];
  return text;
}

bool is_a(const KnowledgeBase& knowledge, CategoryId id, std::string_view ancestor) {
  auto ancestor_id = knowledge.find_by_name(ancestor);
  return ancestor_id && knowledge.is_a(id, *ancestor_id);
}

std::string name_of(const KnowledgeBase& knowledge, std::string_view word, std::string_view fallback) {
  auto id = knowledge.find(word);
  return id ? knowledge.name(*id) : std::string(fallback);
}

Diagnostic note(std::string entity, std::string code, std::string message, SourceLocation where = {}) {
  return {Severity::warning, std::move(entity), std::move(code), std::move(message), std::move(where)};
}

// The knowledge-base room category a room's name names ("living room", "laundry"), else room.
std::string room_category(const std::string& name, const KnowledgeBase& knowledge) {
  auto id = knowledge.find(name);
  if (id && is_a(knowledge, *id, "room")) return knowledge.name(*id);
  return name_of(knowledge, "room", "room");
}

// Where each location stands: from the rooms file, else inferred. Returns the room index per
// location row, or no_room for a door of the home.
std::vector<std::size_t> rooms_of_locations(const ArenaSource& source,
                                            const std::vector<std::string>& categories,
                                            const KnowledgeBase& knowledge, const PropertyTable& properties,
                                            std::vector<Diagnostic>& notes) {
  const auto& rows = source.locations.rows;
  std::vector<std::size_t> rooms(rows.size(), no_room);
  auto room_index = [&](std::string_view name) {
    for (std::size_t r = 0; r < source.rooms.size(); ++r) {
      if (same_name(source.rooms[r].name, name)) return r;
    }
    return no_room;
  };
  auto doorway = knowledge.find_by_name("doorway");
  auto is_door = [&](std::size_t i) {
    auto id = knowledge.find(categories[i]);
    return properties.is_home_door_name(rows[i].name) || (id && doorway && knowledge.is_a(*id, *doorway));
  };
  if (!source.room_placements.empty()) {
    for (const auto& placement : source.room_placements) {
      std::size_t room = room_index(placement.room);
      for (const auto& location : placement.locations) {
        for (std::size_t i = 0; i < rows.size(); ++i) {
          if (same_name(rows[i].name, location.name)) rooms[i] = room;
        }
      }
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rooms[i] == no_room && !is_door(i)) {
        notes.push_back(
            note(id_from_name(rows[i].name), "location_made_home_door",
                 "'" + rows[i].name + "' is in no room of the rooms file, so it became a door of the home",
                 {source.locations_file, rows[i].line, 0}));
      }
    }
    return rooms;
  }
  std::vector<std::size_t> count(source.rooms.size(), 0);
  auto least_furnished = [&](const std::vector<std::size_t>& choices) {
    return *std::min_element(choices.begin(), choices.end(),
                             [&](std::size_t a, std::size_t b) { return count[a] < count[b]; });
  };
  std::vector<std::size_t> all_rooms(source.rooms.size());
  for (std::size_t r = 0; r < all_rooms.size(); ++r) all_rooms[r] = r;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (is_door(i)) continue;
    std::string why;
    std::size_t room = no_room;
    // A room's name inside the location's ("kitchen trash bin", "laundry table").
    std::string name = " " + normalize_name(rows[i].name) + " ";
    for (std::size_t r = 0; r < source.rooms.size() && room == no_room; ++r) {
      if (name.find(" " + normalize_name(source.rooms[r].name) + " ") != std::string::npos) {
        room = r;
        why = "its name names the room";
      }
    }
    // The knowledge base's usual places of its category.
    if (room == no_room) {
      if (auto id = knowledge.find(categories[i])) {
        std::vector<std::size_t> choices;
        for (const auto& place : knowledge.usual_places(*id)) {
          auto place_id = knowledge.find(place);
          for (std::size_t r = 0; r < source.rooms.size(); ++r) {
            auto room_id = knowledge.find(room_category(source.rooms[r].name, knowledge));
            bool same = same_name(place, source.rooms[r].name) ||
                        (place_id && room_id && *place_id == *room_id && knowledge.name(*room_id) != "room");
            if (same && std::find(choices.begin(), choices.end(), r) == choices.end()) choices.push_back(r);
          }
        }
        if (!choices.empty()) {
          room = least_furnished(choices);
          why = "a " + knowledge.singular(*id) + " usually stands there";
        }
      }
    }
    if (room == no_room) {
      room = least_furnished(all_rooms);
      why = "nothing says where it stands; it went to the room with the least furniture";
    }
    rooms[i] = room;
    ++count[room];
    notes.push_back(note(id_from_name(rows[i].name), "location_room_inferred",
                         "'" + rows[i].name + "' placed in '" + source.rooms[room].name + "': " + why +
                             " (give a rooms file with --rooms to say it)",
                         {source.locations_file, rows[i].line, 0}));
  }
  return rooms;
}

// A name with diacritics ("Gabriëlle") is kept as written; its plain spelling becomes a synonym,
// so that "Gabrielle", typed or heard, finds it too.
template <typename Entity>
void add_plain_spelling(Entity& entity) {
  std::string plain = without_diacritics(entity.name);
  if (plain == entity.name) return;
  bool known = std::any_of(entity.synonyms.begin(), entity.synonyms.end(),
                           [&](const std::string& synonym) { return same_name(synonym, plain); });
  if (!known) entity.synonyms.push_back(plain);
}

void add_plain_spellings(world::SemanticMap& map) {
  for (auto& room : map.rooms) add_plain_spelling(room);
  for (auto& location : map.locations) add_plain_spelling(location);
  for (auto& object : map.objects) add_plain_spelling(object);
  for (auto& person : map.people) add_plain_spelling(person);
}

}  // namespace

std::string location_category(std::string_view name, bool placeable, const KnowledgeBase& knowledge) {
  auto words = split_words(normalize_name(name));
  auto artifact = knowledge.find_by_name("artifact");
  auto grippable = knowledge.find_by_name("grippable_object");
  for (std::size_t from = 0; from < words.size(); ++from) {
    auto id = knowledge.find(join_words(words, from));
    if (!id) continue;
    bool furniture_like =
        artifact && knowledge.is_a(*id, *artifact) && !(grippable && knowledge.is_a(*id, *grippable));
    if (furniture_like || is_a(knowledge, *id, "doorway")) return knowledge.name(*id);
  }
  return placeable ? name_of(knowledge, "SurfaceArtifact", "surface_artifact")
                   : name_of(knowledge, "OtherFurniture", "other_furniture");
}

ArenaRecipe arena_recipe(const ArenaSource& source, const KnowledgeBase& default_knowledge,
                         const PropertyTable& properties) {
  ArenaRecipe result;
  result.notes = source.warnings;
  const auto& rows = source.locations.rows;
  const std::string grippable = name_of(default_knowledge, "GrippableObject", "grippable_object");

  // The arena's object categories, with their usual places from the default-category column.
  std::map<const ObjectClass*, std::string> category_of_class;
  std::vector<knowledge::CategorySpec> specs;
  for (const auto& object_class : source.classes) {
    std::string name = id_from_name(object_class.singular);
    category_of_class[&object_class] = name;
    std::vector<std::string> places;
    for (const auto& row : rows) {
      if (!row.category.empty() && find_class(source.classes, row.category) == &object_class)
        places.push_back(row.name);
    }
    result.recipe.category_places[name] = places;
    if (auto existing = default_knowledge.find_by_name(name)) {
      result.notes.push_back(note(name, "category_already_known",
                                  "the default knowledge base already has the category '" + name +
                                      "'; the arena's objects use it as it is",
                                  {source.objects_file, object_class.line, 0}));
      continue;
    }
    knowledge::CategorySpec spec;
    spec.name = name;
    spec.singular = object_class.singular;
    spec.plural = object_class.plural;
    spec.parents = {grippable};
    if (!places.empty()) spec.properties[std::string(knowledge::usual_places_key)] = places;
    specs.push_back(std::move(spec));
  }
  result.categories = specs;
  const KnowledgeBase knowledge = default_knowledge.extended(specs);

  std::vector<std::string> categories;
  for (const auto& row : rows) categories.push_back(location_category(row.name, row.placeable, knowledge));
  auto rooms = rooms_of_locations(source, categories, knowledge, properties, result.notes);
  const std::string doorway = name_of(knowledge, "doorway", "doorway");

  HomeRecipe& recipe = result.recipe;
  recipe.name = source.name;
  for (const auto& room : source.rooms)
    recipe.rooms.push_back({room.name, room_category(room.name, knowledge), {}});
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rooms[i] == no_room) {
      recipe.home_doors.push_back(rows[i].name);
      continue;
    }
    recipe.rooms[rooms[i]].furniture.push_back(
        {rows[i].name, rows[i].name, categories[i], rows[i].placeable});
  }
  for (const auto& object_class : source.classes) {
    for (const auto& object : object_class.objects) {
      recipe.objects.push_back({object.name, category_of_class[&object_class]});
    }
  }
  for (const auto& person : source.people) recipe.people.push_back(person.name);
  return result;
}

HomeWorld import_robocup(const ArenaSource& source, const KnowledgeBase& default_knowledge,
                         const PropertyTable& properties) {
  ArenaRecipe arena = arena_recipe(source, default_knowledge, properties);
  const KnowledgeBase knowledge = default_knowledge.extended(arena.categories);
  LayoutOptions options;
  options.seed = 1;
  options.grow_rooms_to_fit = true;
  BuiltHome built = build_home(arena.recipe, knowledge, properties, options);
  HomeWorld home{std::move(built.map), std::move(built.grid), std::move(arena.categories),
                 std::move(arena.notes)};
  home.notes.insert(home.notes.end(), built.notes.begin(), built.notes.end());
  add_plain_spellings(home.map);
  return home;
}

HomeWorld import_robocup(const std::filesystem::path& folder,
                         const std::optional<std::filesystem::path>& rooms_file) {
  ArenaSource source = load_arena_source(folder, rooms_file);
  return import_robocup(source, KnowledgeBase::load_default(), default_property_table());
}

HomeWorld onto_recorded_map(HomeWorld home, world::OccupancyGrid grid) {
  world::SemanticMap& map = home.map;
  world::Unplaced unplaced;
  unplaced.rooms = std::move(map.rooms);
  for (world::Room& room : unplaced.rooms) {
    room.outline.clear();
    room.proposed = false;
  }
  unplaced.locations = std::move(map.locations);
  for (world::Location& location : unplaced.locations) location.footprint.clear();
  unplaced.objects = std::move(map.objects);
  for (world::Object& object : unplaced.objects) object.placement.position.reset();
  std::size_t people = map.people.size();
  map = world::SemanticMap{.name = map.name, .unplaced = std::move(unplaced)};
  home.grid = std::move(grid);
  // Notes about where the invented floor plan put the people and the home's doors no longer hold.
  std::erase_if(home.notes, [](const Diagnostic& note) {
    return note.code == "home_door_left_out" || note.code == "person_without_spot" || note.code == "people_without_looks";
  });
  if (people > 0) {
    home.notes.push_back({Severity::warning, "", "people_left_out",
                          std::to_string(people) + " people of the arena were left out: the arena names them, "
                          "but where they stand is known only on the day; add them in the studio", {}});
  }
  return home;
}

void write_home_world(const std::filesystem::path& folder, const HomeWorld& home) {
  std::filesystem::create_directories(folder);
  write_file_atomically(folder / world::knowledge_file_name, knowledge::to_yaml(home.categories));
  world::World world(home.map, home.grid);
  world::WorldSaveOptions options;
  options.force_map = true;
  world::save_world(folder, world, options);
}

}  // namespace errand::arena
