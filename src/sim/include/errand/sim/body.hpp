#pragma once
// The simulated robot's body and the world it acts on: the ground truth (the sim's own copy of
// the World, which may differ from the planner's map), the base with its path, the arm and what
// it holds, perception with seeded faults, speech out and scripted speech in, and the people who
// walk when followed or guided. Sim tasks (src/sim/tasks/) drive it; SimulatedRobot owns it.
//
// Everything random draws from one generator seeded by the caller, in the order the tasks ask,
// so a run with the same seed, world, config and messages is the same run.

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <list>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "errand/sim/config.hpp"
#include "errand/sim/grid_planner.hpp"
#include "errand/tasks/messages.hpp"
#include "errand/world/world.hpp"

namespace errand::sim {

struct SpeechLine {
  double time = 0.0;  // simulated seconds
  std::string text;
  // Who heard it: the person (or "operator") nearest the robot within the speaking distance
  // when it was said, empty when nobody was near enough. A referee checks that an answer was
  // said to the person who asked, not into an empty room.
  std::string addressee = {};
  double addressee_distance = 0.0;
};

// A fault the simulator injected, for referees: every failure of a run names its cause.
struct FaultEvent {
  double time = 0.0;
  std::string kind;    // unreachable, grasp_failed, missed, misclassified, frozen, false_detection,
                       // door_shut (closed at the start), door_in_the_way (a drive found it shut),
                       // door_opened (by the robot), door_opened_by_someone (the robot asked),
                       // door_closed (it stayed shut: locked, nobody came), walked_away, misheard
  std::string detail;  // what it concerned: a task type, an object, a door, a person
};

enum class ArmState { home, moving, extended };
[[nodiscard]] const char* to_string(ArmState state);

// A place the base can drive to, and what it stands for.
struct NavigationGoal {
  world::Point2 point;
  std::string target_id;    // room, location or person id; empty for a bare pose or the operator
  std::string description;  // for messages: "the kitchen", "Jane"
};

// Why something could not be done: a tasks::Reason and a sentence.
using tasks::Refusal;
template <class T>
using Expected = expected<T, Refusal>;

class RobotBody {
 public:
  RobotBody(world::World& ground_truth, SimConfig config, FaultConfig faults, std::uint64_t seed);

  // --- Clock and updates ----------------------------------------------------------------
  // Moves the base along its path and walking people along theirs, up to `now`.
  void advance(double now);
  [[nodiscard]] double now() const { return now_; }

  // --- Base -----------------------------------------------------------------------------
  [[nodiscard]] const world::Pose2D& pose() const { return pose_; }
  void set_pose(const world::Pose2D& pose);
  [[nodiscard]] std::string room_id() const;  // empty outside every room
  // Where a target is: a room, a location, a door, an object (where it stands), a person (by
  // id, name or description), "me", or a pose given as parameters x, y. Fails with not_found
  // or unreachable.
  [[nodiscard]] Expected<NavigationGoal> resolve_goal(const tasks::TaskInfo& info);
  // Plans a path to the goal and starts driving; fails with "unreachable" (no path, a closed
  // door in the way, or the fault config when `with_faults`). The base never opens a door
  // itself (Nav2 does not either): the open_door task does, asked for by the planner.
  [[nodiscard]] Expected<void> drive_to(const NavigationGoal& goal, bool with_faults = true);
  [[nodiscard]] bool driving() const { return !path_.empty(); }
  [[nodiscard]] bool arrived() const { return arrived_; }
  [[nodiscard]] double path_length() const { return path_length_; }
  [[nodiscard]] double travelled() const { return travelled_; }
  void stop_base();
  // Drives to a free spot within reach of the person (in their room when there is one);
  // face() then turns the robot towards them.
  [[nodiscard]] Expected<void> approach_person(const world::Person& person);
  void face(world::Point2 point);
  // After a drive to a person (or the operator): turn to them.
  void face_target(const NavigationGoal& goal);
  // The operator ("me"): the person with id "operator" in the world, else where the robot started.
  [[nodiscard]] world::Point2 operator_position() const;
  // The traversable point nearest to `point` within `max_distance` (inside the room when given);
  // the point itself in a world without a grid.
  [[nodiscard]] std::optional<world::Point2> free_point_near(world::Point2 point, double max_distance,
                                                             const std::string& room_id);

  // --- Arm ------------------------------------------------------------------------------
  [[nodiscard]] ArmState arm() const { return arm_; }
  void set_arm(ArmState state) { arm_ = state; }
  [[nodiscard]] const std::string& held_object() const { return held_; }
  // Takes the object into the hand; its placement in the world is the robot's position, updated
  // whenever the base stops (holder_of() says who holds it at any moment).
  void hold(const std::string& object_id);
  // Puts the held object on or in a location.
  void put_held(const std::string& location_id, world::Relation relation);
  // Hands the held object to a person, who holds it from then on.
  void hand_held_to(const std::string& person_id);
  // Who holds an object: "robot", a person's id, or empty when it stands somewhere.
  [[nodiscard]] std::string holder_of(std::string_view object_id) const;

