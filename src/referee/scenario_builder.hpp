#pragma once
// How the referee sets a scenario up for a command (scenario.hpp): the builder every type's set-up
// uses; the set-up of each type is in src/referee/set_up/ (one file per type or family of
// types, set_up_rules.hpp). Private to the referee.

#include "errand/referee/scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <span>
#include <string_view>

#include "errand/common/text.hpp"
#include "errand/referee/scramble.hpp"
#include "errand/world/geometry.hpp"
#include "set_up_rules.hpp"

namespace errand::referee::setup {

using language::Frame;
using language::PersonRef;
using world::EntityKind;
using world::Object;
using world::Person;
using world::Point2;
using world::World;

inline constexpr double pi = 3.14159265358979;

inline std::string readable(std::string text) {
  std::replace(text.begin(), text.end(), '_', ' ');
  return normalize_name(text);
}

inline std::string describe(const PersonRef& person) {
  if (person.me) return "the operator";
  if (!person.name.empty()) return person.name;
  std::string text = "the person";
  if (!person.pose.empty()) text += " " + person.pose;
  if (!person.gesture.empty()) text += " " + readable(person.gesture);
  if (person.clothing) text += " in a " + person.clothing->color + " " + person.clothing->garment;
  if (!person.at.empty()) text += " at the " + person.at;
  return text;
}

inline bool agrees(const PersonRef& a, const PersonRef& b) {
  auto same = [](const std::string& x, const std::string& y) {
    return x.empty() || y.empty() || same_name(x, y);
  };
  bool clothing =
      !a.clothing || !b.clothing ||
      (same(a.clothing->color, b.clothing->color) && same(a.clothing->garment, b.clothing->garment));
  return same(a.name, b.name) && same(a.gesture, b.gesture) && same(a.pose, b.pose) && clothing;
}

inline bool wears(const Person& person, const language::Clothing& clothing) {
  return std::any_of(person.clothing.begin(), person.clothing.end(), [&](const world::Clothing& worn) {
    return (clothing.color.empty() || same_name(worn.color, clothing.color)) &&
           (clothing.garment.empty() || same_name(worn.garment, clothing.garment));
  });
}

// What is true to say about a talk topic at a moment of the simulated clock: the referee's own
// reading of the clock and the team facts, not the robot's sentence.
inline std::vector<std::string> topic_truth(const sim::SimConfig& config, const std::string& topic, double time) {
  using namespace std::chrono;
  const std::string key = readable(topic);
  const int start =
      std::stoi(config.start_time.substr(0, 2)) * 60 + std::stoi(config.start_time.substr(3, 2));
  const year_month_day first{year{std::stoi(config.date.substr(0, 4))},
                             month{static_cast<unsigned>(std::stoi(config.date.substr(5, 2)))},
                             day{static_cast<unsigned>(std::stoi(config.date.substr(8, 2)))}};
  static const char* months[] = {"january", "february", "march",     "april",   "may",      "june",
                                 "july",    "august",   "september", "october", "november", "december"};
  static const char* weekdays[] = {"sunday",   "monday", "tuesday", "wednesday",
                                   "thursday", "friday", "saturday"};
  auto clock = [&](long minutes) {
    char text[16];
    std::snprintf(text, sizeof text, "%02ld %02ld", (minutes / 60) % 24, minutes % 60);
    return std::string(text);
  };
  const long now = start + static_cast<long>(std::floor(time / 60.0));
  auto date = [&](int days) {
    return year_month_day{sys_days{first} + std::chrono::days{now / (24 * 60) + days}};
  };
  auto spoken = [&](const year_month_day& d) {
    return std::string(months[static_cast<unsigned>(d.month()) - 1]) + " " +
           std::to_string(static_cast<unsigned>(d.day()));
  };
  if (key == "time") return {clock(now), clock(now + 1)};  // said as the minute turns
  if (key == "date today") return {spoken(date(0))};
  if (key == "date tomorrow") return {spoken(date(1))};
  if (key == "weekday") return {weekdays[weekday{sys_days{date(0)}}.c_encoding()]};
  if (key == "day of month") return {std::to_string(static_cast<unsigned>(date(0).day()))};
  if (key == "team name") return {config.topics.team_name};
  if (key == "team country") return {config.topics.team_country};
  if (key == "team affiliation") return {config.topics.team_affiliation};
  if (key == "self introduction") {
    auto words = split_words(config.topics.self_introduction);
    std::string start_of;
    for (std::size_t i = 0; i < words.size() && i < 4; ++i) start_of += (i ? " " : "") + words[i];
    return {start_of};
  }
  return {};
}

class ScenarioBuilder {
 public:
  ScenarioBuilder(const World& map, const RefereeOptions& options)
      : options_(options), random_(options.seed) {
    scenario_.truth = map;
    for (const auto& person : map.semantic().people) {
      if (!person.name.empty()) name_pool_.push_back(person.name);
    }
  }

