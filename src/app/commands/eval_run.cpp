// `errand eval run`: carries out every command of a corpus on the simulated robot, each in a
// fresh simulation set up as a referee would (what the command names is there), and checks the
// outcome against the ground truth: where the object ended up, where the person was taken, that
// what was said is true (docs/planner.md).
//
//   errand eval run --corpus /work/shared/gpsr/dev.jsonl --from-expected
//   errand eval run --corpus commands.jsonl --faults default --json
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "simulation_run.hpp"
#include "errand/common/error.hpp"
#include "errand/common/progress.hpp"
#include "errand/common/text.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/frame_json.hpp"
#include "errand/planner/task_planner.hpp"
#include "errand/report/report.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/world/world_folder.hpp"

namespace {

using errand::same_name;
using errand::language::Frame;
using errand::language::PersonRef;
using errand::world::EntityKind;
using errand::world::Object;
using errand::world::Person;
using errand::world::Point2;
using errand::world::World;
using Json = nlohmann::ordered_json;

std::string readable(std::string text) {
  std::replace(text.begin(), text.end(), '_', ' ');
  return errand::normalize_name(text);
}

bool contains_words(const std::string& haystack, const std::string& needle) {
  return errand::normalize_name(haystack).find(readable(needle)) != std::string::npos;
}

// What the outcome must show once the run is over, checked against the ground truth.
struct Check {
  enum class Kind { object_with_person, object_on_place, object_in_hand, person_at_place, said };
  Kind kind = Kind::said;
  std::string object_id;
  std::string person_id;    // for object_with_person: "operator" or a person id
  std::string place_id;     // room or location
  std::string said;         // words a line the robot said must contain
  std::string description;  // for the reason when it fails
  // Any object of this name (or category) counts, and any person fitting `person`: a referee
  // accepts the plate that is there, not only the one they put.
  std::string object_name = {};
  std::string object_category = {};
  std::optional<PersonRef> person = {};
};

// Does the person fit the description (where they are aside)?
bool fits(const Person& person, const PersonRef& description) {
  auto same = [](const std::string& want, const std::string& have) { return want.empty() || same_name(want, have); };
  bool clothing = !description.clothing;
  if (description.clothing) {
    for (const auto& worn : person.clothing) {
      clothing |= same(description.clothing->color, worn.color) && same(description.clothing->garment, worn.garment);
    }
  }
  return same(description.name, person.name) && same(description.pose, person.pose) &&
         same(description.gesture, person.gesture) && clothing;
}

// Sets the ground truth up so that what a command names is there, and writes down what a
// referee will check afterwards.
class Referee {
 public:
  // reach: how far from a location's footprint the robot counts a person as at it (the
  // simulator's arm reach).
  Referee(World truth, std::uint64_t seed, double reach) : truth_(std::move(truth)), random_(seed), reach_(reach) {
    for (const auto& person : truth_.semantic().people) {
      if (!person.name.empty()) name_pool_.push_back(person.name);
    }
  }

  // Returns an empty string when every frame could be set up, else why not.
  std::string set_up(const std::vector<Frame>& frames) {
    for (const auto& frame : frames) {
      auto problem = set_up(frame);
      if (!problem.empty()) return problem;
    }
    return {};
  }

  World& truth() { return truth_; }
  // What the robot will hear when it listens, in order.
  const std::vector<std::string>& answers() const { return answers_; }
  const std::vector<Check>& checks() const { return checks_; }

 private:
  struct PersonSlot {
    PersonRef description;
    std::string id;
  };

