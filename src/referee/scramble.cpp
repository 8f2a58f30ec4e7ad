#include "errand/referee/scramble.hpp"

#include <algorithm>
#include <cmath>

#include "errand/common/text.hpp"
#include "errand/world/geometry.hpp"

namespace errand::referee {
namespace {

double uniform(std::mt19937_64& random) { return std::uniform_real_distribution<double>(0.0, 1.0)(random); }

bool kept(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// The placeable locations a category is usually found at: its usual places that are
// locations, and the placeable locations of its usual rooms.
std::vector<std::string> usual_locations(const world::World& truth, const std::string& category) {
  std::vector<std::string> locations;
  const auto& knowledge = truth.knowledge();
  if (!knowledge) return locations;
  auto id = knowledge->find(category);
  if (!id) return locations;
  for (const auto& place : knowledge->usual_places(*id)) {
    for (const auto& ref : truth.find_all(place)) {
      if (ref.kind == world::EntityKind::location) {
        if (const auto* location = truth.location(ref.id); location && location->placeable)
          locations.push_back(ref.id);
      } else if (ref.kind == world::EntityKind::room) {
        for (const auto& location : truth.semantic().locations) {
          const auto* room = truth.room_of(location.id);
          if (location.placeable && room && room->id == ref.id) locations.push_back(location.id);
        }
      }
    }
  }
  return locations;
}

std::vector<std::string> placeable_locations(const world::World& truth) {
  std::vector<std::string> locations;
  for (const auto& location : truth.semantic().locations) {
    if (location.placeable) locations.push_back(location.id);
  }
  return locations;
}

bool put_on(world::World& truth, const std::string& object_id, const std::string& location_id) {
  world::UpdateRequest update;
  update.move_object(object_id, {location_id, world::Relation::on, truth.position_of(location_id)});
  return truth.apply(update).applied;
}

// A free spot somewhere in a room, for a person who walked elsewhere.
std::optional<world::Point2> free_spot_in(const world::World& truth, const world::Room& room,
                                          std::mt19937_64& random) {
  world::Box2 box = world::bounding_box(room.outline);
  for (int attempt = 0; attempt < 40; ++attempt) {
    world::Point2 spot{box.min.x + uniform(random) * (box.max.x - box.min.x),
                       box.min.y + uniform(random) * (box.max.y - box.min.y)};
    if (!world::covers(room.outline, spot)) continue;
    if (truth.is_free(world::Pose2D{spot.x, spot.y, 0.0}, 0.35)) return spot;
  }
  return std::nullopt;
}

}  // namespace

// Is the location closed to newcomers: itself, or in a room that is?
bool closed(const world::World& truth, const std::string& location_id,
            const std::vector<std::string>& closed_places) {
  if (kept(closed_places, location_id)) return true;
  const world::Room* room = truth.room_of(location_id);
  return room != nullptr && kept(closed_places, room->id);
}

void drop_closed(const world::World& truth, std::vector<std::string>& locations,
                 const std::vector<std::string>& closed_places) {
  locations.erase(std::remove_if(locations.begin(), locations.end(),
                                 [&](const std::string& id) { return closed(truth, id, closed_places); }),
                  locations.end());
}

bool move_object_somewhere(world::World& truth, const std::string& object_id, bool usual,
                           std::mt19937_64& random, const std::vector<std::string>& closed_places) {
  const world::Object* object = truth.object(object_id);
  if (object == nullptr) return false;
  std::vector<std::string> options =
      usual ? usual_locations(truth, object->category) : std::vector<std::string>{};
  drop_closed(truth, options, closed_places);
  if (options.empty()) {
    options = placeable_locations(truth);
    drop_closed(truth, options, closed_places);
  }
  options.erase(std::remove(options.begin(), options.end(), object->placement.location), options.end());
  if (options.empty()) return false;
  return put_on(truth, object_id, options[random() % options.size()]);
}

ScrambleReport scramble(world::World& truth, const std::vector<std::string>& keep_objects,
                        const std::vector<std::string>& keep_people,
                        const std::vector<std::string>& closed_places,
                        const std::vector<std::string>& described_places, const ScrambleOptions& options,
                        std::mt19937_64& random) {
  ScrambleReport report;
  // Ids first: moving and removing rebuild the world's entity lists.
  std::vector<std::string> objects;
  for (const auto& object : truth.semantic().objects) {
    if (!kept(keep_objects, object.id)) objects.push_back(object.id);
  }
  for (const auto& id : objects) {
    double draw = uniform(random);
    if (draw < options.gone_share) {
      world::UpdateRequest update;
      update.remove(id);
      if (truth.apply(update).applied) ++report.gone_objects;
    } else if (draw < options.gone_share + options.move_share) {
      if (move_object_somewhere(truth, id, uniform(random) < options.usual_place_share, random,
                                closed_places)) {
        ++report.moved_objects;
      }
    }
  }
  // Things the map never listed: copies of kinds the home has, put where such things go.
  const auto& listed = truth.semantic().objects;
  if (!listed.empty()) {
    std::vector<world::Object> newcomers;
    for (int i = 0; i < options.unlisted_objects; ++i) {
      world::Object object = listed[random() % listed.size()];
      object.id = "unlisted_" + std::to_string(i + 1);
      newcomers.push_back(std::move(object));
    }
    for (auto& object : newcomers) {
      auto locations = usual_locations(truth, object.category);
      drop_closed(truth, locations, closed_places);
      if (locations.empty()) {
        locations = placeable_locations(truth);
        drop_closed(truth, locations, closed_places);
      }
      if (locations.empty()) break;
      auto location = locations[random() % locations.size()];
      object.placement = {location, world::Relation::on, truth.position_of(location)};
      world::UpdateRequest update;
      update.add(object);
      if (truth.apply(update).applied) ++report.added_objects;
    }
  }
  std::vector<std::string> people;
  for (const auto& person : truth.semantic().people) {
    if (person.id != "operator" && !kept(keep_people, person.id)) people.push_back(person.id);
  }
  const auto& rooms = truth.semantic().rooms;
  for (const auto& id : people) {
    if (rooms.empty() || uniform(random) >= options.people_move_share) continue;
    const auto& room = rooms[random() % rooms.size()];
    if (kept(closed_places, room.id) || kept(described_places, room.id)) continue;
    auto spot = free_spot_in(truth, room, random);
    if (!spot) continue;
    bool near_described =
        std::any_of(described_places.begin(), described_places.end(), [&](const std::string& place) {
          const world::Location* location = truth.location(place);
          return location != nullptr && !location->footprint.empty() &&
                 world::distance_to_area(location->footprint, *spot) <= 2.5;
        });
    if (near_described) continue;
    world::UpdateRequest update;
    update.move_person(id, {spot->x, spot->y, uniform(random) * 6.283185307179586}, "");
    if (truth.apply(update).applied) ++report.moved_people;
  }
  return report;
}

}  // namespace errand::referee