  Scenario build(const std::vector<Frame>& frames) {
    choose_start(frames);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      frame_ = i;
      auto problem = unknown_names(frames[i]);
      if (problem.empty() && frames[i].condition && random_() % 2 == 1) {
        // The referee makes the condition false as often as true: then what it guards must not
        // happen, and what was asked otherwise must.
        problem = set_up_false_condition(frames, i);
        if (problem.empty()) break;
      } else if (problem.empty()) {
        problem = set_up(frames[i]);
        if (problem.empty() && frames[i].condition) rule_out_the_alternative(frames, i);
      }
      if (!problem.empty()) {
        scenario_.problem = problem;
        return std::move(scenario_);
      }
    }
    undo_what_holds_already();
    if (options_.scramble) {
      scramble(scenario_.truth, scenario_.named_objects, scenario_.named_people, scenario_.closed_places,
               scenario_.described_places, options_.scrambling, random_);
    }
    return std::move(scenario_);
  }

  // The set-up of each type (SetUpRules::set_up), defined in set_up/<type>.cpp.
  std::string set_up_navigate(const Frame& frame);
  std::string set_up_object_search(const Frame& frame);  // find_object and grab
  std::string set_up_place(const Frame& frame);
  std::string set_up_deliver(const Frame& frame);
  // The tasks with a person (set_up/person_tasks.cpp).
  std::string set_up_find_person(const Frame& frame);
  std::string set_up_greet(const Frame& frame);
  std::string set_up_answer(const Frame& frame);
  std::string set_up_follow(const Frame& frame);
  std::string set_up_guide(const Frame& frame);
  std::string set_up_learn(const Frame& frame);
  std::string set_up_recognize(const Frame& frame);
  std::string set_up_talk(const Frame& frame);
  std::string set_up_hear(const Frame& frame);
  std::string set_up_count(const Frame& frame);
  std::string set_up_describe(const Frame& frame);
  std::string set_up_tell_info(const Frame& frame);
  std::string set_up_wait(const Frame& frame);
  // Nothing to check (stop, continue: the task planner obeys them, no frame is left to judge).
  std::string set_up_nothing(const Frame&) { return {}; }

  // What the set-up of a type in a folder of its own (src/task_types/<type>/set_up.cpp, given as
  // SetUpRules::set_up_by) uses of the builder.
  World& ground_truth() { return truth(); }
  [[nodiscard]] std::string place_id_of(const std::string& word) const { return place_id(word); }
  [[nodiscard]] std::string robot_room() const { return room_here(); }  // where the robot is by then
  Check& check_that(CheckKind kind, const Frame& frame, std::string what) {
    return add_check(kind, frame, std::move(what));
  }
  // The frame cannot be judged (which door is meant is not clear): reported, not failed.
  void leave_unchecked(const Frame& frame, const std::string& why) {
    scenario_.unchecked.push_back("frame " + std::to_string(frame_ + 1) + " (" + frame.task + "): " + why);
  }
  void robot_goes_to(std::string place) { current_place_ = std::move(place); }

 private:
  // Helpers of the set-ups of one type, defined beside it.
  struct PersonSlot;
  // What the tasks with a person share (set_up/person_tasks.cpp).
  [[nodiscard]] bool means_whoever_is_in_front(const Frame& frame) const;
  std::string place_person(const Frame& frame, PersonSlot& person);
  [[nodiscard]] Someone who_is(const PersonSlot& person) const;
  std::string person_done(const PersonSlot& person);
  std::string whoever_is_in_front(const Frame& frame, std::optional<CheckKind> kind, const std::string& what);
  std::string set_up_person_moved(const Frame& frame, CheckKind kind, bool needs_destination);
  std::string set_up_identity(const Frame& frame, CheckKind kind);
  std::string set_up_location_question(const Frame& frame);                // set_up/tell_info.cpp
  std::string set_up_presence_question(const Frame& frame);                // set_up/tell_info.cpp
  std::string set_up_contents_question(const Frame& frame);                // set_up/tell_info.cpp

  struct PersonSlot {
    PersonRef description;
    std::string id;
  };

  World& truth() { return scenario_.truth; }
  const World& truth() const { return scenario_.truth; }

  Check& add_check(CheckKind kind, const Frame& frame, std::string what) {
    Check check;
    check.kind = kind;
    check.frame = frame_;
    check.task = frame.task;
    check.what = std::move(what);
    scenario_.checks.push_back(std::move(check));
    return scenario_.checks.back();
  }

  void name_object(const std::string& id) {
    if (std::find(scenario_.named_objects.begin(), scenario_.named_objects.end(), id) ==
        scenario_.named_objects.end()) {
      scenario_.named_objects.push_back(id);
    }
  }
  // Nothing is moved onto a place whose contents a check counts or compares, nor into its room
  // (for a room: into it).
  void close_place(const std::string& id) {
    scenario_.closed_places.push_back(id);
    if (const auto* room = truth().room_of(id); room != nullptr && truth().room(id) == nullptr) {
      scenario_.closed_places.push_back(room->id);
    }
  }
  void name_person(const std::string& id) {
    if (std::find(scenario_.named_people.begin(), scenario_.named_people.end(), id) ==
        scenario_.named_people.end()) {
      scenario_.named_people.push_back(id);
    }
  }