  std::string set_up(const Frame& frame) {
    const auto& task = frame.task;
    if (task == "navigate") {
      if (!same_name(frame.to, "me")) current_place_ = frame.to;
    } else if (task == "find_object" || task == "grab") {
      std::string place = task == "grab" ? frame.from : frame.at;
      bool refers_back = task == "grab" && place.empty() && !it_.empty() && matches_it(frame);
      if (!refers_back) {
        auto id = ensure_object(frame.object, frame.category, place.empty() ? current_place_ : place);
        if (id.empty()) return "no object '" + (frame.object.empty() ? frame.category : frame.object) + "' can be put there";
        it_ = id;
      }
      if (task == "grab") {
        holding_ = it_;
        holding_frame_ = frame;
      }
      if (const auto* object = truth_.object(it_)) current_place_ = truth_.name_of(object->placement.location);
    } else if (task == "place") {
      if (!holding_.empty()) {
        auto check = object_check(Check::Kind::object_on_place, holding_);
        check.place_id = place_id(frame.on);
        check.description = "the " + truth_.name_of(holding_) + " on the " + frame.on;
        checks_.push_back(check);
      }
      holding_.clear();
      current_place_ = frame.on;
    } else if (task == "deliver") {
      if (holding_.empty()) return {};
      auto check = object_check(Check::Kind::object_with_person, holding_);
      if (frame.to_person && frame.to_person->me) {
        check.person_id = "operator";
        check.description = "the " + truth_.name_of(holding_) + " handed to the operator";
      } else if (frame.to_person) {
        check.person_id = ensure_person(*frame.to_person);
        check.person = *frame.to_person;
        check.description = "the " + truth_.name_of(holding_) + " handed to " + describe(*frame.to_person);
      } else {
        check.kind = Check::Kind::object_on_place;
        check.place_id = place_id(frame.to);
        check.description = "the " + truth_.name_of(holding_) + " at the " + frame.to;
        current_place_ = frame.to;
        const auto* location = truth_.location(check.place_id);
        if (location != nullptr && !location->placeable) {
          // "bring it to the exit": nothing to put it on there, so it stays in the robot's hand.
          check.kind = Check::Kind::object_in_hand;
          check.description = "the " + truth_.name_of(holding_) + " carried to the " + frame.to;
          checks_.push_back(check);
          return {};
        }
      }
      checks_.push_back(check);
      holding_.clear();
    } else if (task == "hear") {
      // "hear next task": the operator says it when the robot listens.
      if (!frame.text.empty()) answers_.push_back(frame.text);
    } else if (task == "find_person" || task == "greet" || task == "answer" || task == "follow" || task == "guide") {
      // "the person in front of you" is whoever stands there: the operator, unless the command
      // took the robot elsewhere first.
      bool in_front = frame.person && same_name(frame.person->at, "here");
      if (frame.person && !frame.person->me && !frame.person->empty() && !in_front) {
        auto person = *frame.person;
        if (person.at.empty() && !frame.from.empty()) person.at = frame.from;
        auto id = ensure_person(person);
        if ((task == "guide" || task == "follow") && !frame.to.empty() && !same_name(frame.to, "me")) {
          checks_.push_back({Check::Kind::person_at_place, "", id, place_id(frame.to), "", describe(person) + " taken to the " + frame.to});
          current_place_ = frame.to;
        }
      }
      if (task == "greet") checks_.push_back({Check::Kind::said, "", "", "", "hello", "a greeting"});
    } else if (task == "talk") {
      if (frame.to_person && !frame.to_person->me) ensure_person(*frame.to_person);
    } else if (task == "count") {
      return set_up_count(frame);
    } else if (task == "describe") {
      return set_up_describe(frame);
    } else if (task == "tell_info") {
      return set_up_tell_info(frame);
    }
    return {};
  }

  Check object_check(Check::Kind kind, const std::string& id) const {
    Check check;
    check.kind = kind;
    check.object_id = id;
    if (const auto* object = truth_.object(id)) {
      check.object_name = holding_frame_.object.empty() ? std::string{} : object->name;
      check.object_category = holding_frame_.object.empty() ? holding_frame_.category : std::string{};
    }
    return check;
  }

  bool matches_it(const Frame& frame) const {
    const auto* object = truth_.object(it_);
    if (object == nullptr) return false;
    if (!frame.object.empty()) return same_name(object->name, frame.object);
    return frame.category.empty() || truth_.category_matches(object->category, frame.category);
  }

  std::string place_id(const std::string& word) const {
    if (word.empty()) return {};
    for (const auto& ref : truth_.find_all(word)) {
      if (ref.kind == EntityKind::room || ref.kind == EntityKind::location || ref.kind == EntityKind::door) return ref.id;
    }
    return {};
  }

  // A location that can hold objects at the place: the location itself when objects can stand
  // on it, else one in its room ("go to the coat rack, then find a toy": a referee puts the toy
  // somewhere in the coat rack's room; for a door, the room it opens from).
  std::string placeable_location_at(const std::string& place) {
    auto id = place_id(place);
    if (id.empty()) return {};
    if (const auto* location = truth_.location(id); location != nullptr && location->placeable) return location->id;
    const auto* place_room = truth_.room_of(id);
    if (place_room == nullptr) return {};
    std::vector<std::string> options;
    for (const auto& location : truth_.semantic().locations) {
      const auto* room = truth_.room_of(location.id);
      if (location.placeable && room != nullptr && room->id == place_room->id) options.push_back(location.id);
    }
    if (options.empty()) return {};
    return options[random_() % options.size()];
  }

  bool object_matches(const Object& object, const std::string& name, const std::string& category) const {
    if (!name.empty()) return same_name(object.name, name) || object.id == name;
    return truth_.category_matches(object.category, category);
  }