  // --- Perception -----------------------------------------------------------------------
  // The objects the robot sees: those on the location (when given) or in the robot's room,
  // each missed with the fault config's miss rate. Held objects are not in view.
  [[nodiscard]] std::vector<const world::Object*> look_at_objects(const std::string& location_id);
  [[nodiscard]] std::vector<const world::Person*> look_at_people(const std::string& room_or_location_id);
  // Is the point within `range` of the robot, with no wall of the occupancy grid between
  // them (the last `clearance` metres before the point do not count: furniture the thing
  // stands on)?
  [[nodiscard]] bool in_sight(world::Point2 point, double range, double clearance = 0.6) const;
  // Does the object match a name-or-id and/or a category (with the knowledge base)?
  [[nodiscard]] bool object_matches(const world::Object& object, std::string_view name, std::string_view category) const;
  [[nodiscard]] bool person_matches(const world::Person& person, const tasks::PersonDescription& description) const;
  // The first match among what is seen; with the misclassification rate, another object seen
  // is taken for it instead (the wrong object recognised).
  [[nodiscard]] const world::Object* recognise_object(const std::vector<const world::Object*>& seen,
                                                      std::string_view name, std::string_view category);
  // Resolves a room or location word (id or name) to its id; empty when unknown.
  [[nodiscard]] std::string place_id(std::string_view word) const;
  // Is the robot where it can see or reach `place_id` (in that room, or within reach of that
  // location's footprint)? Empty place: anywhere.
  [[nodiscard]] bool can_inspect(const std::string& place_id) const;
  [[nodiscard]] double distance_to_person(const world::Person& person) const;

  // --- People ---------------------------------------------------------------------------
  // Makes the person walk along a path at the people speed (follow) or stay at the robot's
  // side (guide: they follow the robot).
  [[nodiscard]] Expected<void> walk_person_to(const std::string& person_id, world::Point2 goal);
  void escort(const std::string& person_id) { escorted_ = person_id; }
  void stop_people();
  [[nodiscard]] bool person_walking(const std::string& person_id) const;
  void move_person(const std::string& person_id, world::Point2 position);
  [[nodiscard]] const std::string& escorted() const { return escorted_; }

  // How far from a door the robot sees (and counts as at the door) the people around it.
  [[nodiscard]] double door_radius() const { return 2.0 * config_.reach; }

  // --- Doors ----------------------------------------------------------------------------
  // The closed door that shut the way in the last resolve_goal or drive_to that failed for it
  // (the first one along the way were it open); empty otherwise.
  [[nodiscard]] const std::string& door_in_the_way() const { return door_in_the_way_; }
  // The door a word names (id or name); for an empty word the nearest door within
  // door_radius(). Null when there is none.
  [[nodiscard]] const world::Door* door_named(std::string_view word) const;
  // Is the robot at the door (within door_radius() of its middle)?
  [[nodiscard]] bool at_door(const world::Door& door) const;
  // Locked by the fault config: the robot cannot open it, only someone it asks.
  [[nodiscard]] bool door_locked(const std::string& door_id) const;
  // Does someone come to open this locked door when the robot asks (fault config's
  // door_help_rate, drawn once per door)?
  [[nodiscard]] bool someone_opens(const std::string& door_id) const;
  // A door the robot tried and could not get opened: the way is looked for round it from then
  // on (door_in_the_way() names another door, or none).
  void mark_found_locked(const std::string& door_id);
  [[nodiscard]] bool found_locked(const std::string& door_id) const;
  void set_door_open(const std::string& door_id, bool open);

  // --- Speech ---------------------------------------------------------------------------
  void say(const std::string& text);
  // A robot turns to the person it talks to: the nearest within speaking distance who fits
  // `listener` (the operator for "me"; where they were found does not matter now). Nothing
  // happens when nobody near fits (the line then goes to whoever the robot faces).
  void turn_to_listener(const tasks::PersonDescription& listener);
  [[nodiscard]] double speech_duration(const std::string& text) const;
  [[nodiscard]] const std::vector<SpeechLine>& speech_log() const { return speech_log_; }
  void set_speech_output(std::function<void(const SpeechLine&)> output) { speech_output_ = std::move(output); }
  // What hear takes next: answers set by the caller first, then the config's hear_script.
  void script_answers(const std::vector<std::string>& answers);
  [[nodiscard]] std::optional<std::string> next_heard();

  // --- Memory ---------------------------------------------------------------------------
  void remember(const std::string& entity_id, const std::string& name) { learned_[entity_id] = name; }
  [[nodiscard]] std::string learned_name(const std::string& entity_id) const;