  // The robot starts in a room the command does not send it to first, so that a navigation is
  // never done before the robot moves; the operator stands before it.
  void choose_start(const std::vector<Frame>& frames) {
    std::vector<std::string> avoid;
    for (const auto& frame : frames) {
      for (const auto* word : {&frame.to, &frame.at, &frame.from, &frame.on}) {
        if (word->empty() || same_name(*word, "me")) continue;
        auto id = place_id(*word);
        const world::Room* room = truth().room(id) ? truth().room(id) : truth().room_of(id);
        if (room != nullptr) avoid.push_back(room->id);
      }
    }
    const auto& rooms = truth().semantic().rooms;
    std::vector<const world::Room*> options;
    for (const auto& room : rooms) {
      if (std::find(avoid.begin(), avoid.end(), room.id) == avoid.end()) options.push_back(&room);
    }
    if (options.empty()) {
      for (const auto& room : rooms) options.push_back(&room);
    }
    if (options.empty()) return;
    // The first such room in the world's order: the room a team's operator usually waits in.
    const world::Room* start = options.front();
    Point2 inside = world::interior_point(start->outline);
    Point2 spot = free_spot_near(inside, start->id, 6.0);
    scenario_.start_pose = {spot.x, spot.y, 0.0};
    start_room_ = start->id;
  }

  // A frame that names what this home does not have cannot be set up: say which name.
  std::string unknown_names(const Frame& frame) const {
    auto frame_no = "frame " + std::to_string(frame_ + 1) + ": ";
    for (const auto* place : {&frame.at, &frame.from, &frame.to, &frame.on}) {
      if (!place->empty() && !same_name(*place, "me") && !same_name(*place, "here") &&
          place_id(*place).empty()) {
        return frame_no + "unknown place '" + *place + "'";
      }
    }
    for (const auto* person : {&frame.person, &frame.to_person, &frame.about}) {
      if (*person && !(*person)->at.empty() && !same_name((*person)->at, "here") &&
          place_id((*person)->at).empty()) {
        return frame_no + "unknown place '" + (*person)->at + "'";
      }
    }
    const auto& knowledge = truth().knowledge();
    if (!frame.object.empty()) {
      bool known = std::any_of(truth().semantic().objects.begin(), truth().semantic().objects.end(),
                               [&](const Object& object) { return same_name(object.name, frame.object); });
      if (!known && !(knowledge && knowledge->find(frame.object)))
        return frame_no + "unknown object '" + frame.object + "'";
    }
    if (!frame.category.empty() && knowledge && !knowledge->find(frame.category)) {
      return frame_no + "unknown category '" + frame.category + "'";
    }
    return {};
  }

  // The checks for one frame, by its type's set-up (SetUpRules); a type without one, and the
  // parts of version 2 of the frames its set-up has no check for, are reported as not checked
  // (the line cannot pass), never judged as if the part were not there.
  std::string set_up(const Frame& frame);


  // Whom a talk or an answer is for: the person said, else the person the command is with,
  // else the operator.
  Someone recipient(const Frame& frame) {
    if (frame.to_person && frame.to_person->me) return {"operator", std::nullopt, {}, false};
    if (frame.to_person && !frame.to_person->empty()) {
      auto id = ensure_person(*frame.to_person);
      return someone(id, *frame.to_person);
    }
    if (!current_person_.id.empty()) return someone(current_person_.id, current_person_.description);
    Someone who;
    if (front_person_)
      who.in_front = true;
    else
      who.id = "operator";
    return who;
  }

  std::string describe_someone(const Someone& who) const {
    if (who.id == "operator") return "the operator";
    if (who.in_front) return "the person in front of the robot";
    if (who.fits) return describe(*who.fits);
    return truth().name_of(who.id);
  }

  Someone someone(const std::string& id, const PersonRef& description) const {
    Someone who;
    who.id = id;
    if (description.me) {
      who.id = "operator";
      return who;
    }
    who.fits = description;
    who.fits->at.clear();
    who.at_place_id = place_id(description.at);
    return who;
  }

  static std::string wanted(const Frame& frame) {
    if (!frame.object.empty()) return "the " + frame.object;
    if (!frame.category.empty()) return "a " + frame.category;
    return "the object";
  }

  // The check accepts any object of the name said, or of the category said: a referee takes
  // the plate that is there, not only the one they put.
  void set_object(Check& check, const Frame& frame) const {
    check.object_id = it_;
    check.object_name = frame.object;
    check.object_category = frame.object.empty() ? frame.category : std::string();
  }

  bool matches_it(const Frame& frame) const {
    const auto* object = truth().object(it_);
    if (object == nullptr) return false;
    if (!frame.object.empty()) return same_name(object->name, frame.object);
    return frame.category.empty() || truth().category_matches(object->category, frame.category);
  }