  bool at_place(const Object& object, const std::string& place) const {
    auto id = place_id(place);
    if (id.empty() || object.placement.location.empty()) return false;
    if (object.placement.location == id) return true;
    const auto* room = truth_.room_of(object.id);
    return truth_.room(id) != nullptr && room != nullptr && room->id == id;
  }

  // The id of an object that matches, standing at the place (moved or added there when needed).
  std::string ensure_object(const std::string& name, const std::string& category, const std::string& place) {
    std::vector<const Object*> matching;
    for (const auto& object : truth_.semantic().objects) {
      if (object_matches(object, name, category)) matching.push_back(&object);
    }
    for (const auto* object : matching) {
      if (place.empty() || at_place(*object, place)) return object->id;
    }
    std::string location = place.empty() ? std::string{} : placeable_location_at(place);
    if (location.empty()) {
      if (!matching.empty()) return matching.front()->id;
      // Nowhere said: anywhere an object can stand.
      for (const auto& candidate : truth_.semantic().locations) {
        if (candidate.placeable) {
          location = candidate.id;
          break;
        }
      }
      if (location.empty()) return {};
    }
    errand::world::ObjectPlacement placement;
    placement.location = location;
    placement.position = truth_.position_of(location);
    errand::world::UpdateRequest update;
    std::string id;
    if (!matching.empty()) {
      id = matching[random_() % matching.size()]->id;
      update.move_object(id, placement);
    } else {
      Object object;
      id = "referee_object_" + std::to_string(++added_);
      object.id = id;
      object.name = name.empty() ? category : name;
      object.category = category.empty() ? truth_.category_of(name) : category;
      if (object.category.empty()) object.category = "object";
      object.size = errand::world::Size3{0.1, 0.1, 0.1};
      object.weight = 0.2;
      object.placement = placement;
      update.add(object);
    }
    if (!truth_.apply(update).applied) return {};
    return id;
  }

  static std::string describe(const PersonRef& person) {
    if (person.me) return "the operator";
    if (!person.name.empty()) return person.name;
    std::string text = "the person";
    if (!person.pose.empty()) text += " " + person.pose;
    if (!person.gesture.empty()) text += " " + readable(person.gesture);
    if (person.clothing) text += " in a " + person.clothing->color + " " + person.clothing->garment;
    return text;
  }

  static bool agrees(const PersonRef& a, const PersonRef& b) {
    auto same = [](const std::string& x, const std::string& y) { return x.empty() || y.empty() || same_name(x, y); };
    bool clothing = !a.clothing || !b.clothing ||
                    (same(a.clothing->color, b.clothing->color) && same(a.clothing->garment, b.clothing->garment));
    return same(a.name, b.name) && same(a.gesture, b.gesture) && same(a.pose, b.pose) && clothing;
  }

  // A free spot for a person near a point, inside the room when one is given.
  // Not at a place another description of this command names: the newcomer at the entrance
  // must not become "the person at the reception desk" beside it.
  Point2 free_spot_near(Point2 point, const std::string& room_id, double max_radius = 2.5,
                        const std::string& own_place = {}) const {
    std::vector<const errand::world::Location*> claimed;
    for (const auto& slot : people_) {
      const auto* location = truth_.location(place_id(slot.description.at));
      if (location != nullptr && !location->footprint.empty() && location->id != own_place) claimed.push_back(location);
    }
    auto at_claimed_place = [&](Point2 spot) {
      return std::any_of(claimed.begin(), claimed.end(), [&](const auto* location) {
        return errand::world::distance_to_area(location->footprint, spot) <= reach_ + 0.3;
      });
    };
    for (double radius = 0.0; radius <= max_radius; radius += 0.25) {
      for (int k = 0; k < 16; ++k) {
        double angle = k * 3.14159265358979 / 8.0;
        Point2 candidate{point.x + radius * std::cos(angle), point.y + radius * std::sin(angle)};
        if (!truth_.is_free(errand::world::Pose2D{candidate.x, candidate.y, 0.0}, 0.3)) continue;
        if (at_claimed_place(candidate)) continue;
        if (!room_id.empty()) {
          const auto* room = truth_.room_at(candidate);
          if (room == nullptr || room->id != room_id) continue;
        }
        return candidate;
      }
      if (radius == 0.0) continue;
    }
    return point;
  }