  // --- Faults and chance ----------------------------------------------------------------
  [[nodiscard]] bool chance(double probability);  // one draw; false for probability <= 0
  // A fault fired: written to the fault log a referee reads.
  void note_fault(std::string kind, std::string detail);
  [[nodiscard]] const std::vector<FaultEvent>& fault_log() const { return fault_log_; }
  // Closes doors of the home as the fault config says (once, before the run): most of them
  // the robot can open (open_door), the others are locked.
  void close_doors_by_faults();
  // Answers and questions heard pass through here: with the mishear rate, a word is lost.
  [[nodiscard]] std::string as_heard(const std::string& said);
  [[nodiscard]] std::size_t pick(std::size_t count);
  [[nodiscard]] bool freezes(const std::string& task_type);

  [[nodiscard]] world::World& world() { return world_; }
  [[nodiscard]] const world::World& world() const { return world_; }
  [[nodiscard]] const SimConfig& config() const { return config_; }
  [[nodiscard]] const FaultConfig& faults() const { return faults_; }
  void set_faults(FaultConfig faults) { faults_ = std::move(faults); }

  // Fills robot_pose and holding into a status.
  void decorate(tasks::TaskStatus& status) const;

 private:
  struct Walk {
    std::vector<world::Point2> path;
    std::size_t next = 0;
  };
  // The planning grid of the map with its doors as they are, and `also_open` open as well.
  const GridPlanner& planner(const std::vector<std::string>& also_open = {});
  [[nodiscard]] Expected<NavigationGoal> resolve_goal_point(const tasks::TaskInfo& info);
  [[nodiscard]] bool reachable(world::Point2 point) const;
  // The first closed door along the way to `to` were every closed door open; empty when
  // no closed door is in the way.
  [[nodiscard]] std::string first_closed_door_towards(world::Point2 to);
  // The segment a closed door shuts: its passage, or a door-wide gap along the wall for a
  // door given as one point.
  [[nodiscard]] std::pair<world::Point2, world::Point2> door_gap(const world::Door& door) const;
  void maybe_walk_away(const NavigationGoal& goal);
  [[nodiscard]] const world::Object* phantom_at(const std::string& place_id);
  [[nodiscard]] std::string addressee_of_speech(double& distance) const;
  [[nodiscard]] const std::vector<std::uint8_t>& walls() const;
  [[nodiscard]] std::optional<std::vector<world::Point2>> plan(world::Point2 from, world::Point2 to);
  [[nodiscard]] std::optional<world::Point2> free_point_near_person(const world::Person& person);
  [[nodiscard]] std::optional<world::Point2> free_point_near_someone(world::Point2 where, const world::Room* room);
  [[nodiscard]] std::optional<world::Point2> free_point_in_room(const world::Room& room);
  [[nodiscard]] std::optional<world::Point2> free_point_before(const world::Location& location);
  [[nodiscard]] const world::Person* find_person(const tasks::PersonDescription& description) const;
  void mark_reachable_cells();
  [[nodiscard]] const world::Object* find_object_named(std::string_view word) const;
  void advance_base(double dt);
  void advance_people(double dt);
  void carry_held_object();
  void apply(const world::UpdateRequest& request);
  [[nodiscard]] double uniform();

  world::World& world_;
  SimConfig config_;
  FaultConfig faults_;
  std::mt19937_64 random_;
  double now_ = 0.0;

  world::Pose2D pose_{};
  world::Point2 start_position_{};
  // Whom turn_to_listener turned the robot to, and the pose it then had: while the robot stays
  // so, that person is the one it speaks to (unless someone stands right in between).
  std::string turned_to_;
  world::Pose2D turned_pose_{};
  std::vector<world::Point2> path_;
  std::size_t next_waypoint_ = 0;
  double path_length_ = 0.0;
  double travelled_ = 0.0;
  bool arrived_ = false;

  ArmState arm_ = ArmState::home;
  std::string held_;
  std::map<std::string, std::string> held_by_person_;  // object id -> person id

  std::map<std::string, Walk> walks_;  // person id -> their walk
  std::string escorted_;

  std::vector<SpeechLine> speech_log_;
  std::function<void(const SpeechLine&)> speech_output_;
  std::deque<std::string> scripted_;
  std::size_t config_script_next_ = 0;
  std::map<std::string, std::string> learned_;

  std::vector<FaultEvent> fault_log_;
  // The occupied cells of the grid that block sight: walls, not furniture (one sees over a
  // table). Made once per grid revision.
  mutable std::vector<std::uint8_t> walls_;
  mutable std::uint64_t walls_revision_ = ~std::uint64_t{0};
  std::deque<world::Object> phantoms_;         // things seen that are not there (stable addresses)
  std::vector<std::string> locked_doors_;      // closed doors only someone the robot asks can open
  std::vector<std::string> doors_someone_opens_;  // locked doors someone opens when asked
  std::vector<std::string> doors_found_locked_;   // locked doors the robot tried in vain
  std::string door_in_the_way_;                // see door_in_the_way()

  // Planning grids by map revision and door states, most recent first: the robot asks for the
  // grid with closed doors open to say which one is in its way (stable addresses: a list).
  std::list<std::pair<std::uint64_t, GridPlanner>> planners_;
  std::optional<Reachability> reachable_;  // while resolve_goal runs: where the robot can get to
};

}  // namespace errand::sim