  std::string place_id(const std::string& word) const {
    if (word.empty()) return {};
    for (const auto& ref : truth().find_all(word)) {
      if (ref.kind == EntityKind::room || ref.kind == EntityKind::location || ref.kind == EntityKind::door)
        return ref.id;
    }
    return {};
  }

  // A location that can hold objects at the place: the location itself when objects can stand
  // on it, else one in its room ("go to the coat rack, then find a toy": a referee puts the toy
  // somewhere in the coat rack's room; for a door, the room it opens from).
  std::string placeable_location_at(const std::string& place) {
    auto id = place_id(place);
    if (id.empty()) return {};
    // The place said holds things (on it or in it: a refrigerator the robot cannot put things
    // into still has things inside): the referee puts the object there.
    if (const auto* location = truth().location(id);
        location != nullptr && (location->placeable || !location->volumes.empty()))
      return location->id;
    const auto* place_room = truth().room(id) ? truth().room(id) : truth().room_of(id);
    if (place_room == nullptr) return {};
    std::vector<std::string> options;
    for (const auto& location : truth().semantic().locations) {
      const auto* room = truth().room_of(location.id);
      if (location.placeable && room != nullptr && room->id == place_room->id) options.push_back(location.id);
    }
    if (options.empty()) return {};
    return options[random_() % options.size()];
  }

  bool object_matches(const Object& object, const std::string& name, const std::string& category) const {
    if (!name.empty()) return same_name(object.name, name) || object.id == name;
    return truth().category_matches(object.category, category);
  }

  bool at_place(const Object& object, const std::string& place) const {
    auto id = place_id(place);
    if (id.empty() || object.placement.location.empty()) return false;
    if (object.placement.location == id) return true;
    const auto* room = truth().room_of(object.id);
    return truth().room(id) != nullptr && room != nullptr && room->id == id;
  }

  // The id of an object that matches, standing at the place (moved or added there when needed).
  // `unplaced`: the command said no place, so the referee may move the object away from where
  // the map has it (the robot must search).
  // "The heaviest drink on the counter": another drink stands there too, lighter or heavier; "a
  // drink but not the coke": the coke stands there too. Otherwise any choice would pass.
  std::string make_the_choice_matter(const Frame& frame, const std::string& place) {
    if (frame.pick.empty() && frame.except.empty()) return {};
    if (place.empty()) return {};
    if (!frame.except.empty() && ensure_object(frame.except, "", place, false).empty()) {
      return "the " + frame.except + " cannot be put on the " + place;
    }
    if (!frame.pick.empty()) return ensure_more(frame, place, frame.except.empty() ? 2 : 3);
    return {};
  }

  // "two apples from the counter": as many different matching objects there as asked for (the
  // first one ensure_object put there counts); others of the kind are moved there, or added.
  std::string ensure_more(const Frame& frame, const std::string& place, int count) {
    std::string location = place.empty() ? std::string{} : placeable_location_at(place);
    if (location.empty()) return "no place to put " + std::to_string(count) + " of them";
    auto matches = [&](const Object& object) { return object_matches(object, frame.object, frame.category); };
    std::vector<std::string> there, elsewhere;
    for (const auto& object : truth().semantic().objects) {
      if (!matches(object)) continue;
      (at_place(object, place) ? there : elsewhere).push_back(object.id);
    }
    while (static_cast<int>(there.size()) < count) {
      std::string moved;
      if (!elsewhere.empty()) {
        moved = elsewhere.back();
        elsewhere.pop_back();
      }
      auto id = put_object(frame.object, frame.category, location, moved);
      if (id.empty()) return "no room for " + std::to_string(count) + " of them on the " + place;
      there.push_back(id);
    }
    for (const auto& id : there) name_object(id);
    return {};
  }

  std::string ensure_object(const std::string& name, const std::string& category, const std::string& place,
                            bool unplaced) {
    std::vector<const Object*> matching;
    for (const auto& object : truth().semantic().objects) {
      if (object_matches(object, name, category)) matching.push_back(&object);
    }
    for (const auto* object : matching) {
      if (place.empty() || at_place(*object, place)) {
        std::string id = object->id;
        if (place.empty() && unplaced && options_.scramble &&
            std::uniform_real_distribution<double>(0.0, 1.0)(random_) <
                options_.scrambling.named_move_share) {
          (void)move_object_somewhere(truth(), id, true, random_);
        }
        name_object(id);
        return id;
      }
    }
    std::string location = place.empty() ? std::string{} : placeable_location_at(place);
    if (location.empty()) {
      if (!matching.empty()) {
        name_object(matching.front()->id);
        return matching.front()->id;
      }
      // Nowhere said: anywhere an object can stand.
      for (const auto& candidate : truth().semantic().locations) {
        if (candidate.placeable) {
          location = candidate.id;
          break;
        }
      }
      if (location.empty()) return {};
    }
    auto id = put_object(name, category, location,
                         matching.empty() ? std::string() : matching[random_() % matching.size()]->id);
    if (!id.empty()) name_object(id);
    return id;
  }

