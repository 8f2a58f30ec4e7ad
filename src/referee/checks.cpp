#include "errand/referee/checks.hpp"

#include <algorithm>
#include <cmath>

#include "errand/common/text.hpp"
#include "errand/world/geometry.hpp"
#include "errand/world/object_measure.hpp"
#include "set_up_rules.hpp"

namespace errand::referee {
namespace {

constexpr double facing_tolerance = 1.05;     // rad (60 degrees) between the robot's heading and the person
constexpr double with_person_distance = 2.5;  // m: the robot is "with" a person it guides or follows

// Lower case, letters, digits and spaces only: "It is 10:05." -> "it is 10 05".
std::string plain(const std::string& text) {
  std::string letters;
  for (char c : text) letters += std::isalnum(static_cast<unsigned char>(c)) ? c : ' ';
  return normalize_name(letters);
}

bool says(const std::string& line, const std::string& phrase) {
  const std::string haystack = " " + plain(line) + " ";
  const std::string needle = " " + plain(phrase) + " ";
  return haystack.find(needle) != std::string::npos;
}

bool object_is(const world::World& truth, const world::Object& object, const Check& check) {
  if (!check.object_id.empty() && object.id == check.object_id) return true;
  if (!check.object_name.empty()) return same_name(object.name, check.object_name);
  if (!check.object_category.empty()) return truth.category_matches(object.category, check.object_category);
  return false;
}

std::optional<world::Pose2D> pose_in(const sim::SkillRecord& run, const std::string& person_id) {
  for (const auto& [id, pose] : run.people) {
    if (id == person_id) return pose;
  }
  return std::nullopt;
}

bool facing(const world::Pose2D& robot, world::Point2 person) {
  double wanted = std::atan2(person.y - robot.y, person.x - robot.x);
  double off = std::remainder(wanted - robot.yaw, 2.0 * 3.141592653589793);
  return std::abs(off) <= facing_tolerance;
}

// A run that ended after `since` and whose type shows `evidence` (SetUpRules::evidence).
bool ran(const sim::SkillRecord& run, unsigned evidence, double since) {
  return setup::shows(run.info.type, evidence) && run.ended >= 0.0 && run.ended >= since;
}

// The object a run reported, as the ground truth had it at the start; nullptr for something
// that was not there (a false detection) or no report.
const world::Object* reported_object(const sim::SkillRecord& run, const world::World& before) {
  const std::string* id = run.result("object_id");
  return id ? before.object(*id) : nullptr;
}

bool object_was_at(const world::World& before, const world::Object& object, const std::string& place_id) {
  if (place_id.empty()) return true;
  if (object.placement.location == place_id) return true;
  const world::Room* room = before.room_of(object.id);
  return before.room(place_id) != nullptr && room != nullptr && room->id == place_id;
}

std::string name_of(const world::World& truth, const std::string& id) {
  if (id == "operator") return "the operator";
  std::string name = truth.name_of(id);
  return name.empty() ? id : name;
}

CheckResult done_at(double time) { return {true, {}, time}; }
CheckResult not_done(std::string why) { return {false, std::move(why), -1.0}; }

CheckResult reached(const Check& check, const RunRecord& record, double since) {
  const world::World& truth = *record.after;
  auto there = [&](const world::Pose2D& pose) {
    if (check.person.id == "operator") {
      const world::Person* me = truth.person("operator");
      return me != nullptr && world::distance(me->position.position(), pose.position()) <= record.reach + 0.5;
    }
    return point_at_place(truth, pose.position(), check.place_id, record.reach);
  };
  for (const auto& run : record.skills) {
    if (run.started >= since && there(run.start_pose)) return done_at(run.started);
    if (run.ended >= since && there(run.end_pose)) return done_at(run.ended);
  }
  if (there(record.final_pose)) return done_at(since);
  return not_done("the robot never got to " + check.what);
}

// The matching objects at the place at the start that `pick` makes the right ones (ties all).
std::vector<std::string> best_by(const Check& check, const world::World& before) {
  if (!world::is_measured_property(check.pick)) return {};
  const bool largest = world::largest_wins(check.pick);
  std::vector<std::pair<double, std::string>> measured;
  for (const auto& object : before.semantic().objects) {
    if (!object_is(before, object, check) || !object_was_at(before, object, check.place_id)) continue;
    if (!check.except.empty() && same_name(object.name, check.except)) continue;
    if (auto value = world::measure_for(check.pick, object)) measured.emplace_back(largest ? -*value : *value, object.id);
  }
  std::sort(measured.begin(), measured.end());
  std::vector<std::string> best;
  for (const auto& [value, id] : measured)
    if (value <= measured.front().first + 1e-9) best.push_back(id);
  return best;
}

// "The heaviest drink, but not the milk": why the object the robot `did` (took, reported) is not
// the one chosen, or "" when it is.
std::string wrong_choice(const Check& check, const world::Object& object, const world::World& before,
                         const std::string& did) {
  if (!check.except.empty() && same_name(object.name, check.except)) {
    return "the robot " + did + " the " + object.name + " it was told to leave out";
  }
  if (!check.pick.empty()) {
    auto best = best_by(check, before);
    if (std::find(best.begin(), best.end(), object.id) == best.end()) {
      return "the robot " + did + " the " + object.name + ", which is not the " + check.pick;
    }
  }
  return {};
}

// "Find two lemons in the kitchen": as many different matching objects that were really there,
// reported by searches, grabs or counts (a count reports every object it counted).
CheckResult found_several(const Check& check, const RunRecord& record, double since) {
  std::vector<std::string> reported;
  for (const auto& run : record.skills) {
    const bool counted = ran(run, setup::objects_counted, since);
    if (!(counted || ran(run, setup::object_reported, since)) || !run.succeeded) continue;
    for (const auto& result : run.results) {
      if (result.key != (counted ? "id" : "object_id")) continue;
      const world::Object* object = record.before->object(result.value);
      if (object == nullptr || !object_is(*record.before, *object, check) ||
          !object_was_at(*record.before, *object, check.place_id) || !wrong_choice(check, *object, *record.before, "reported").empty())
        continue;
      if (std::find(reported.begin(), reported.end(), object->id) != reported.end()) continue;
      reported.push_back(object->id);
      if (static_cast<int>(reported.size()) >= check.count) return done_at(run.ended);
    }
  }
  return not_done("the robot reported " + std::to_string(reported.size()) + " of the " + std::to_string(check.count) +
                  " asked for");
}

CheckResult found(const Check& check, const RunRecord& record, double since) {
  if (check.count > 1) return found_several(check, record, since);
  std::string wrong;
  for (const auto& run : record.skills) {
    if (!ran(run, setup::object_reported, since) || !run.succeeded) continue;
    const world::Object* object = reported_object(run, *record.before);
    if (object == nullptr) {
      wrong = "the robot reported something that is not there";
      continue;
    }
    if (!object_is(*record.before, *object, check)) {
      wrong = "the robot reported the " + object->name;
      continue;
    }
    if (!object_was_at(*record.before, *object, check.place_id)) {
      wrong = "the robot reported a " + object->name + " that was not at the " +
              name_of(*record.before, check.place_id);
      continue;
    }
    if (auto why = wrong_choice(check, *object, *record.before, "reported"); !why.empty()) {
      wrong = why;
      continue;
    }
    return done_at(run.ended);
  }
  return not_done(wrong.empty() ? "the robot never reported " + check.what : wrong + ", not " + check.what);
}

CheckResult taken(const Check& check, const RunRecord& record, double since) {
  std::string wrong;
  std::vector<std::string> taken_ids;  // different matching objects taken (for a count)
  for (const auto& run : record.skills) {
    if (!ran(run, setup::object_taken, since) || !run.succeeded) continue;
    const world::Object* object = reported_object(run, *record.before);
    if (object == nullptr) continue;
    if (!object_is(*record.before, *object, check)) {
      wrong = "the robot took the " + object->name;
      continue;
    }
    if (!object_was_at(*record.before, *object, check.place_id)) {
      wrong = "the robot took a " + object->name + " from elsewhere";
      continue;
    }
    if (auto why = wrong_choice(check, *object, *record.before, "took"); !why.empty()) {
      wrong = why;
      continue;
    }
    if (std::find(taken_ids.begin(), taken_ids.end(), object->id) == taken_ids.end())
      taken_ids.push_back(object->id);
    if (static_cast<int>(taken_ids.size()) >= check.count) return done_at(run.ended);
  }
  if (!taken_ids.empty()) {
    return not_done("the robot took " + std::to_string(taken_ids.size()) + " of the " +
                    std::to_string(check.count) + " asked for");
  }
  return not_done(wrong.empty() ? "the robot never took " + check.what : wrong + ", not " + check.what);
}

bool moved_by_robot(const RunRecord& record, const std::string& object_id) {
  return std::any_of(record.skills.begin(), record.skills.end(), [&](const sim::SkillRecord& run) {
    const std::string* id = run.result("object_id");
    return setup::shows(run.info.type, setup::object_taken) && run.succeeded && id && *id == object_id;
  });
}

CheckResult with_person(const Check& check, const RunRecord& record, double since) {
  std::string holders;
  int handed = 0;
  for (const auto& object : record.after->semantic().objects) {
    if (!object_is(*record.after, object, check)) continue;
    std::string who = record.holder ? record.holder(object.id) : std::string();
    if (who.empty() || who == "robot") continue;
    if (who == check.person.id || is_someone(*record.before, who, check.person, record.reach)) {
      if (++handed >= check.count) return done_at(since);
      continue;
    }
    holders += (holders.empty() ? "" : ", ") + name_of(*record.after, who);
  }
  if (handed > 0)
    return not_done(std::to_string(handed) + " of the " + std::to_string(check.count) +
                    " asked for were handed over");
  return not_done("expected " + check.what + ", but " +
                  (holders.empty() ? std::string("nobody holds it") : holders + " holds it"));
}

CheckResult on_place(const Check& check, const RunRecord& record, double since) {
  int put = 0;
  for (const auto& object : record.after->semantic().objects) {
    if (!object_is(*record.after, object, check)) continue;
    if (record.holder && !record.holder(object.id).empty()) continue;
    // Only an object the robot moved counts: one that stood there already proves nothing.
    if (object.id != check.object_id && !moved_by_robot(record, object.id)) continue;
    const world::Room* room = record.after->room_of(object.id);
    bool there =
        object.placement.location == check.place_id ||
        (record.after->room(check.place_id) != nullptr && room != nullptr && room->id == check.place_id);
    if (there && ++put >= check.count) return done_at(since);
  }
  if (put > 0)
    return not_done(std::to_string(put) + " of the " + std::to_string(check.count) +
                    " asked for were put there");
  return not_done("expected " + check.what);
}

CheckResult in_hand(const Check& check, const RunRecord& record, double since) {
  const world::Object* held = record.held_object.empty() ? nullptr : record.after->object(record.held_object);
  if (held == nullptr || !object_is(*record.after, *held, check))
    return not_done("expected the robot to hold " + check.what);
  if (!point_at_place(*record.after, record.final_pose.position(), check.place_id, record.reach + 1.0)) {
    return not_done("the robot holds it, but not at the " + name_of(*record.after, check.place_id));
  }
  return done_at(since);
}

CheckResult met(const Check& check, const RunRecord& record, double since) {
  std::string wrong = "the robot never found " + check.what;
  for (const auto& run : record.skills) {
    if (!ran(run, setup::person_met, since) || !run.succeeded) continue;
    const std::string* id = run.result("person_id");
    if (id == nullptr) continue;
    if (!is_someone(*record.before, *id, check.person, record.reach)) {
      wrong = "the robot went to " + name_of(*record.before, *id) + ", not " + check.what;
      continue;
    }
    auto where = pose_in(run, *id);
    if (!where) continue;
    if (world::distance(where->position(), run.end_pose.position()) > record.reach + 0.5) {
      wrong = "the robot stopped " +
              std::to_string(world::distance(where->position(), run.end_pose.position())).substr(0, 4) +
              " m from " + check.what;
      continue;
    }
    if (!facing(run.end_pose, where->position())) {
      wrong = "the robot did not face " + check.what;
      continue;
    }
    return done_at(run.ended);
  }
  return not_done(wrong);
}

// Was the person within reach of the robot when the run began ("the person in front of you")?
bool before_the_robot(const sim::SkillRecord& run, const std::string& person_id, double reach) {
  for (const auto& [id, pose] : run.people) {
    if (id == person_id) return world::distance(pose.position(), run.start_pose.position()) <= reach + 1.0;
  }
  return false;
}

// The person a guide or follow run was about: the one the scenario placed, else anyone fitting,
// or whoever stood before the robot.
std::vector<std::string> candidates_of(const Check& check, const sim::SkillRecord& run,
                                       const RunRecord& record) {
  std::vector<std::string> ids;
  for (const auto& [id, pose] : run.people) {
    if (id == check.person.id || is_someone(*record.before, id, check.person, record.reach))
      ids.push_back(id);
  }
  if (check.person.in_front) {
    std::string nearest;
    double best = 1e18;
    for (const auto& [id, pose] : run.people) {
      double gap = world::distance(pose.position(), run.start_pose.position());
      if (gap < best && id != "operator") {
        best = gap;
        nearest = id;
      }
    }
    if (!nearest.empty() && best <= record.reach + 1.0) ids.push_back(nearest);
  }
  return ids;
}

CheckResult taken_to(const Check& check, const RunRecord& record, double since, bool guided) {
  std::string wrong = "the robot never " + std::string(guided ? "guided " : "followed ") + check.what;
  for (const auto& run : record.skills) {
    if (!ran(run, guided ? setup::person_guided : setup::person_followed, since)) continue;
    for (const auto& id : candidates_of(check, run, record)) {
      auto where = pose_in(run, id);
      if (!where) continue;
      bool at_destination = check.place_id.empty() ||
                            point_at_place(*record.after, where->position(), check.place_id, record.reach);
      bool together = world::distance(where->position(), run.end_pose.position()) <= with_person_distance;
      if (at_destination && together) return done_at(run.ended);
      wrong = !at_destination ? check.what + " did not get to the " + name_of(*record.after, check.place_id)
                              : "the robot was not with " + check.what + " at the end";
    }
  }
  return not_done(wrong);
}

CheckResult said(const Check& check, const RunRecord& record, double since) {
  std::string wrong;
  for (const auto& line : record.speech) {
    if (line.time + 1e-9 < since) continue;
    auto phrases = check.phrases_at ? check.phrases_at(line.time) : check.phrases;
    bool content = phrases.empty() || std::any_of(phrases.begin(), phrases.end(), [&](const auto& phrase) {
                     return says(line.text, phrase);
                   });
    if (!content) continue;
    auto named = [&](const std::string& phrase) { return says(line.text, phrase); };
    if (!std::all_of(check.all_phrases.begin(), check.all_phrases.end(), named)) {
      wrong = "the robot said \"" + line.text + "\", which leaves out some of it";
      continue;
    }
    if (auto extra = std::find_if(check.wrong_phrases.begin(), check.wrong_phrases.end(), named);
        extra != check.wrong_phrases.end()) {
      wrong = "the robot said \"" + line.text + "\", but the " + *extra + " is not there";
      continue;
    }
    if (!check.person.empty()) {
      if (line.addressee.empty()) {
        wrong = "the robot said \"" + line.text + "\" with nobody near enough to hear it";
        continue;
      }
      if (!check.person.in_front && line.addressee != check.person.id &&
          !is_someone(*record.before, line.addressee, check.person, record.reach)) {
        wrong = "the robot said \"" + line.text + "\" to " + name_of(*record.after, line.addressee);
        continue;
      }
    }
    return done_at(line.time);
  }
  return not_done(wrong.empty() ? "expected the robot to say " + check.what
                                : wrong + ", not to " + check.what);
}

CheckResult heard(const Check& check, const RunRecord& record, double since) {
  for (const auto& run : record.skills) {
    if (!ran(run, setup::words_heard, since) || !run.succeeded) continue;
    const std::string* text = run.result("heard");
    if (text && says(*text, check.heard_text)) return done_at(run.ended);
  }
  return not_done("the robot never heard \"" + check.heard_text + "\"");
}

// A wait run that ended where it should (when a place was said): as long as said, or with the
// person waited for standing within reach of the robot when it ended.
CheckResult waited(const Check& check, const RunRecord& record, double since) {
  std::string wrong;
  for (const auto& run : record.skills) {
    if (!ran(run, setup::waited_for, since) || !run.succeeded) continue;
    if (!check.place_id.empty() &&
        !point_at_place(*record.before, run.end_pose.position(), check.place_id, record.reach)) {
      wrong = "the robot waited, but not at the " + name_of(*record.before, check.place_id);
      continue;
    }
    if (check.person.empty()) {
      if (run.ended - run.started + 0.5 >= check.seconds) return done_at(run.ended);
      wrong = "the robot waited " + std::to_string(static_cast<int>(run.ended - run.started)) + " s, not " +
              std::to_string(static_cast<int>(check.seconds)) + " s";
      continue;
    }
    for (const auto& [id, pose] : run.people) {
      bool meant = id == check.person.id || is_someone(*record.before, id, check.person, record.reach);
      if (meant && world::distance(pose.position(), run.end_pose.position()) <= record.reach + 0.5)
        return done_at(run.ended);
    }
    wrong = "the robot stopped waiting before " + check.what + " came";
  }
  return not_done(wrong.empty() ? "the robot never waited for " + check.what : wrong);
}

CheckResult identified(const Check& check, const RunRecord& record, double since, bool learned) {
  std::string wrong;
  for (const auto& run : record.skills) {
    if (!ran(run, learned ? setup::identity_learned : setup::identity_recognized, since) || !run.succeeded) continue;
    if (const std::string* id = run.result("person_id"); id && !check.person.empty()) {
      if (check.person.in_front && before_the_robot(run, *id, record.reach)) return done_at(run.ended);
      if (is_someone(*record.before, *id, check.person, record.reach) || *id == check.person.id)
        return done_at(run.ended);
      wrong = "the robot took " + name_of(*record.before, *id) + " for " + check.what;
      continue;
    }
    if (const world::Object* object = reported_object(run, *record.before); object && check.person.empty()) {
      if (object_is(*record.before, *object, check)) return done_at(run.ended);
      wrong = "the robot took the " + object->name + " for " + check.what;
    }
  }
  return not_done(wrong.empty() ? "the robot never " +
                                      std::string(learned ? "learned " : "recognised ") + check.what
                                : wrong);
}

// open_door: the door is really open at the end (the ground truth, not the robot's word), and
// an open_door at that door succeeded after `since` (it may have asked someone to open it).
CheckResult door_opened(const Check& check, const RunRecord& record, double since) {
  const world::Door* door = record.after->door(check.place_id);
  if (door == nullptr) return not_done("there is no such door as " + check.what);
  if (!door->open) return not_done(check.what + " is still closed");
  for (const auto& run : record.skills) {
    const std::string* opened = run.result("door");
    if (setup::shows(run.info.type, setup::door_opened) && run.succeeded && run.ended >= since && opened != nullptr &&
        *opened == check.place_id)
      return done_at(run.ended);
  }
  return not_done("the robot never opened " + check.what);
}

}  // namespace

const char* to_string(CheckKind kind) {
  switch (kind) {
    case CheckKind::reached_place:
      return "reached_place";
    case CheckKind::object_found:
      return "object_found";
    case CheckKind::object_taken:
      return "object_taken";
    case CheckKind::object_with_person:
      return "object_with_person";
    case CheckKind::object_on_place:
      return "object_on_place";
    case CheckKind::object_in_hand:
      return "object_in_hand";
    case CheckKind::person_met:
      return "person_met";
    case CheckKind::person_taken_to:
      return "person_taken_to";
    case CheckKind::person_followed:
      return "person_followed";
    case CheckKind::said_to:
      return "said_to";
    case CheckKind::heard:
      return "heard";
    case CheckKind::learned:
      return "learned";
    case CheckKind::recognized:
      return "recognized";
    case CheckKind::waited:
      return "waited";
    case CheckKind::door_opened:
      return "door_opened";
  }
  return "?";
}

bool fits(const world::Person& person, const language::PersonRef& description) {
  auto same = [](const std::string& want, const std::string& have) {
    return want.empty() || same_name(want, have);
  };
  bool clothing = !description.clothing;
  if (description.clothing) {
    for (const auto& worn : person.clothing) {
      clothing |=
          same(description.clothing->color, worn.color) && same(description.clothing->garment, worn.garment);
    }
  }
  return same(description.name, person.name) && same(description.pose, person.pose) &&
         same(description.gesture, person.gesture) && clothing;
}

bool point_at_place(const world::World& truth, world::Point2 point, const std::string& place_id,
                    double reach) {
  if (place_id.empty()) return false;
  if (truth.room(place_id) != nullptr) {
    const world::Room* room = truth.room_at(point);
    return room != nullptr && room->id == place_id;
  }
  if (const world::Location* location = truth.location(place_id)) {
    // Near it, and on the same side of the wall: a person in the next room is not at it.
    const world::Room* room = truth.room_of(place_id);
    const world::Room* here = truth.room_at(point);
    if (room != nullptr && here != nullptr && room->id != here->id) return false;
    if (!location->footprint.empty())
      return world::distance_to_area(location->footprint, point) <= reach + 0.3;
    auto where = truth.position_of(place_id);
    return where && world::distance(*where, point) <= reach + 0.3;
  }
  if (truth.door(place_id) != nullptr) {
    auto where = truth.position_of(place_id);
    return where && world::distance(*where, point) <= 2.0 * reach + 0.3;
  }
  return false;
}

bool is_someone(const world::World& before, const std::string& person_id, const Someone& who, double reach) {
  if (person_id.empty() || who.empty()) return false;
  if (!who.id.empty() && person_id == who.id) return true;
  if (person_id == "operator" || !who.fits) return false;
  const world::Person* person = before.person(person_id);
  if (person == nullptr || !fits(*person, *who.fits)) return false;
  if (who.at_place_id.empty()) return true;
  return person->location == who.at_place_id ||
         point_at_place(before, person->position.position(), who.at_place_id, reach);
}

CheckResult judge_check(const Check& check, const RunRecord& record, double since) {
  if (check.must_not) {
    Check done_instead = check;
    done_instead.must_not = false;
    auto result = judge_check(done_instead, record, 0.0);  // at any time of the run
    if (result.done) return not_done("the robot did it although the condition did not hold: " + check.what);
    CheckResult held;
    held.done = true;
    held.at = since;
    return held;
  }
  switch (check.kind) {
    case CheckKind::reached_place:
      return reached(check, record, since);
    case CheckKind::object_found:
      return found(check, record, since);
    case CheckKind::object_taken:
      return taken(check, record, since);
    case CheckKind::object_with_person:
      return with_person(check, record, since);
    case CheckKind::object_on_place:
      return on_place(check, record, since);
    case CheckKind::object_in_hand:
      return in_hand(check, record, since);
    case CheckKind::person_met:
      return met(check, record, since);
    case CheckKind::person_taken_to:
      return taken_to(check, record, since, true);
    case CheckKind::person_followed:
      return taken_to(check, record, since, false);
    case CheckKind::said_to:
      return said(check, record, since);
    case CheckKind::heard:
      return heard(check, record, since);
    case CheckKind::learned:
      return identified(check, record, since, true);
    case CheckKind::recognized:
      return identified(check, record, since, false);
    case CheckKind::waited:
      return waited(check, record, since);
    case CheckKind::door_opened:
      return door_opened(check, record, since);
  }
  return not_done("unknown check");
}

bool holds_before_the_run(const Check& check, const world::World& truth, world::Pose2D start, double reach) {
  switch (check.kind) {
    case CheckKind::reached_place:
      return check.person.id != "operator" && point_at_place(truth, start.position(), check.place_id, reach);
    case CheckKind::object_on_place: {
      const world::Object* object = truth.object(check.object_id);
      return object != nullptr && object_was_at(truth, *object, check.place_id);
    }
    case CheckKind::person_taken_to:
    case CheckKind::person_followed: {
      if (check.place_id.empty()) return false;
      const world::Person* person = truth.person(check.person.id);
      return person != nullptr && point_at_place(truth, person->position.position(), check.place_id, reach);
    }
    case CheckKind::door_opened: {
      const world::Door* door = truth.door(check.place_id);
      return door != nullptr && door->open;
    }
    default:
      return false;
  }
}

}  // namespace errand::referee