  // The id of a person who fits the description, standing where it says (or where the command
  // is at), added when nobody fits. The same description later means the same person.
  std::string ensure_person(PersonRef description) {
    for (auto& slot : people_) {
      if (agrees(slot.description, description) &&
          (description.name.empty() || !slot.description.name.empty()) &&
          (description.at.empty() || slot_is_at(slot, description.at))) {
        return slot.id;
      }
    }
    std::string place = description.at.empty() ? current_place_ : description.at;
    auto id_of_place = place_id(place);
    if (description.name.empty()) {
      // "the person at the trash bin" when someone who fits stands there already: a referee
      // means them, not a newcomer beside them.
      if (auto present = person_present_at(description, id_of_place); !present.empty()) {
        description.at = place;
        people_.push_back({description, present});
        return present;
      }
    }
    Point2 where{};
    double max_radius = 2.5;
    std::string location_id;
    std::string room_id;
    if (const auto* location = truth_.location(id_of_place)) {
      location_id = location->id;
      const auto* room = truth_.room_of(location->id);
      room_id = room ? room->id : std::string{};
      where = truth_.position_of(location->id).value_or(Point2{});
    } else if (truth_.room(id_of_place) != nullptr) {
      room_id = id_of_place;
      where = truth_.position_of(id_of_place).value_or(Point2{});
    } else if (truth_.door(id_of_place) != nullptr) {
      // "the person at the entrance": beside the door, inside the home.
      const auto* room = truth_.room_of(id_of_place);
      room_id = room ? room->id : std::string{};
      where = truth_.position_of(id_of_place).value_or(Point2{});
      max_radius = 2.0 * reach_;
    } else if (!truth_.semantic().rooms.empty()) {
      room_id = truth_.semantic().rooms.front().id;
      where = truth_.position_of(room_id).value_or(Point2{});
    }
    Person person;
    std::string existing;
    if (!description.name.empty()) {
      for (const auto& known : truth_.semantic().people) {
        if (same_name(known.name, description.name)) existing = known.id;
      }
    }
    if (!existing.empty()) person = *truth_.person(existing);
    else person.id = "referee_person_" + std::to_string(++added_);
    person.name = !description.name.empty() ? description.name : person.name;
    if (person.name.empty()) person.name = name_pool_.empty() ? "Alex" : name_pool_[random_() % name_pool_.size()];
    static const char* poses[] = {"standing", "sitting"};
    person.pose = !description.pose.empty() ? description.pose : (person.pose.empty() ? poses[random_() % 2] : person.pose);
    if (!description.gesture.empty()) person.gesture = description.gesture;
    if (description.clothing) person.clothing = {{description.clothing->color, description.clothing->garment}};
    auto spot = free_spot_near(where, room_id, max_radius, id_of_place);
    person.position = errand::world::Pose2D{spot.x, spot.y, 0.0};
    person.location = location_id;
    errand::world::UpdateRequest update;
    update.put(person);
    if (!truth_.apply(update).applied) return {};
    description.at = place;
    people_.push_back({description, person.id});
    return person.id;
  }

  // Someone of the ground truth who fits the description and whom the robot would count as at
  // the location (on it, or within reach of its footprint), and whom no other description took.
  // When several fit, the one nearest the location stays and a referee asks the others to step
  // aside, so that the description names one person.
  std::string person_present_at(const PersonRef& description, const std::string& location_id) {
    const auto* location = truth_.location(location_id);
    if (location == nullptr || location->footprint.empty()) return {};
    std::vector<std::pair<double, std::string>> present;  // (distance to the footprint, id)
    for (const auto& person : truth_.semantic().people) {
      bool taken = std::any_of(people_.begin(), people_.end(), [&](const PersonSlot& slot) { return slot.id == person.id; });
      double distance = errand::world::distance_to_area(location->footprint, person.position.position());
      bool there = person.location == location->id || distance <= reach_;
      if (!taken && there && person.id != "operator" && fits(person, description)) {
        present.emplace_back(distance, person.id);
      }
    }
    if (present.empty()) return {};
    std::sort(present.begin(), present.end());
    // A copy: moving a person rebuilds the world's entity lists, and `location` points into them.
    const errand::world::Location place = *location;
    for (std::size_t i = 1; i < present.size(); ++i) step_aside(present[i].second, place);
    return present.front().second;
  }

  // Moves a person to a free spot in their room out of reach of the location: at no location
  // at all when there is such a spot (so that they do not become "the person at" another place
  // the command names), else just away from this one.
  void step_aside(const std::string& person_id, const errand::world::Location& location) {
    if (!step_aside(person_id, location, true)) step_aside(person_id, location, false);
  }

  bool near_any_location(Point2 spot) const {
    return std::any_of(truth_.semantic().locations.begin(), truth_.semantic().locations.end(), [&](const auto& other) {
      return !other.footprint.empty() && errand::world::distance_to_area(other.footprint, spot) <= reach_ + 0.3;
    });
  }