  // Puts the object `id` on `location`, or, with no id, a new object of that name or category
  // (the referee's own, unknown to the map). Returns its id, or "" when the world refused.
  std::string put_object(const std::string& name, const std::string& category, const std::string& location,
                         std::string id) {
    world::ObjectPlacement placement;
    placement.location = location;
    placement.position = truth().position_of(location);
    if (const auto* held_by = truth().location(location);
        held_by != nullptr && !held_by->volumes.empty() && !held_by->has_volume(world::Relation::on)) {
      placement.relation = held_by->volumes.front();  // in the refrigerator, not on it
    }
    world::UpdateRequest update;
    if (!id.empty()) {
      update.move_object(id, placement);
    } else {
      Object object;
      id = "referee_object_" + std::to_string(++added_);
      object.id = id;
      object.name = name.empty() ? category : name;
      object.category = category.empty() ? truth().category_of(name) : category;
      if (object.category.empty()) object.category = "object";
      object.size = world::Size3{0.1, 0.1, 0.1};
      object.weight = 0.2;
      object.placement = placement;
      update.add(object);
    }
    return truth().apply(update).applied ? id : std::string();
  }

  // A free spot for a person near a point, inside the room when one is given.
  // Not at a place another description of this command names: the newcomer at the entrance
  // must not become "the person at the reception desk" beside it.
  Point2 free_spot_near(Point2 point, const std::string& room_id, double max_radius = 2.5,
                        const std::string& own_place = {}) const {
    std::vector<const world::Location*> claimed;
    for (const auto& slot : people_) {
      const auto* location = truth().location(place_id(slot.description.at));
      if (location != nullptr && !location->footprint.empty() && location->id != own_place)
        claimed.push_back(location);
    }
    auto at_claimed_place = [&](Point2 spot) {
      return std::any_of(claimed.begin(), claimed.end(), [&](const auto* location) {
        return world::distance_to_area(location->footprint, spot) <= options_.reach + 0.3;
      });
    };
    for (double radius = 0.0; radius <= max_radius; radius += 0.25) {
      for (int k = 0; k < 16; ++k) {
        double angle = k * pi / 8.0;
        Point2 candidate{point.x + radius * std::cos(angle), point.y + radius * std::sin(angle)};
        if (!truth().is_free(world::Pose2D{candidate.x, candidate.y, 0.0}, 0.3)) continue;
        if (at_claimed_place(candidate)) continue;
        if (!room_id.empty()) {
          const auto* room = truth().room_at(candidate);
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
    if (!id_of_place.empty()) scenario_.described_places.push_back(id_of_place);
    if (description.name.empty()) {
      // "the person at the trash bin" when someone who fits stands there already: a referee
      // means them, not a newcomer beside them.
      if (auto present = person_present_at(description, id_of_place); !present.empty()) {
        description.at = place;
        people_.push_back({description, present});
        name_person(present);
        return present;
      }
    }
    Point2 where{};
    double max_radius = 2.5;
    std::string location_id;
    std::string room_id;
    if (const auto* location = truth().location(id_of_place)) {
      location_id = location->id;
      const auto* room = truth().room_of(location->id);
      room_id = room ? room->id : std::string{};
      where = truth().position_of(location->id).value_or(Point2{});
    } else if (truth().room(id_of_place) != nullptr) {
      room_id = id_of_place;
      where = truth().position_of(id_of_place).value_or(Point2{});
    } else if (truth().door(id_of_place) != nullptr) {
      // "the person at the entrance": beside the door, inside the home.
      const auto* room = truth().room_of(id_of_place);
      room_id = room ? room->id : std::string{};
      where = truth().position_of(id_of_place).value_or(Point2{});
      max_radius = 2.0 * options_.reach;
    } else if (!truth().semantic().rooms.empty()) {
      // Nowhere said: in a room the robot does not start in, so that it must look.
      const auto& rooms = truth().semantic().rooms;
      const world::Room* room = &rooms.front();
      for (const auto& candidate : rooms) {
        if (candidate.id != start_room_) {
          room = &candidate;
          break;
        }
      }
      room_id = room->id;
      where = truth().position_of(room_id).value_or(Point2{});
    }
    Person person;
    std::string existing;
    if (!description.name.empty()) {
      for (const auto& known : truth().semantic().people) {
        if (same_name(known.name, description.name)) existing = known.id;
      }
    }
    if (!existing.empty())
      person = *truth().person(existing);
    else
      person.id = "referee_person_" + std::to_string(++added_);
    person.name = !description.name.empty() ? description.name : person.name;
    if (person.name.empty())
      person.name = name_pool_.empty() ? "Alex" : name_pool_[random_() % name_pool_.size()];
    static const char* poses[] = {"standing", "sitting"};
    person.pose = !description.pose.empty() ? description.pose
                                            : (person.pose.empty() ? poses[random_() % 2] : person.pose);
    if (!description.gesture.empty()) person.gesture = description.gesture;
    if (description.clothing)
      person.clothing = {{description.clothing->color, description.clothing->garment}};
    auto spot = free_spot_near(where, room_id, max_radius, id_of_place);
    person.position = world::Pose2D{spot.x, spot.y, 0.0};
    person.location = location_id;
    world::UpdateRequest update;
    update.put(person);
    if (!truth().apply(update).applied) return {};
    description.at = place;
    people_.push_back({description, person.id});
    name_person(person.id);
    return person.id;
  }

  // Someone of the ground truth who fits the description and whom the robot would count as at
  // the location (on it, or within reach of its footprint), and whom no other description took.
  // When several fit, the one nearest the location stays and a referee asks the others to step
  // aside, so that the description names one person.
  std::string person_present_at(const PersonRef& description, const std::string& location_id) {
    const auto* location = truth().location(location_id);
    if (location == nullptr || location->footprint.empty()) return {};
    std::vector<std::pair<double, std::string>> present;  // (distance to the footprint, id)
    for (const auto& person : truth().semantic().people) {
      bool taken = std::any_of(people_.begin(), people_.end(),
                               [&](const PersonSlot& slot) { return slot.id == person.id; });
      double distance = world::distance_to_area(location->footprint, person.position.position());
      bool there = person.location == location->id || distance <= options_.reach;
      if (!taken && there && person.id != "operator" && fits(person, description))
        present.emplace_back(distance, person.id);
    }
    if (present.empty()) return {};
    std::sort(present.begin(), present.end());
    // A copy: moving a person rebuilds the world's entity lists, and `location` points into them.
    const world::Location place = *location;
    for (std::size_t i = 1; i < present.size(); ++i) step_aside(present[i].second, place);
    return present.front().second;
  }

  // Moves a person to a free spot in their room out of reach of the location: at no location
  // at all when there is such a spot (so that they do not become "the person at" another place
  // the command names), else just away from this one.
  void step_aside(const std::string& person_id, const world::Location& location) {
    if (!step_aside(person_id, location, true)) step_aside(person_id, location, false);
  }

  bool near_any_location(Point2 spot) const {
    return std::any_of(truth().semantic().locations.begin(), truth().semantic().locations.end(),
                       [&](const auto& other) {
                         return !other.footprint.empty() &&
                                world::distance_to_area(other.footprint, spot) <= options_.reach + 0.3;
                       });
  }

  bool step_aside(const std::string& person_id, const world::Location& location, bool away_from_all) {
    const auto* person = truth().person(person_id);
    if (person == nullptr) return false;
    Point2 from = person->position.position();
    const auto* room = truth().room_at(from);
    for (double radius = 1.0; radius <= 4.0; radius += 0.5) {
      for (int k = 0; k < 16; ++k) {
        double angle = k * pi / 8.0;
        Point2 spot{from.x + radius * std::cos(angle), from.y + radius * std::sin(angle)};
        if (world::distance_to_area(location.footprint, spot) <= options_.reach + 0.3) continue;
        if (away_from_all && near_any_location(spot)) continue;
        if (!truth().is_free(world::Pose2D{spot.x, spot.y, 0.0}, 0.3)) continue;
        const auto* spot_room = truth().room_at(spot);
        if (room != nullptr && (spot_room == nullptr || spot_room->id != room->id)) continue;
        Person moved = *person;
        moved.position = world::Pose2D{spot.x, spot.y, person->position.yaw};
        moved.location.clear();
        world::UpdateRequest update;
        update.put(moved);
        return truth().apply(update).applied;
      }
    }
    return false;
  }

  bool slot_is_at(const PersonSlot& slot, const std::string& place) const {
    if (same_name(slot.description.at, place)) return true;
    const auto* person = truth().person(slot.id);
    if (person == nullptr) return false;
    auto id = place_id(place);
    if (person->location == id) return true;
    const auto* room = truth().room_at(person->position.position());
    return room != nullptr && room->id == id;
  }

  // The room the robot is in at this point of the command, as the frames so far leave it.
  std::string room_here() const {
    auto id = place_id(current_place_);
    if (truth().room(id) != nullptr) return id;
    if (const world::Room* room = truth().room_of(id)) return room->id;
    return start_room_;
  }

  // "If you find a coke in the kitchen, bring it to me; otherwise bring me a pepsi", and no coke
  // is there: nothing like it stands at the place, the robot must not bring one from elsewhere,
  // and the alternative is judged as its own frames are.
  std::string set_up_false_condition(const std::vector<Frame>& frames, std::size_t index) {
    const Frame& test = frames[index];
    const auto& test_rules = set_up_rules_of(test.task);
    const bool thing = test_rules.thing_looked_for_at != nullptr;
    const bool person = test.person && !test.person->empty();
    if (!thing && !person) return "no check for a condition on " + test.task;
    const std::string place = thing ? test_rules.thing_looked_for_at(test) : test.person->at;
    const auto id = place_id(place);
    if (id.empty()) return "a condition needs a place to test it at";
    PersonRef who;
    if (thing) {
      close_place(id);
      for (const auto& object : std::vector<Object>(truth().semantic().objects)) {
        if (!object_matches(object, test.object, test.category) || !at_place(object, place)) continue;
        if (!move_object_elsewhere(object.id, id)) return "the " + object.name + " cannot be taken away from the " + place;
        name_object(object.id);
      }
    } else {
      scenario_.described_places.push_back(id);
      who = *test.person;
      who.at.clear();
      for (const auto& someone_there : std::vector<Person>(truth().semantic().people)) {
        if (!fits(someone_there, who)) continue;
        name_person(someone_there.id);  // so that the scramble does not bring them there
        if (!point_at_place(truth(), someone_there.position.position(), id, options_.reach)) continue;
        if (!move_person_elsewhere(someone_there.id, id)) return someone_there.name + " cannot be taken away from the " + place;
      }
    }
    const std::string what = thing ? wanted(test) : describe(who);
    // What the condition guarded: none of it, at any time of the run.
    for (std::size_t later = index + 1; later < frames.size(); ++later) {
      frame_ = later;
      const Frame& guarded = frames[later];
      Check* check = nullptr;
      const auto undone = set_up_rules_of(guarded.task).undone;
      if (undone == Undone::thing_handled) {
        // "bring it": the thing of the condition; "give him a coke": the thing said.
        const bool own = !guarded.object.empty() || !guarded.category.empty();
        const std::string name = own ? guarded.object : thing ? test.object : "";
        const std::string category = own ? guarded.category : thing ? test.category : "";
        if (name.empty() && category.empty()) {
          scenario_.unchecked.push_back("frame " + std::to_string(later + 1) + " (" + guarded.task +
                                        "): no thing to check was left alone");
          continue;
        }
        const std::string thing_said = name.empty() ? category : name;
        // The alternative may handle the same things ("otherwise put them on the counter"):
        // then what must not happen is where they were to go, not their taking.
        const bool handled_otherwise = std::any_of(test.otherwise.begin(), test.otherwise.end(), [&](const Frame& other) {
          return (!name.empty() && same_name(other.object, name)) || (!category.empty() && same_name(other.category, category));
        });
        const Frame* destination = nullptr;
        for (std::size_t after = later; after < frames.size() && destination == nullptr; ++after)
          if (set_up_rules_of(frames[after].task).puts_down != PutsDown::no) destination = &frames[after];
        if (!handled_otherwise) {
          check = &add_check(CheckKind::object_taken, guarded, "no " + thing_said + " taken, since the condition did not hold");
        } else if (destination && set_up_rules_of(destination->task).puts_down == PutsDown::hands_over &&
                   destination->to_person &&
                   !destination->to_person->me) {
          check = &add_check(CheckKind::object_with_person, guarded, "no " + thing_said + " handed to " + describe(*destination->to_person));
          auto recipient = *destination->to_person;
          if (person && recipient.name.empty() && recipient.gesture.empty() && recipient.pose.empty()) recipient = who;
          check->person = someone({}, recipient);
        } else if (destination && set_up_rules_of(destination->task).puts_down == PutsDown::on_place &&
                   !place_id(destination->on).empty()) {
          check = &add_check(CheckKind::object_on_place, guarded, "no " + thing_said + " put on the " + destination->on);
          check->place_id = place_id(destination->on);
        } else {
          scenario_.unchecked.push_back("frame " + std::to_string(later + 1) + " (" + guarded.task +
                                        "): no check that it was left undone when the condition did not hold");
          continue;
        }
        check->object_name = name;
        check->object_category = name.empty() ? category : "";
      } else if (person && undone == Undone::said_to) {
        check = &add_check(CheckKind::said_to, guarded, "nothing said to " + what + ", who was not at the " + place);
        check->person = someone({}, who);
      } else if (person && (undone == Undone::person_taken_to || undone == Undone::person_followed)) {
        const bool guided = undone == Undone::person_taken_to;
        check = &add_check(guided ? CheckKind::person_taken_to : CheckKind::person_followed, guarded,
                           what + " not " + (guided ? "guided" : "followed"));
        check->person = someone({}, who);
      } else {
        scenario_.unchecked.push_back("frame " + std::to_string(later + 1) + " (" + guarded.task +
                                      "): no check that it was left undone when the condition did not hold");
        continue;
      }
      check->must_not = true;
    }
    // The test itself: the robot must not claim to have found what is not there; then the
    // alternative, judged as the frame's own checks in order.
    frame_ = index;
    auto& claimed = add_check(thing ? CheckKind::object_found : CheckKind::person_met, test,
                              (thing ? "no " : "nobody like ") + what + " reported at the " + place);
    claimed.must_not = true;
    if (thing) {
      claimed.object_name = test.object;
      claimed.object_category = test.object.empty() ? test.category : "";
      claimed.place_id = id;
    } else {
      claimed.person = someone({}, who);
      claimed.person.at_place_id = id;
    }
    std::vector<std::string> avoid{id};
    for (const auto& alternative : test.otherwise) {
      frame_ = index;
      if (auto problem = unknown_names(alternative); !problem.empty()) return problem;
      if (auto problem = set_up(alternative); !problem.empty()) return problem;
      for (const auto* said : {&alternative.at, &alternative.to, &alternative.from, &alternative.on})
        if (auto other = place_id(*said); !other.empty()) avoid.push_back(other);
    }
    // The alternative's set-up may have brought the person back ("wait for her at the
    // entrance": she is sent somewhere to come from): not to where the condition is tested.
    if (person) {
      for (const auto& someone_there : std::vector<Person>(truth().semantic().people)) {
        if (!fits(someone_there, who) ||
            !point_at_place(truth(), someone_there.position.position(), id, options_.reach))
          continue;
        if (!move_person_elsewhere(someone_there.id, avoid))
          return someone_there.name + " cannot be kept away from the " + place;
      }
    }
    return {};
  }

  // The condition holds: the alternative must not be done as well ("otherwise bring me a
  // pepsi": no pepsi taken). Only things the rest of the command does not handle itself.
  void rule_out_the_alternative(const std::vector<Frame>& frames, std::size_t index) {
    auto handled_by_the_rest = [&](const Frame& other) {
      for (std::size_t k = index; k < frames.size(); ++k) {
        if ((!other.object.empty() && same_name(frames[k].object, other.object)) ||
            (!other.category.empty() && same_name(frames[k].category, other.category)))
          return true;
      }
      return false;
    };
    for (const auto& other : frames[index].otherwise) {
      if (!set_up_rules_of(other.task).takes || (other.object.empty() && other.category.empty()) || handled_by_the_rest(other)) continue;
      frame_ = index;
      auto& check = add_check(CheckKind::object_taken, frames[index],
                              "no " + (other.object.empty() ? other.category : other.object) +
                                  " taken: the condition held, so the alternative was not to be done");
      check.object_name = other.object;
      check.object_category = other.object.empty() ? other.category : "";
      check.must_not = true;
    }
  }

  // No check may hold before the robot moves: a person to be guided somewhere is taken out of
  // it, an object to be put somewhere is moved away from it. What cannot be undone makes the
  // command trivial (left out of the rates).
  void undo_what_holds_already() {
    for (const auto& check : scenario_.checks) {
      if (!holds_before_the_run(check, truth(), scenario_.start_pose, options_.reach)) continue;
      if (check.kind == CheckKind::object_on_place)
        (void)move_object_elsewhere(check.object_id, check.place_id);
      // A person the command says is somewhere stays there ("from the cabinet to ...").
      if ((check.kind == CheckKind::person_taken_to || check.kind == CheckKind::person_followed) &&
          check.person.at_place_id.empty()) {
        (void)move_person_elsewhere(check.person.id, check.place_id);
      }
      if (holds_before_the_run(check, truth(), scenario_.start_pose, options_.reach)) {
        scenario_.trivial = true;
        scenario_.trivial_because = check.what + " holds before the robot moves";
        return;
      }
    }
  }

  bool move_object_elsewhere(const std::string& object_id, const std::string& place) {
    std::vector<std::string> options;
    for (const auto& location : truth().semantic().locations) {
      if (!location.placeable || location.id == place) continue;
      const auto* room = truth().room_of(location.id);
      if (truth().room(place) != nullptr && room != nullptr && room->id == place) continue;
      options.push_back(location.id);
    }
    if (options.empty()) return false;
    auto chosen = options[random_() % options.size()];
    world::UpdateRequest update;
    update.move_object(object_id, {chosen, world::Relation::on, truth().position_of(chosen)});
    return truth().apply(update).applied;
  }

  bool move_person_elsewhere(const std::string& person_id, const std::string& place) {
    return move_person_elsewhere(person_id, std::vector<std::string>{place});
  }

  // To a room that holds none of `places`.
  bool move_person_elsewhere(const std::string& person_id, const std::vector<std::string>& places) {
    std::vector<std::string> rooms_to_avoid;
    for (const auto& place : places) {
      const auto* room = truth().room(place) ? truth().room(place) : truth().room_of(place);
      if (room != nullptr) rooms_to_avoid.push_back(room->id);
    }
    for (const auto& room : truth().semantic().rooms) {
      if (std::find(rooms_to_avoid.begin(), rooms_to_avoid.end(), room.id) != rooms_to_avoid.end()) continue;
      Point2 spot = free_spot_near(truth().position_of(room.id).value_or(Point2{}), room.id, 4.0);
      if (!truth().is_free(world::Pose2D{spot.x, spot.y, 0.0}, 0.3)) continue;
      world::UpdateRequest update;
      update.move_person(person_id, {spot.x, spot.y, 0.0}, "");
      return truth().apply(update).applied;
    }
    return false;
  }

  const RefereeOptions& options_;
  std::mt19937_64 random_;
  Scenario scenario_;
  std::size_t frame_ = 0;
  std::vector<std::string> name_pool_;
  std::vector<PersonSlot> people_;
  PersonSlot current_person_;
  bool front_person_ = false;  // the latest person is whoever stood before the robot
  std::string current_place_;
  std::string start_room_;
  std::string it_;
  Frame it_frame_;
  std::string holding_;
  Frame holding_frame_;
  int added_ = 0;
};

}  // namespace errand::referee::setup
