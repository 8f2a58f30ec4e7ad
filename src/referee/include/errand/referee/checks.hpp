#pragma once
// What a referee checks after a command, one check per frame of what was asked, and the record
// it judges: the ground truth before and after the run, what the robot did (its own record of
// every skill run: where it stood, what it reported), what it said and to whom, and which
// faults the simulator injected. Nothing here reads the planner's verdict.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/sim/body.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/world/world.hpp"

namespace errand::referee {

enum class CheckKind {
  reached_place,       // navigate: the robot stood inside the room / within reach of the place
  object_found,        // find_object: the robot reported a matching object that is really there
  object_taken,        // grab: the robot took a matching object from the place said
  object_with_person,  // deliver to a person: they hold a matching object at the end
  object_on_place,     // place / deliver to a place: a matching object the robot moved stands there
  object_in_hand,      // deliver to a place nothing stands on ("to the exit"): carried there
  person_met,          // find_person: the robot ended within reach of, and facing, the person
  person_taken_to,     // guide: the person ended at the destination with the robot beside them
  person_followed,     // follow: the robot ended with the person (at the destination if said)
  said_to,     // greet, talk, answer, count, describe, tell_info: the true content, said to the right person
  heard,       // hear: the robot heard what the operator said
  learned,     // learn: the robot learned the right person or object
  recognized,  // recognize: the robot recognised the right person or object
  waited,      // wait: the robot waited at the place, as long as said or until the person came
  door_opened,  // open_door: the door is open at the end, and an open_door at it succeeded
};
[[nodiscard]] const char* to_string(CheckKind kind);

// Who a check is about: a person of the ground truth by id, or anyone who fits a description,
// or the operator.
struct Someone {
  std::string id;                           // "operator", a person id, or empty
  std::optional<language::PersonRef> fits;  // anyone who fits (name, pose, gesture, clothing)
  std::string at_place_id;                  // ... and stood at this room or location at the start
  // "the person in front of you", "learn Susi": whoever stands before the robot at that moment
  // (a check accepts any person within reach of the robot then, or any listener).
  bool in_front = false;
  [[nodiscard]] bool empty() const { return id.empty() && !fits && !in_front; }
};

struct Check {
  CheckKind kind = CheckKind::said_to;
  std::size_t frame = 0;  // index of the frame it judges
  std::string task;       // that frame's task
  std::string what;       // what must hold, in words ("the coke handed to the operator")
  // The object: this one, or any of this name, or any of this category.
  std::string object_id;
  std::string object_name;
  std::string object_category;
  // "two apples": how many different matching objects must be taken, handed over or put there.
  int count = 1;
  double seconds = 0.0;  // waited: at least this long (when no person is waited for)
  // "the heaviest drink": the one taken must be the heaviest of the matching objects at the place
  // at the start (any of them when several weigh the same); "but not the coke": never that one.
  std::string pick;
  std::string except;
  std::string place_id;  // room, location or door
  Someone person;        // whom it concerns (delivered to, met, guided, spoken to)
  // said_to: a line that contains one of these phrases (compared without case and punctuation).
  std::vector<std::string> phrases;
  // said_to of a clock topic ("tell me the time"): the phrases that are true at the moment a
  // line is said.
  std::function<std::vector<std::string>(double time)> phrases_at;
  // said_to of a list ("what is on the table?"): the line names every one of these, and none
  // of `wrong_phrases` (things that are elsewhere).
  std::vector<std::string> all_phrases;
  std::vector<std::string> wrong_phrases;
  std::string heard_text;  // heard: what the operator said
  // The robot must NOT have done this: what a condition that did not hold ruled out ("if you
  // find a coke, bring it": no coke was there, so none may be brought from elsewhere).
  bool must_not = false;
};

// What a run left behind, for the checks: built from a SimulationResult, or by hand in tests.
struct RunRecord {
  const world::World* before = nullptr;  // the ground truth as set up, before the robot moved
  const world::World* after = nullptr;   // the ground truth when the run ended
  std::vector<sim::SkillRecord> skills;
  std::vector<sim::SpeechLine> speech;
  std::vector<sim::FaultEvent> faults;
  world::Pose2D final_pose;
  std::string held_object;                                // in the robot's hand at the end
  std::function<std::string(const std::string&)> holder;  // object id -> "robot", person id or ""
  double reach = 1.2;                                     // the robot's reach (m)
};

struct CheckResult {
  bool done = false;
  std::string failure;  // why not, in words
  double at = -1.0;     // simulated time it was seen done (for the order of frames)
};

// Judges one check; `since` is the time from which the record counts (what a frame asks must
// happen after the frames before it were done).
[[nodiscard]] CheckResult judge_check(const Check& check, const RunRecord& record, double since);

// Does the check already hold before the robot moved (the ground truth as set up, the robot at
// its start)? A command whose checks hold already proves nothing.
[[nodiscard]] bool holds_before_the_run(const Check& check, const world::World& truth, world::Pose2D start,
                                        double reach);

// Is the person (an id of the ground truth) the one meant? `before` is the ground truth at the
// start, where a description's place is checked.
[[nodiscard]] bool is_someone(const world::World& before, const std::string& person_id, const Someone& who,
                              double reach);
// Is the point at the place: inside the room, within reach of the location, near the door?
[[nodiscard]] bool point_at_place(const world::World& truth, world::Point2 point, const std::string& place_id,
                                  double reach);
[[nodiscard]] bool fits(const world::Person& person, const language::PersonRef& description);

}  // namespace errand::referee