  bool step_aside(const std::string& person_id, const errand::world::Location& location, bool away_from_all) {
    const auto* person = truth_.person(person_id);
    if (person == nullptr) return false;
    Point2 from = person->position.position();
    const auto* room = truth_.room_at(from);
    for (double radius = 1.0; radius <= 4.0; radius += 0.5) {
      for (int k = 0; k < 16; ++k) {
        double angle = k * 3.14159265358979 / 8.0;
        Point2 spot{from.x + radius * std::cos(angle), from.y + radius * std::sin(angle)};
        if (errand::world::distance_to_area(location.footprint, spot) <= reach_ + 0.3) continue;
        if (away_from_all && near_any_location(spot)) continue;
        if (!truth_.is_free(errand::world::Pose2D{spot.x, spot.y, 0.0}, 0.3)) continue;
        const auto* spot_room = truth_.room_at(spot);
        if (room != nullptr && (spot_room == nullptr || spot_room->id != room->id)) continue;
        Person moved = *person;
        moved.position = errand::world::Pose2D{spot.x, spot.y, person->position.yaw};
        moved.location.clear();
        errand::world::UpdateRequest update;
        update.put(moved);
        return truth_.apply(update).applied;
      }
    }
    return false;
  }

  bool slot_is_at(const PersonSlot& slot, const std::string& place) const {
    if (same_name(slot.description.at, place)) return true;
    const auto* person = truth_.person(slot.id);
    if (person == nullptr) return false;
    auto id = place_id(place);
    if (person->location == id) return true;
    const auto* room = truth_.room_at(person->position.position());
    return room != nullptr && room->id == id;
  }

  std::string set_up_count(const Frame& frame) {
    auto place = frame.at.empty() ? current_place_ : frame.at;
    auto id = place_id(place);
    if (id.empty()) return "no place '" + place + "' to count at";
    std::size_t count = 0;
    if (frame.what == "persons") {
      PersonRef description = frame.person.value_or(PersonRef{});
      description.at = place;
      // At least one person fits; a second one sometimes, so counts are not always 1.
      std::size_t wanted = 1 + random_() % 2;
      for (std::size_t i = 0; i < wanted; ++i) {
        auto copy = description;
        copy.name = "";
        people_.clear();  // each counted person is another one
        ensure_person(copy);
      }
      for (const auto& person : truth_.semantic().people) {
        if (person.id == "operator") continue;
        const auto* room = truth_.room_at(person.position.position());
        bool here = person.location == id || (room != nullptr && room->id == id);
        if (!truth_.location(id) && !(room != nullptr && room->id == id)) here = false;
        PersonRef seen;
        seen.pose = person.pose;
        seen.gesture = person.gesture;
        bool fits = here && (!frame.person || ((frame.person->pose.empty() || same_name(frame.person->pose, person.pose)) &&
                                               (frame.person->gesture.empty() || same_name(frame.person->gesture, person.gesture)) &&
                                               (!frame.person->clothing || wears(person, *frame.person->clothing))));
        count += fits ? 1 : 0;
      }
    } else {
      if (ensure_object(frame.object, frame.category, place).empty()) return "nothing to count can be put on the " + place;
      for (const auto& object : truth_.semantic().objects) {
        if (object_matches(object, frame.object, frame.category) && at_place(object, place)) ++count;
      }
    }
    checks_.push_back({Check::Kind::said, "", "", "", (count == 1 ? "there is 1 " : "there are " + std::to_string(count) + " "),
                       "the true count (" + std::to_string(count) + ")"});
    return {};
  }

  static bool wears(const Person& person, const errand::language::Clothing& clothing) {
    for (const auto& worn : person.clothing) {
      if ((clothing.color.empty() || same_name(worn.color, clothing.color)) &&
          (clothing.garment.empty() || same_name(worn.garment, clothing.garment))) {
        return true;
      }
    }
    return false;
  }

  std::string set_up_describe(const Frame& frame) {
    auto place = frame.at.empty() ? current_place_ : frame.at;
    auto location = placeable_location_at(place);
    if (location.empty()) return "no place '" + place + "' to look at";
    if (ensure_object(frame.object, frame.category, place).empty()) return "nothing to compare can be put on the " + place;
    auto property = errand::normalize_name(frame.property);
    bool largest = property == "biggest" || property == "largest" || property == "heaviest";
    auto measure = [&](const Object& object) -> std::optional<double> {
      if (property == "heaviest" || property == "lightest") return object.weight;
      if (!object.size) return std::nullopt;
      if (property == "thinnest") return object.size->thickness();
      return object.size->volume();
    };
    const Object* best = nullptr;
    double best_value = 0.0;
    for (const auto& object : truth_.semantic().objects) {
      if (!at_place(object, place) || !object_matches(object, "", frame.category)) continue;
      auto value = measure(object);
      if (!value) continue;
      if (!best || (largest ? *value > best_value : *value < best_value)) {
        best = &object;
        best_value = *value;
      }
    }
    if (best == nullptr) return "nothing measurable on the " + place;
    checks_.push_back({Check::Kind::said, "", "", "", "is the " + best->name, "the " + frame.property + " is the " + best->name});
    return {};
  }

