#include "errand/sim/body.hpp"

#include <algorithm>
#include <cmath>

#include "errand/common/text.hpp"

namespace errand::sim {
namespace {

constexpr const char* operator_id = "operator";

std::optional<double> number(const std::vector<tasks::Parameter>& parameters, std::string_view key) {
  const std::string* text = tasks::find_parameter(parameters, key);
  if (!text) return std::nullopt;
  try {
    std::size_t used = 0;
    double value = std::stod(*text, &used);
    if (used != text->size() || !std::isfinite(value)) return std::nullopt;
    return value;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

double segment_distance(world::Point2 a, world::Point2 b, world::Point2 p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return world::distance(p, {a.x + dx * t, a.y + dy * t});
}

// Do the segments ab and cd cross? (Touching at an end does not count: a sight line that
// grazes a door's hinge still sees.)
bool segments_cross(world::Point2 a, world::Point2 b, world::Point2 c, world::Point2 d) {
  auto side = [](world::Point2 p, world::Point2 q, world::Point2 r) {
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

double path_length_of(const std::vector<world::Point2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += world::distance(path[i - 1], path[i]);
  return length;
}

// Moves `position` along `path` from waypoint `next` by up to `budget` metres; returns the
// metres moved. `next` ends at path.size() when the end is reached.
double move_along(world::Point2& position, const std::vector<world::Point2>& path, std::size_t& next,
                  double budget, double* heading) {
  double moved = 0.0;
  while (next < path.size() && budget > 1e-12) {
    world::Point2 target = path[next];
    double gap = world::distance(position, target);
    if (gap > 1e-9 && heading) *heading = std::atan2(target.y - position.y, target.x - position.x);
    if (gap <= budget) {
      position = target;
      budget -= gap;
      moved += gap;
      ++next;
    } else {
      position.x += (target.x - position.x) * budget / gap;
      position.y += (target.y - position.y) * budget / gap;
      moved += budget;
      budget = 0.0;
    }
  }
  return moved;
}

}  // namespace

const char* to_string(ArmState state) {
  switch (state) {
    case ArmState::home: return "home";
    case ArmState::moving: return "moving";
    case ArmState::extended: return "extended";
  }
  return "?";
}

RobotBody::RobotBody(world::World& ground_truth, SimConfig config, FaultConfig faults, std::uint64_t seed)
    : world_(ground_truth), config_(std::move(config)), faults_(std::move(faults)), random_(seed) {}

// --- Clock ---------------------------------------------------------------------------------

void RobotBody::advance(double now) {
  const double dt = now - now_;
  if (dt <= 0.0) return;
  now_ = now;
  advance_base(dt);
  advance_people(dt);
}

void RobotBody::advance_base(double dt) {
  if (path_.empty()) return;
  world::Point2 position = pose_.position();
  double heading = pose_.yaw;
  travelled_ += move_along(position, path_, next_waypoint_, config_.robot_speed * dt, &heading);
  pose_ = {position.x, position.y, heading};
  if (next_waypoint_ >= path_.size()) {
    path_.clear();
    arrived_ = true;
    carry_held_object();
  }
  if (!escorted_.empty() && world_.person(escorted_)) {
    // The escorted person walks a step behind the robot, and beside it once it stops.
    world::Point2 behind{pose_.x - std::cos(pose_.yaw) * 0.7, pose_.y - std::sin(pose_.yaw) * 0.7};
    if (arrived_) behind = free_point_near(pose_.position(), 1.0, room_id()).value_or(behind);
    move_person(escorted_, behind);
  }
}

void RobotBody::advance_people(double dt) {
  if (walks_.empty()) return;
  world::UpdateRequest request;
  for (auto it = walks_.begin(); it != walks_.end();) {
    const world::Person* person = world_.person(it->first);
    if (!person) {
      it = walks_.erase(it);
      continue;
    }
    world::Point2 position = person->position.position();
    double heading = person->position.yaw;
    move_along(position, it->second.path, it->second.next, config_.person_speed * dt, &heading);
    request.move_person(it->first, {position.x, position.y, heading}, "");
    it = it->second.next >= it->second.path.size() ? walks_.erase(it) : std::next(it);
  }
  apply(request);
  for (const auto& [object, person] : held_by_person_) {
    if (auto where = world_.position_of(person)) {
      world::UpdateRequest carry;
      carry.move_object(object, {"", world::Relation::on, *where});
      apply(carry);
    }
  }
}

void RobotBody::apply(const world::UpdateRequest& request) {
  if (!request.empty()) (void)world_.apply(request);
}

// --- Base ----------------------------------------------------------------------------------

void RobotBody::set_pose(const world::Pose2D& pose) {
  pose_ = pose;
  start_position_ = pose.position();
  stop_base();
}

std::string RobotBody::room_id() const {
  const world::Room* room = world_.room_at(pose_.position());
  return room ? room->id : std::string();
}

world::Point2 RobotBody::operator_position() const {
  if (const world::Person* person = world_.person(operator_id)) return person->position.position();
  return start_position_;
}

void RobotBody::stop_base() {
  path_.clear();
  next_waypoint_ = 0;
  carry_held_object();
}

// The planning grid changes with the map and with doors opening or closing, not with people
// or objects moving, so it is rebuilt only then.
const GridPlanner& RobotBody::planner(const std::vector<std::string>& also_open) {
  auto is_open = [&](const world::Door& door) {
    return door.open || std::find(also_open.begin(), also_open.end(), door.id) != also_open.end();
  };
  std::uint64_t key = world_.grid_revision() * 1000003u;
  for (const auto& door : world_.semantic().doors) {
    key = key * 31u + (is_open(door) ? 1u : 2u);
  }
  for (auto it = planners_.begin(); it != planners_.end(); ++it) {
    if (it->first != key) continue;
    if (it != planners_.begin()) planners_.splice(planners_.begin(), planners_, it);
    return planners_.front().second;
  }
  constexpr std::size_t kept_grids = 4;
  if (planners_.size() >= kept_grids) planners_.pop_back();
  planners_.emplace_front(key, GridPlanner(world_.grid(), config_.robot_radius));
  GridPlanner& grid = planners_.front().second;
  for (const auto& door : world_.semantic().doors) {
    if (is_open(door) || door.passage.empty()) continue;
    auto [a, b] = door_gap(door);
    grid.block_segment(a, b);
  }
  return grid;
}

std::pair<world::Point2, world::Point2> RobotBody::door_gap(const world::Door& door) const {
  world::Point2 a = door.passage.empty() ? door.midpoint() : door.passage.front();
  world::Point2 b = door.passage.empty() ? door.midpoint() : door.passage.back();
  if (door.passage.size() >= 2 && world::distance(a, b) >= 1e-6) return {a, b};
  // One point: a door-wide gap along the wall the two rooms share there.
  world::Point2 middle = door.midpoint();
  double angle = 0.0;
  double best = 1e18;
  if (const world::Room* room = world_.room(door.room_a)) {
    const auto& outline = room->outline;
    for (std::size_t i = 0; i < outline.size(); ++i) {
      world::Point2 p = outline[i], q = outline[(i + 1) % outline.size()];
      double gap = segment_distance(p, q, middle);
      if (gap < best) {
        best = gap;
        angle = std::atan2(q.y - p.y, q.x - p.x);
      }
    }
  }
  const double half = config_.door_width / 2.0;
  return {{middle.x - std::cos(angle) * half, middle.y - std::sin(angle) * half},
          {middle.x + std::cos(angle) * half, middle.y + std::sin(angle) * half}};
}

std::optional<world::Point2> RobotBody::free_point_near(world::Point2 point, double max_distance,
                                                        const std::string& room_id) {
  const GridPlanner& grid = planner();
  if (grid.empty()) return point;
  const world::Room* room = room_id.empty() ? nullptr : world_.room(room_id);
  auto found = grid.nearest_traversable_if(point, max_distance, [&](world::Point2 candidate) {
    return (!room || world::covers(room->outline, candidate)) && reachable(candidate);
  });
  return found;
}

// A spot within reach of the person, in their room: the nearest free cell could be behind the
// wall of the next room.
// Not on their toes: a person takes up room, so the spot is at least a personal distance away.
std::optional<world::Point2> RobotBody::free_point_near_person(const world::Person& person) {
  return free_point_near_someone(person.position.position(), world_.room_of(person.id));
}

// Where the robot stops to be with someone: at a personal distance, in their room, and where
// nobody else stands on that spot or between it and them (the robot faces the one it came to,
// not a bystander). Without such a spot, any free one near them.
std::optional<world::Point2> RobotBody::free_point_near_someone(world::Point2 where, const world::Room* room) {
  constexpr double personal_distance = 0.6;
  const GridPlanner& grid = planner();
  if (grid.empty()) return where;
  auto clear_of_others = [&](world::Point2 candidate) {
    for (const auto& other : world_.semantic().people) {
      const world::Point2 at = other.position.position();
      if (world::distance(at, where) < 0.05) continue;  // the one the robot comes to
      if (world::distance(at, candidate) < 0.5) return false;
      // Standing between: near the line from the spot to the person, and nearer than them.
      const double along = world::distance(candidate, where);
      const double dx = where.x - candidate.x, dy = where.y - candidate.y;
      const double t = along < 1e-9 ? 0.0 : ((at.x - candidate.x) * dx + (at.y - candidate.y) * dy) / (along * along);
      if (t > 0.0 && t < 1.0 && world::distance(at, {candidate.x + t * dx, candidate.y + t * dy}) < 0.35) return false;
    }
    return true;
  };
  for (bool strict : {true, false}) {
    for (const world::Room* inside : {room, static_cast<const world::Room*>(nullptr)}) {
      if (inside == nullptr && room == nullptr && inside != room) continue;
      auto found = grid.nearest_traversable_if(where, config_.reach, [&](world::Point2 candidate) {
        return world::distance(candidate, where) >= personal_distance &&
               (inside == nullptr || world::covers(inside->outline, candidate)) && (!strict || clear_of_others(candidate)) &&
               reachable(candidate);
      });
      if (found) return found;
    }
  }
  return free_point_near(where, config_.reach, room ? room->id : "");
}

std::optional<world::Point2> RobotBody::free_point_in_room(const world::Room& room) {
  world::Point2 inside = world::interior_point(room.outline);
  world::Box2 box = world::bounding_box(room.outline);
  double extent = world::distance(box.min, box.max);
  return free_point_near(inside, extent, room.id);
}

std::optional<world::Point2> RobotBody::free_point_before(const world::Location& location) {
  const GridPlanner& grid = planner();
  world::Point2 centre = location.footprint.empty() ? world_.position_of(location.id).value_or(world::Point2{})
                                                    : world::centroid(location.footprint);
  if (grid.empty()) return centre;
  double extent = config_.approach_distance;
  if (!location.footprint.empty()) {
    world::Box2 box = world::bounding_box(location.footprint);
    extent += world::distance(box.min, box.max);
  }
  auto near_enough = [&](world::Point2 candidate) {
    return location.footprint.empty() ? world::distance(candidate, centre) <= config_.approach_distance
                                      : world::distance_to_area(location.footprint, candidate) <= config_.approach_distance;
  };
  const world::Room* room = world_.room_of(location.id);
  if (room) {
    auto inside = grid.nearest_traversable_if(centre, extent, [&](world::Point2 candidate) {
      return near_enough(candidate) && world::covers(room->outline, candidate) && reachable(candidate);
    });
    if (inside) return inside;
    // There is a spot in its room, but the robot cannot get there now (a closed door): the
    // other side of the wall is not "at" it.
    auto shut_out = grid.nearest_traversable_if(centre, extent, [&](world::Point2 candidate) {
      return near_enough(candidate) && world::covers(room->outline, candidate);
    });
    if (shut_out) return std::nullopt;
  }
  return grid.nearest_traversable_if(centre, extent,
                                     [&](world::Point2 candidate) { return near_enough(candidate) && reachable(candidate); });
}

std::string RobotBody::place_id(std::string_view word) const {
  if (word.empty()) return {};
  if (world_.room(word) || world_.location(word) || world_.door(word)) return std::string(word);
  for (auto kind : {world::EntityKind::room, world::EntityKind::location, world::EntityKind::door}) {
    if (auto found = world_.find(word, kind)) return found->id;
  }
  return {};
}

const world::Object* RobotBody::find_object_named(std::string_view word) const {
  auto found = world_.find(word, world::EntityKind::object);
  return found ? world_.object(found->id) : nullptr;
}

const world::Person* RobotBody::find_person(const tasks::PersonDescription& description) const {
  if (description.me) return world_.person(operator_id);
  for (const auto& person : world_.semantic().people) {
    if (person_matches(person, description)) return &person;
  }
  return nullptr;
}

bool RobotBody::reachable(world::Point2 point) const { return !reachable_ || reachable_->contains(point); }

// The cells the robot can get to from where it stands, through the doors as they are.
// The world is not changed here (callers hold references into it).
void RobotBody::mark_reachable_cells() {
  if (planner().empty()) return;
  reachable_ = planner().reachable_from(pose_.position());
}

Expected<NavigationGoal> RobotBody::resolve_goal(const tasks::TaskInfo& info) {
  door_in_the_way_.clear();
  // Goals are chosen among the cells the robot can get to from where it stands now.
  mark_reachable_cells();
  auto goal = resolve_goal_point(info);
  reachable_.reset();
  if (!goal && goal.error().reason == tasks::Reason::unreachable) {
    // Say why: a closed door shuts the way (the goal is reachable with the doors open).
    std::vector<std::string> closed;
    for (const auto& door : world_.semantic().doors)
      if (!door.open && !found_locked(door.id)) closed.push_back(door.id);
    if (!closed.empty() && !planner().empty()) {
      reachable_ = planner(closed).reachable_from(pose_.position());
      auto behind_a_door = resolve_goal_point(info);
      reachable_.reset();
      if (behind_a_door) {
        door_in_the_way_ = first_closed_door_towards(behind_a_door->point);
        note_fault("door_in_the_way", door_in_the_way_.empty() ? behind_a_door->description : door_in_the_way_);
        return tasks::refuse(tasks::Reason::unreachable, "a closed door shuts the way to " + behind_a_door->description);
      }
    }
  }
  return goal;
}

Expected<NavigationGoal> RobotBody::resolve_goal_point(const tasks::TaskInfo& info) {
  auto x = number(info.parameters, "x");
  auto y = number(info.parameters, "y");
  if (x && y) return NavigationGoal{{*x, *y}, "", "the pose (" + std::to_string(*x) + ", " + std::to_string(*y) + ")"};
  const std::string& word = info.location;
  if (word.empty() && !info.person.empty()) {
    if (info.person.me && !world_.person(operator_id)) return NavigationGoal{operator_position(), "", "you"};
    const world::Person* person = find_person(info.person);
    if (!person) {
      return tasks::refuse(tasks::Reason::not_found, "there is nobody like that in this home");
    }
    auto spot = free_point_near_person(*person);
    if (!spot) {
      return tasks::refuse(tasks::Reason::unreachable, "I cannot get next to " + person->name + " from here");
    }
    return NavigationGoal{*spot, person->id, person->name.empty() ? person->id : person->name};
  }
  if (word.empty()) {
    return tasks::refuse(tasks::Reason::bad_request, "no place to go was given");
  }
  if (same_name(word, "me")) {
    const world::Person* me = world_.person(operator_id);
    auto spot = me ? free_point_near_person(*me) : free_point_near_someone(operator_position(), nullptr);
    return NavigationGoal{spot.value_or(operator_position()), me ? operator_id : "", "you"};
  }
  const std::string id = place_id(word);
  std::optional<world::Point2> point;
  std::string description = "the " + (id.empty() ? std::string(word) : world_.name_of(id));
  if (const world::Room* room = world_.room(id)) {
    point = free_point_in_room(*room);
  } else if (const world::Location* location = world_.location(id)) {
    point = free_point_before(*location);
  } else if (const world::Door* door = world_.door(id)) {
    // A door's middle lies in its wall (a closed one is a wall): the nearest free spot this
    // side of it within the door's reach.
    point = free_point_near(door->midpoint(), door_radius(), "");
  } else if (const world::Object* object = world_.object(word) ? world_.object(word) : find_object_named(word)) {
    // An object: go to where it stands (its location's approach, else next to it).
    if (const world::Location* location = world_.location(object->placement.location)) {
      point = free_point_before(*location);
      if (point) return NavigationGoal{*point, location->id, "the " + location->name};
      description = "the " + location->name;
    } else {
      auto where = world_.position_of(object->id);
      if (where) point = free_point_near(*where, config_.reach, "");
      description = "the " + object->name;
    }
  } else if (auto person = world_.find(word, world::EntityKind::person)) {
    const world::Person* found = world_.person(person->id);
    point = free_point_near_person(*found);
    description = found->name;
    if (point) return NavigationGoal{*point, found->id, description};
  } else {
    return tasks::refuse(tasks::Reason::not_found, "there is no place called '" + word + "' in this home");
  }
  if (!point) {
    return tasks::refuse(tasks::Reason::unreachable, "I cannot get to " + description + " from here");
  }
  return NavigationGoal{*point, id, description};
}

std::optional<std::vector<world::Point2>> RobotBody::plan(world::Point2 from, world::Point2 to) {
  const GridPlanner& grid = planner();
  if (!grid.empty()) return grid.plan(from, to);
  // A world without a map: walk from room to room through the doors' midpoints.
  const world::Room* start = world_.room_at(from);
  const world::Room* goal = world_.room_at(to);
  std::vector<world::Point2> path{from};
  if (start && goal && start != goal) {
    auto rooms = world_.room_path(start->id, goal->id);
    if (!rooms) return std::nullopt;
    for (const auto& door_id : rooms->doors) path.push_back(world_.door(door_id)->midpoint());
  }
  path.push_back(to);
  return path;
}

Expected<void> RobotBody::drive_to(const NavigationGoal& goal, bool with_faults) {
  stop_base();
  arrived_ = false;
  travelled_ = 0.0;
  path_length_ = 0.0;
  for (const auto& target : faults_.unreachable_targets) {
    if (!with_faults) break;
    if (!goal.target_id.empty() && (target == goal.target_id || same_name(target, world_.name_of(goal.target_id)))) {
      return tasks::refuse(tasks::Reason::unreachable, goal.description + " cannot be reached");
    }
  }
  if (with_faults && chance(faults_.unreachable_rate)) {
    note_fault("unreachable", goal.description);
    return tasks::refuse(tasks::Reason::unreachable, "the way to " + goal.description + " is blocked");
  }
  door_in_the_way_.clear();
  auto path = plan(pose_.position(), goal.point);
  if (!path) {
    door_in_the_way_ = first_closed_door_towards(goal.point);
    const bool shut = !door_in_the_way_.empty();
    if (shut) note_fault("door_in_the_way", door_in_the_way_);
    return tasks::refuse(tasks::Reason::unreachable,
                         shut ? "a closed door shuts the way to " + goal.description : "there is no way to " + goal.description);
  }
  if (with_faults) maybe_walk_away(goal);
  path_length_ = path_length_of(*path);
  if (path_length_ <= config_.goal_tolerance) {
    arrived_ = true;
    return {};
  }
  path_ = std::move(*path);
  next_waypoint_ = 1;
  return {};
}

Expected<void> RobotBody::approach_person(const world::Person& person) {
  door_in_the_way_.clear();
  if (distance_to_person(person) <= config_.reach) {
    stop_base();
    arrived_ = true;
    return {};
  }
  mark_reachable_cells();
  auto spot = free_point_near_person(person);
  reachable_.reset();
  if (!spot) {
    // Behind a closed door? Then say which (the planner opens it and comes again).
    door_in_the_way_ = first_closed_door_towards(person.position.position());
    if (!door_in_the_way_.empty()) note_fault("door_in_the_way", door_in_the_way_);
    return tasks::refuse(tasks::Reason::unreachable, "I cannot get next to " + person.name + " from here");
  }
  return drive_to(NavigationGoal{*spot, person.id, person.name.empty() ? person.id : person.name});
}

void RobotBody::face(world::Point2 point) {
  if (world::distance(point, pose_.position()) > 1e-6) pose_.yaw = std::atan2(point.y - pose_.y, point.x - pose_.x);
}

void RobotBody::face_target(const NavigationGoal& goal) {
  if (goal.target_id.empty()) {
    if (goal.description == "you") face(operator_position());
    return;
  }
  if (const world::Person* person = world_.person(goal.target_id)) face(person->position.position());
}

// --- Arm -----------------------------------------------------------------------------------

void RobotBody::carry_held_object() {
  if (held_.empty()) return;
  world::UpdateRequest request;
  request.move_object(held_, {"", world::Relation::on, pose_.position()});
  apply(request);
}

void RobotBody::hold(const std::string& object_id) {
  held_ = object_id;
  held_by_person_.erase(object_id);
  carry_held_object();
}

void RobotBody::put_held(const std::string& location_id, world::Relation relation) {
  if (held_.empty()) return;
  std::optional<world::Point2> where;
  if (location_id.empty()) where = pose_.position();  // on the floor where the robot stands
  if (const world::Location* location = world_.location(location_id); location && !location->footprint.empty()) {
    where = world::interior_point(location->footprint);
  }
  world::UpdateRequest request;
  request.move_object(held_, {location_id, relation, where});
  apply(request);
  held_.clear();
}

void RobotBody::hand_held_to(const std::string& person_id) {
  if (held_.empty()) return;
  world::Point2 where = pose_.position();
  if (auto position = world_.position_of(person_id)) where = *position;
  world::UpdateRequest request;
  request.move_object(held_, {"", world::Relation::on, where});
  apply(request);
  held_by_person_[held_] = person_id;
  held_.clear();
}

std::string RobotBody::holder_of(std::string_view object_id) const {
  if (!held_.empty() && held_ == object_id) return "robot";
  auto found = held_by_person_.find(std::string(object_id));
  return found != held_by_person_.end() ? found->second : std::string();
}

// --- Perception ----------------------------------------------------------------------------

std::vector<const world::Object*> RobotBody::look_at_objects(const std::string& location_id) {
  std::vector<const world::Object*> candidates;
  const bool at_location = !location_id.empty() && world_.location(location_id);
  if (at_location) {
    candidates = world_.objects({.location = location_id});
  } else {
    std::string room = location_id.empty() ? room_id() : location_id;
    if (!room.empty()) candidates = world_.objects({.room = room});
  }
  std::vector<const world::Object*> seen;
  for (const world::Object* object : candidates) {
    if (!holder_of(object->id).empty()) continue;
    // Around a room the camera sees what is in sight and near enough, not the whole room.
    if (!at_location) {
      auto where = world_.position_of(object->id);
      if (!where || !in_sight(*where, config_.object_sight_range)) continue;
    }
    if (chance(faults_.perception_miss_rate)) {
      note_fault("missed", object->id);
      continue;
    }
    seen.push_back(object);
  }
  if (chance(faults_.false_detection_rate)) {
    std::string place = at_location ? location_id : (location_id.empty() ? room_id() : location_id);
    if (const world::Object* phantom = phantom_at(place)) seen.push_back(phantom);
  }
  return seen;
}

// Something seen that is not there: an object of a kind the home has, at the place looked at.
// It lives in the body (never in the world), so grasping it fails and a referee knows it for
// what it is.
const world::Object* RobotBody::phantom_at(const std::string& place_id) {
  const auto& objects = world_.semantic().objects;
  if (objects.empty()) return nullptr;
  world::Object phantom = objects[pick(objects.size())];
  phantom.id = "phantom_" + std::to_string(phantoms_.size() + 1);
  phantom.placement.location = world_.location(place_id) ? place_id : std::string();
  phantom.placement.position = world_.position_of(place_id);
  phantoms_.push_back(std::move(phantom));
  note_fault("false_detection", phantoms_.back().name);
  return &phantoms_.back();
}

bool RobotBody::in_sight(world::Point2 point, double range, double clearance) const {
  const world::Point2 from = pose_.position();
  const double length = world::distance(from, point);
  if (length > range) return false;
  // A closed door is a wall to the eye as well.
  for (const auto& door : world_.semantic().doors) {
    if (door.open) continue;
    auto [a, b] = door_gap(door);
    if (segments_cross(from, point, a, b)) return false;
  }
  const auto& grid = world_.grid();
  if (grid.empty()) return true;
  const auto& blocking = walls();
  const double step = std::max(grid.resolution(), 0.02);
  for (double travelled = config_.robot_radius; travelled < length - clearance; travelled += step) {
    const double t = travelled / length;
    world::Point2 probe{from.x + (point.x - from.x) * t, from.y + (point.y - from.y) * t};
    auto cell = grid.world_to_cell(probe);
    if (cell && blocking[cell->y * grid.width() + cell->x]) return false;
  }
  return true;
}

const std::vector<std::uint8_t>& RobotBody::walls() const {
  if (walls_revision_ == world_.grid_revision()) return walls_;
  const auto& grid = world_.grid();
  walls_.assign(grid.width() * grid.height(), 0);
  for (std::size_t y = 0; y < grid.height(); ++y) {
    for (std::size_t x = 0; x < grid.width(); ++x) {
      walls_[y * grid.width() + x] = grid.state({x, y}) == world::CellState::occupied ? 1 : 0;
    }
  }
  // Furniture is drawn into the grid too; its footprint does not block the view.
  for (const auto& location : world_.semantic().locations) {
    if (location.footprint.empty()) continue;
    world::Box2 box = world::bounding_box(location.footprint);
    auto low = grid.world_to_cell({box.min.x - grid.resolution(), box.min.y - grid.resolution()});
    auto high = grid.world_to_cell({box.max.x + grid.resolution(), box.max.y + grid.resolution()});
    if (!low || !high) continue;
    for (std::size_t y = low->y; y <= high->y; ++y) {
      for (std::size_t x = low->x; x <= high->x; ++x) {
        if (world::distance_to_area(location.footprint, grid.cell_center({x, y})) <= grid.resolution()) {
          walls_[y * grid.width() + x] = 0;
        }
      }
    }
  }
  walls_revision_ = world_.grid_revision();
  return walls_;
}

std::vector<const world::Person*> RobotBody::look_at_people(const std::string& place) {
  std::vector<const world::Person*> candidates;
  if (const world::Location* location = world_.location(place)) {
    for (const auto& person : world_.semantic().people) {
      if (person.location == location->id ||
          (!location->footprint.empty() &&
           world::distance_to_area(location->footprint, person.position.position()) <= config_.reach)) {
        candidates.push_back(&person);
      }
    }
  } else if (world_.door(place) != nullptr) {
    // "the person at the entrance": people stand around a door, not on it.
    auto door_position = world_.position_of(place);
    for (const auto& person : world_.semantic().people) {
      if (door_position && world::distance(*door_position, person.position.position()) <= door_radius()) {
        candidates.push_back(&person);
      }
    }
  } else {
    std::string room = place.empty() ? room_id() : place;
    if (!room.empty()) {
      for (const world::Person* person : world_.people({.room = room})) {
        if (in_sight(person->position.position(), config_.person_sight_range, 0.3)) candidates.push_back(person);
      }
    }
    if (place.empty()) {
      // Around the robot: standing in a doorway, the person beside it may be across the line
      // between two rooms.
      for (const auto& person : world_.semantic().people) {
        bool listed = std::find(candidates.begin(), candidates.end(), &person) != candidates.end();
        if (!listed && world::distance(person.position.position(), pose_.position()) <= door_radius()) {
          candidates.push_back(&person);
        }
      }
    }
  }
  std::vector<const world::Person*> seen;
  for (const world::Person* person : candidates) {
    if (person->id == operator_id) continue;
    if (chance(faults_.perception_miss_rate)) {
      note_fault("missed", person->id);
      continue;
    }
    seen.push_back(person);
  }
  return seen;
}

bool RobotBody::object_matches(const world::Object& object, std::string_view name, std::string_view category) const {
  if (!name.empty()) {
    bool named = object.id == name || same_name(object.name, name) || same_name(learned_name(object.id), name) ||
                 std::any_of(object.synonyms.begin(), object.synonyms.end(),
                             [&](const std::string& synonym) { return same_name(synonym, name); });
    if (!named) return false;
  }
  if (!category.empty() && !world_.category_matches(normalize_name(object.category), normalize_name(category)) &&
      !same_name(object.category, category)) {
    return false;
  }
  return true;
}

bool RobotBody::person_matches(const world::Person& person, const tasks::PersonDescription& d) const {
  auto term = [&](const std::string& have, const std::string& want) {
    return want.empty() || same_name(have, want) ||
           (!have.empty() && world_.category_matches(normalize_name(have), normalize_name(want)));
  };
  if (d.me) return person.id == operator_id || same_name(person.name, operator_id);
  if (!d.name.empty() && !same_name(person.name, d.name) && person.id != d.name &&
      !same_name(learned_name(person.id), d.name)) {
    return false;
  }
  if (!term(person.gesture, d.gesture) || !term(person.pose, d.pose)) return false;
  if (!d.clothing_color.empty() || !d.clothing_garment.empty()) {
    bool dressed = std::any_of(person.clothing.begin(), person.clothing.end(), [&](const world::Clothing& c) {
      return term(c.color, d.clothing_color) && term(c.garment, d.clothing_garment);
    });
    if (!dressed) return false;
  }
  if (!d.at.empty()) {
    const std::string place = place_id(d.at);
    if (place.empty()) return false;
    if (const world::Location* location = world_.location(place)) {
      bool near = person.location == place ||
                  (!location->footprint.empty() &&
                   world::distance_to_area(location->footprint, person.position.position()) <= config_.reach);
      if (!near) return false;
    } else {
      const world::Room* room = world_.room_of(person.id);
      if (!room || room->id != place) return false;
    }
  }
  return true;
}

const world::Object* RobotBody::recognise_object(const std::vector<const world::Object*>& seen,
                                                 std::string_view name, std::string_view category) {
  const world::Object* match = nullptr;
  std::vector<const world::Object*> others;
  for (const world::Object* object : seen) {
    if (object_matches(*object, name, category)) {
      if (!match) match = object;
    } else {
      others.push_back(object);
    }
  }
  if (match && !others.empty() && chance(faults_.misclassification_rate)) {
    const world::Object* taken = others[pick(others.size())];
    note_fault("misclassified", taken->id);
    return taken;
  }
  return match;
}

bool RobotBody::can_inspect(const std::string& place) const {
  if (place.empty()) return true;
  if (world_.room(place)) return room_id() == place;
  if (const world::Location* location = world_.location(place)) {
    if (location->footprint.empty()) {
      auto where = world_.position_of(place);
      return where && world::distance(*where, pose_.position()) <= config_.reach;
    }
    return world::distance_to_area(location->footprint, pose_.position()) <= config_.reach;
  }
  if (world_.door(place) != nullptr) {
    auto where = world_.position_of(place);
    return where && world::distance(*where, pose_.position()) <= door_radius();
  }
  return false;
}

double RobotBody::distance_to_person(const world::Person& person) const {
  return world::distance(person.position.position(), pose_.position());
}

// --- People --------------------------------------------------------------------------------

Expected<void> RobotBody::walk_person_to(const std::string& person_id, world::Point2 goal) {
  const world::Person* person = world_.person(person_id);
  if (!person) {
    return tasks::refuse(tasks::Reason::not_found, "that person is not here");
  }
  auto path = plan(person->position.position(), goal);
  if (!path && !planner().empty()) {
    // People squeeze where the robot's base cannot (between a bin and the wall): they step out
    // to the nearest spot the robot's map counts as open, then walk as the robot would.
    // The same at the goal (a room's middle may be under its table); the way out must lead
    // to the goal, not into a pocket between the furniture.
    auto way_in = planner().nearest_traversable(goal, 1.5);
    std::optional<world::Point2> way_out;
    if (way_in) {
      auto connected = planner().reachable_from(*way_in);
      way_out = planner().nearest_traversable_if(person->position.position(), 2.5,
                                                 [&](world::Point2 point) { return connected.contains(point); });
    }
    if (way_out && way_in) {
      path = plan(*way_out, *way_in);
      if (path) path->insert(path->begin(), person->position.position());
    }
  }
  if (!path) {
    return tasks::refuse(tasks::Reason::unreachable, person->name + " cannot get there");
  }
  walks_[person_id] = Walk{std::move(*path), 1};
  return {};
}

void RobotBody::stop_people() {
  walks_.clear();
  escorted_.clear();
}

bool RobotBody::person_walking(const std::string& person_id) const { return walks_.count(person_id) > 0; }

void RobotBody::move_person(const std::string& person_id, world::Point2 position) {
  const world::Person* person = world_.person(person_id);
  if (!person) return;
  world::UpdateRequest request;
  request.move_person(person_id, {position.x, position.y, person->position.yaw}, "");
  apply(request);
}

// --- Speech --------------------------------------------------------------------------------

void RobotBody::say(const std::string& text) {
  SpeechLine line{now_, text};
  line.addressee = addressee_of_speech(line.addressee_distance);
  speech_log_.push_back(line);
  if (speech_output_) speech_output_(line);
}

void RobotBody::turn_to_listener(const tasks::PersonDescription& listener) {
  if (listener.empty()) return;
  tasks::PersonDescription who = listener;
  who.at.clear();
  // "the person at the coffee table": only a place, which says nothing about who of the people
  // near is meant; the robot keeps facing the one it found there.
  if (who.empty()) return;
  std::optional<world::Point2> nearest;
  std::string nearest_id;
  double best = config_.speaking_distance;
  auto consider = [&](const std::string& id, world::Point2 where) {
    double gap = world::distance(where, pose_.position());
    if (gap > best) return;
    best = gap;
    nearest = where;
    nearest_id = id;
  };
  for (const auto& person : world_.semantic().people)
    if (person_matches(person, who)) consider(person.id, person.position.position());
  if (who.me && !world_.person(operator_id)) consider(operator_id, start_position_);
  if (nearest && world::distance(*nearest, pose_.position()) > 0.05) face(*nearest);
  turned_to_ = nearest_id;
  turned_pose_ = pose_;
}

// Whom the robot speaks to: of the people within the speaking distance, the one it faces (a
// robot turns to the person it talks to), else the nearest. The operator counts as a person, or
// stands where the robot started when the world has none.
std::string RobotBody::addressee_of_speech(double& distance) const {
  struct Listener {
    std::string id;
    double distance;
    double off;  // angle between the robot's heading and the listener
  };
  std::vector<Listener> listeners;
  auto consider = [&](const std::string& id, world::Point2 where) {
    double gap = world::distance(where, pose_.position());
    if (gap > config_.speaking_distance) return;
    double bearing = std::atan2(where.y - pose_.y, where.x - pose_.x);
    double off = gap < 0.3 ? 0.0 : std::abs(std::remainder(bearing - pose_.yaw, 2.0 * 3.141592653589793));
    listeners.push_back({id, gap, off});
  };
  for (const auto& person : world_.semantic().people) consider(person.id, person.position.position());
  if (!world_.person(operator_id)) consider(operator_id, start_position_);
  distance = 0.0;
  if (listeners.empty()) return {};
  constexpr double facing = 1.05;  // 60 degrees either side
  // The person the robot just turned to (and has not moved from since) is the one it speaks to,
  // unless someone else stands right in between.
  const bool still_turned = !turned_to_.empty() && world::distance(turned_pose_.position(), pose_.position()) < 1e-6 &&
                            std::abs(turned_pose_.yaw - pose_.yaw) < 1e-6;
  if (still_turned) {
    auto turned = std::find_if(listeners.begin(), listeners.end(), [&](const Listener& l) { return l.id == turned_to_; });
    if (turned != listeners.end() && turned->off <= facing) {
      const bool blocked = std::any_of(listeners.begin(), listeners.end(), [&](const Listener& l) {
        return l.id != turned->id && l.off < 0.1 && l.distance + 0.3 < turned->distance;
      });
      if (!blocked) {
        distance = turned->distance;
        return turned->id;
      }
    }
  }
  // Among the people the robot faces, the one it speaks to is the one most in front and near:
  // 20 degrees off its heading count as much as a metre further away (someone a step behind
  // the person the robot turned to is not the one addressed).
  constexpr double metres_per_radian = 1.0 / 0.35;
  auto best = std::min_element(listeners.begin(), listeners.end(), [&](const Listener& a, const Listener& b) {
    bool a_faced = a.off <= facing, b_faced = b.off <= facing;
    if (a_faced != b_faced) return a_faced;
    if (!a_faced) return a.distance < b.distance;
    return a.off * metres_per_radian + a.distance < b.off * metres_per_radian + b.distance;
  });
  distance = best->distance;
  return best->id;
}

std::string RobotBody::as_heard(const std::string& said) {
  if (!chance(faults_.mishear_rate)) return said;
  auto words = split_words(said);
  if (words.size() <= 1) return "sorry";
  words.erase(words.begin() + static_cast<std::ptrdiff_t>(pick(words.size())));
  std::string heard;
  for (const auto& word : words) heard += (heard.empty() ? "" : " ") + word;
  note_fault("misheard", said);
  return heard;
}

double RobotBody::speech_duration(const std::string& text) const {
  return std::max(0.5, static_cast<double>(split_words(text).size()) / config_.words_per_second);
}

void RobotBody::script_answers(const std::vector<std::string>& answers) {
  scripted_.insert(scripted_.end(), answers.begin(), answers.end());
}

std::optional<std::string> RobotBody::next_heard() {
  if (!scripted_.empty()) {
    std::string heard = scripted_.front();
    scripted_.pop_front();
    return heard;
  }
  if (config_script_next_ < config_.hear_script.size()) return config_.hear_script[config_script_next_++];
  return std::nullopt;
}

std::string RobotBody::learned_name(const std::string& entity_id) const {
  auto found = learned_.find(entity_id);
  return found != learned_.end() ? found->second : std::string();
}

// --- Chance --------------------------------------------------------------------------------

// Uniform in [0, 1) from the top 53 bits: the same numbers on every standard library, unlike
// std::uniform_real_distribution.
double RobotBody::uniform() { return static_cast<double>(random_() >> 11) * 0x1.0p-53; }

bool RobotBody::chance(double probability) {
  if (probability <= 0.0) return false;
  return uniform() < probability;
}

std::size_t RobotBody::pick(std::size_t count) {
  if (count <= 1) return 0;
  return static_cast<std::size_t>(uniform() * static_cast<double>(count)) % count;
}

bool RobotBody::freezes(const std::string& task_type) {
  if (std::find(faults_.frozen_tasks.begin(), faults_.frozen_tasks.end(), task_type) != faults_.frozen_tasks.end() ||
      chance(faults_.freeze_rate)) {
    note_fault("frozen", task_type);
    return true;
  }
  return false;
}

void RobotBody::note_fault(std::string kind, std::string detail) {
  fault_log_.push_back({now_, std::move(kind), std::move(detail)});
}

void RobotBody::close_doors_by_faults() {
  if (faults_.closed_door_rate <= 0.0) return;
  world::UpdateRequest request;
  for (const auto& door : world_.semantic().doors) {
    if (!door.open || !chance(faults_.closed_door_rate)) continue;
    request.set_door_open(door.id, false);
    bool openable = chance(faults_.openable_door_share);
    if (!openable) locked_doors_.push_back(door.id);
    // Whether someone is near enough to hear the robot ask is drawn once per door: asking
    // again does not bring anyone who is not there.
    if (!openable && chance(faults_.door_help_rate)) doors_someone_opens_.push_back(door.id);
    // Not yet a fault: a closed door matters only when it is in the robot's way.
    note_fault("door_shut", door.id + (openable ? " (the robot can open it)" : " (locked)"));
  }
  apply(request);
}

std::string RobotBody::first_closed_door_towards(world::Point2 to) {
  std::vector<std::string> closed;
  for (const auto& door : world_.semantic().doors)
    if (!door.open && !found_locked(door.id)) closed.push_back(door.id);
  if (closed.empty()) return {};
  if (planner().empty()) {
    // A world without a map: the first closed door on the room path.
    const world::Room* start = world_.room_at(pose_.position());
    const world::Room* goal = world_.room_at(to);
    if (!start || !goal) return {};
    auto rooms = world_.room_path(start->id, goal->id, world::RoomPathOptions{.through_closed_doors = true});
    if (!rooms) return {};
    for (const auto& id : rooms->doors)
      if (const world::Door* door = world_.door(id); door && !door->open) return id;
    return {};
  }
  auto path = planner(closed).plan(pose_.position(), to);
  if (!path) return {};
  // Walk the path from the robot: the first waypoint near a closed door names it.
  for (const auto& point : *path) {
    for (const auto& id : closed) {
      if (world::distance(point, world_.door(id)->midpoint()) <= config_.door_width) return id;
    }
  }
  return {};
}

const world::Door* RobotBody::door_named(std::string_view word) const {
  if (!word.empty()) {
    if (const world::Door* door = world_.door(word)) return door;
    auto found = world_.find(word, world::EntityKind::door);
    return found ? world_.door(found->id) : nullptr;
  }
  const world::Door* nearest = nullptr;
  double best = door_radius();
  for (const auto& door : world_.semantic().doors) {
    const double away = world::distance(door.midpoint(), pose_.position());
    if (away <= best) {
      best = away;
      nearest = &door;
    }
  }
  return nearest;
}

bool RobotBody::at_door(const world::Door& door) const {
  return world::distance(door.midpoint(), pose_.position()) <= door_radius();
}

bool RobotBody::door_locked(const std::string& door_id) const {
  return std::find(locked_doors_.begin(), locked_doors_.end(), door_id) != locked_doors_.end();
}

bool RobotBody::found_locked(const std::string& door_id) const {
  return std::find(doors_found_locked_.begin(), doors_found_locked_.end(), door_id) != doors_found_locked_.end();
}

void RobotBody::mark_found_locked(const std::string& door_id) {
  if (!found_locked(door_id)) doors_found_locked_.push_back(door_id);
}

bool RobotBody::someone_opens(const std::string& door_id) const {
  return std::find(doors_someone_opens_.begin(), doors_someone_opens_.end(), door_id) != doors_someone_opens_.end();
}

void RobotBody::set_door_open(const std::string& door_id, bool open) {
  world::UpdateRequest request;
  request.set_door_open(door_id, open);
  apply(request);
  if (open) std::erase(locked_doors_, door_id);
}

// A person the robot drives to may walk off meanwhile (the fault config's rate): a few metres
// away in their room, so that the robot must look again when it arrives.
void RobotBody::maybe_walk_away(const NavigationGoal& goal) {
  const world::Person* person = world_.person(goal.target_id);
  if (person == nullptr || person->id == operator_id || !chance(faults_.person_walks_away_rate)) return;
  const world::Room* room = world_.room_of(person->id);
  const world::Point2 from = person->position.position();
  const double angle = uniform() * 6.283185307179586;
  world::Point2 away{from.x + 3.0 * std::cos(angle), from.y + 3.0 * std::sin(angle)};
  auto spot = free_point_near(away, 2.5, room ? room->id : "");
  if (!spot || world::distance(*spot, from) < 1.5) return;
  if (walk_person_to(person->id, *spot)) note_fault("walked_away", person->id);
}

void RobotBody::decorate(tasks::TaskStatus& status) const {
  status.robot_pose = {pose_.x, pose_.y, pose_.yaw};
  status.holding = held_;
}

}  // namespace errand::sim