  std::string set_up_tell_info(const Frame& frame) {
    if (!frame.about) return "nobody to tell about";
    auto about = ensure_person(*frame.about);
    auto* person = truth_.person(about);
    if (person == nullptr) return "the person to tell about could not be placed";
    if (frame.info == "gesture" && person->gesture.empty()) {
      static const char* gestures[] = {"waving", "raising_left_arm", "pointing_right"};
      Person changed = *person;
      changed.gesture = gestures[random_() % 3];
      errand::world::UpdateRequest update;
      update.put(changed);
      (void)truth_.apply(update);
      person = truth_.person(about);
    }
    std::string value = frame.info == "name" ? person->name : frame.info == "pose" ? person->pose : person->gesture;
    if (frame.to_person && !frame.to_person->me) ensure_person(*frame.to_person);  // invalidates `person`
    checks_.push_back({Check::Kind::said, "", "", "", "the person", "the " + frame.info + " (" + value + ")"});
    checks_.back().said = readable(value);
    return {};
  }

  World truth_;
  std::mt19937_64 random_;
  double reach_;
  std::vector<std::string> name_pool_;
  std::vector<PersonSlot> people_;
  std::vector<Check> checks_;
  std::vector<std::string> answers_;
  std::string current_place_;
  std::string it_;
  std::string holding_;
  Frame holding_frame_;
  int added_ = 0;
};

struct EvalOptions {
  std::string corpus;
  std::string world;
  std::string faults = "none";
  std::uint64_t seed = 1;
  bool json = false;
  bool from_expected = false;
  bool trace = false;
  std::string config;
  double min_rate = 0.0;
  std::size_t limit = 0;
  bool quiet = false;
  std::string report;  // HTML report file
};

EvalOptions& options() {
  static EvalOptions shared;
  return shared;
}

struct CommandOutcome {
  std::string id;
  std::string type;
  bool ok = false;
  std::string reason;
  double sim_time = 0.0;
};

// Did the robot take this object in its hand during the run (a grab step reported it)?
bool moved(const errand::app::SimulationResult& result, const std::string& object_id) {
  for (const auto& step : result.report.steps) {
    if (step.info.type != "grab") continue;
    for (const auto& item : step.results) {
      if (item.key == "object_id" && item.value == object_id) return true;
    }
  }
  return false;
}

// Did the run leave the world as the checks say?
std::string first_failed_check(const std::vector<Check>& checks, errand::app::SimulationResult& result) {
  const auto& truth = result.robot->ground_truth();
  for (const auto& check : checks) {
    switch (check.kind) {
      case Check::Kind::object_with_person: {
        bool handed = false;
        std::string holder = result.robot->holder_of(check.object_id);
        for (const auto& object : truth.semantic().objects) {
          bool same_object = object.id == check.object_id ||
                             (!check.object_name.empty() && same_name(object.name, check.object_name)) ||
                             (!check.object_category.empty() && truth.category_matches(object.category, check.object_category));
          if (!same_object) continue;
          auto who = result.robot->holder_of(object.id);
          if (who.empty() || who == "robot") continue;
          if (who == check.person_id) handed = true;
          if (check.person && check.person_id != "operator") {
            if (const auto* person = truth.person(who); person != nullptr && fits(*person, *check.person)) handed = true;
          }
        }
        if (!handed) return "expected " + check.description + ", but " + (holder.empty() ? std::string("nobody") : holder) + " holds it";
        break;
      }
      case Check::Kind::object_on_place: {
        bool there = false;
        for (const auto& object : truth.semantic().objects) {
          bool same_object = object.id == check.object_id ||
                             (!check.object_name.empty() && same_name(object.name, check.object_name)) ||
                             (!check.object_category.empty() && truth.category_matches(object.category, check.object_category));
          if (!same_object || !result.robot->holder_of(object.id).empty()) continue;
          // Only an object that moved counts: one that stood there already proves nothing.
          if (object.id != check.object_id && !object.id.empty() && object.placement.location == check.place_id &&
              !moved(result, object.id)) {
            continue;
          }
          const auto* room = truth.room_of(object.id);
          there |= object.placement.location == check.place_id ||
                   (truth.room(check.place_id) != nullptr && room != nullptr && room->id == check.place_id);
        }
        if (!there) return "expected " + check.description;
        break;
      }
      case Check::Kind::object_in_hand:
        if (result.held_object != check.object_id) return "expected the robot to hold " + check.description;
        break;
      case Check::Kind::person_at_place: {
        const auto* person = truth.person(check.person_id);
        if (person == nullptr) return "expected " + check.description;
        auto where = person->position.position();
        bool there = false;
        if (const auto* location = truth.location(check.place_id)) {
          auto point = truth.position_of(location->id);
          there = (!location->footprint.empty() && errand::world::distance_to_area(location->footprint, where) <= 2.5) ||
                  (point && errand::world::distance(*point, where) <= 2.5);
        } else if (const auto* room = truth.room_at(where)) {
          there = room->id == check.place_id;
        }
        if (!there) return "expected " + check.description;
        break;
      }
      case Check::Kind::said: {
        bool found = false;
        for (const auto& line : result.speech) found |= contains_words(line.text, check.said);
        if (!found) return "expected the robot to say " + check.description;
        break;
      }
    }
  }
  return {};
}

std::string first_failure(const errand::planner::Report& report) {
  if (report.refused && !report.refusals.empty()) return report.refusals.front();
  for (const auto& frame : report.frames) {
    if (!errand::planner::counts_as_done(frame.outcome)) {
      return frame.said + ": " + std::string(errand::planner::to_string(frame.outcome)) + " (" + frame.message + ")";
    }
  }
  return report.stopped ? "stopped" : "not carried out";
}

int run_eval(const EvalOptions& o) {
  auto folder = o.world.empty() ? errand::app::default_world_folder() : std::filesystem::path(o.world);
  auto loaded = errand::world::load_world(folder);
  std::unique_ptr<errand::language::Parser> parser;
  if (!o.from_expected) {
    parser = std::make_unique<errand::language::Parser>(errand::language::vocabulary_for_world(folder),
                                                        errand::language::load_language_file(errand::language::default_language_file()));
  }
  auto sim_options = errand::sim::default_sim_options(o.faults);
  auto planner_config = errand::app::planner_config_from(o.config);
  std::ifstream in(o.corpus, std::ios::binary);
  if (!in) throw errand::LoadError({o.corpus, 0, 0}, "cannot read the corpus");
  std::vector<CommandOutcome> outcomes;
  std::string line;
  std::size_t line_number = 0;
  auto started = std::chrono::steady_clock::now();
  auto lines = errand::count_lines(o.corpus);
  errand::Progress progress("eval run", o.limit > 0 ? std::min(o.limit, lines) : lines, o.quiet || o.trace);
  errand::report::RunRecorder report(o.report, o.corpus);
  // Every command gets its line in --json, whatever became of it (not understood, the referee
  // could not set it up, or it ran).
  auto record = [&](CommandOutcome outcome) {
    Json out = {{"id", outcome.id}, {"type", outcome.type}, {"ok", outcome.ok}, {"reason", outcome.reason}};
    if (outcome.sim_time > 0) out["sim_time"] = outcome.sim_time;  // none when it never ran
    if (o.json) {
      std::printf("%s\n", out.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
      std::fflush(stdout);
    }
    report.add(out);
    progress.step(outcome.ok);
    outcomes.push_back(std::move(outcome));
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (errand::trim(line).empty()) continue;
    if (o.limit > 0 && outcomes.size() >= o.limit) break;
    CommandOutcome outcome;
    nlohmann::json entry;
    try {
      entry = nlohmann::json::parse(line);
      if (!entry.is_object()) throw std::invalid_argument("a line must be a JSON object");
    } catch (const std::exception& error) {
      throw errand::LoadError({o.corpus, line_number, 0}, std::string("not a JSON object: ") + error.what());
    }
    outcome.id = entry.value("id", "line-" + std::to_string(line_number));
    outcome.type = entry.value("type", "");
    std::vector<Frame> frames;
    try {
      if (o.from_expected) {
        if (!entry.contains("expected")) throw std::invalid_argument("no 'expected' frames");
        frames = errand::planner::frames_from_json(entry["expected"]);
      } else {
        auto parsed = parser->parse(entry.value("text", ""));
        if (!parsed.ok) throw std::invalid_argument("not understood: " + parsed.error);
        frames = parsed.steps;
      }
    } catch (const std::exception& error) {
      outcome.reason = error.what();
      if (outcome.type.empty()) outcome.type = "unparsed";
      record(std::move(outcome));
      continue;
    }
    if (outcome.type.empty()) outcome.type = frames.empty() ? "empty" : frames.front().task;
    Referee referee(loaded.world, o.seed * 1000003 + line_number, sim_options.config.reach);
    auto problem = referee.set_up(frames);
    if (!problem.empty()) {
      outcome.reason = "referee could not set the world up: " + problem;
      record(std::move(outcome));
      continue;
    }
    errand::app::SimulationRequest request;
    request.map = &loaded.world;
    request.knowledge = loaded.knowledge;
    request.ground_truth = referee.truth();
    request.sim = sim_options;
    request.sim.seed = o.seed * 7919 + line_number;
    request.planner = planner_config;
    request.heard = referee.answers();
    if (o.trace) {
      // Why a command failed is in its event log: the same lines `errand run` prints.
      std::fprintf(stderr, "== %s\n", outcome.id.c_str());
      request.sink = [](const errand::planner::PlannerEvent& event) {
        std::fprintf(stderr, "%s\n", errand::planner::to_text_line(event).c_str());
      };
    }
    auto result = errand::app::run_in_simulation(std::move(request), frames);
    outcome.sim_time = result.sim_time;
    if (!result.report.carried_out) {
      outcome.reason = first_failure(result.report);
    } else {
      outcome.reason = first_failed_check(referee.checks(), result);
      outcome.ok = outcome.reason.empty();
      if (!outcome.ok) outcome.reason = "reported done, but " + outcome.reason;
    }
    record(std::move(outcome));
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_type;  // type -> (ok, total)
  std::size_t ok = 0;
  for (const auto& outcome : outcomes) {
    auto& entry = by_type[outcome.type];
    entry.second += 1;
    entry.first += outcome.ok ? 1 : 0;
    ok += outcome.ok ? 1 : 0;
  }
  double rate = outcomes.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(outcomes.size());
  progress.finish();
  Json types = Json::object();
  for (const auto& [type, counts] : by_type) types[type] = {{"ok", counts.first}, {"total", counts.second}};
  Json summary = {{"summary", true}, {"total", outcomes.size()}, {"ok", ok}, {"rate", rate},
                  {"faults", o.faults}, {"seconds", seconds}, {"by_type", types}};
  report.add(summary);
  report.write();
  if (o.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf("%-32s %6s %6s %7s\n", "command type", "ok", "total", "rate");
    for (const auto& [type, counts] : by_type) {
      std::printf("%-32s %6zu %6zu %6.1f%%\n", type.c_str(), counts.first, counts.second,
                  100.0 * static_cast<double>(counts.first) / static_cast<double>(counts.second));
    }
    std::printf("%-32s %6zu %6zu %6.1f%%\n", "all", ok, outcomes.size(), 100.0 * rate);
    std::size_t shown = 0;
    for (const auto& outcome : outcomes) {
      if (outcome.ok || shown >= 20) continue;
      if (shown++ == 0) std::printf("\nFailures (first 20):\n");
      std::printf("  %s: %s\n", outcome.id.c_str(), outcome.reason.c_str());
    }
    std::fprintf(stderr, "%zu commands in %.1f s\n", outcomes.size(), seconds);
  }
  return rate + 1e-12 >= o.min_rate ? 0 : 1;
}

void setup(CLI::App& root, int& exit_code) {
  auto& o = options();
  auto& group = errand::app::subcommand_group(root, "eval", "Measure how well errand understands and carries out commands");
  auto* command = group.add_subcommand("run", "Carry out every command of a corpus on the simulated robot and check the outcome");
  command->add_option("--corpus", o.corpus, "JSON lines with id, text and optionally expected frames")->required();
  command->add_option("--world", o.world, "World folder (default: data/worlds/incheon2026)");
  command->add_option("--faults", o.faults, "none, default, or a fault file")->default_val("none");
  command->add_option("--seed", o.seed, "Seed of the referee's and the simulation's chance");
  command->add_flag("--json", o.json, "One JSON line per command, then a summary line");
  command->add_flag("--trace", o.trace, "Print each command's event log (plan, steps, decisions) to stderr");
  command->add_flag("--from-expected", o.from_expected, "Run each line's expected frames instead of parsing its text");
  command->add_option("--config", o.config, "Planner config file (default: data/config/planner.yaml)");
  command->add_option("--min-rate", o.min_rate, "Exit 1 when fewer than this share of commands succeed (0..1)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--limit", o.limit, "Only the first N commands");
  command->add_flag("--quiet", o.quiet, "No progress on standard error");
  command->add_option("--report", o.report, "Also write an HTML report (one self-contained file) of the run");
  command->callback([&exit_code] { exit_code = run_eval(options()); });
}

}  // namespace

ERRAND_COMMAND(eval_run, setup);
