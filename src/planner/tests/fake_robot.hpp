#pragma once
// A fake skill side and a fake map for the planner's unit tests: every task type is scripted
// (succeed, fail with a reason, freeze without ever answering, run until stopped), so each
// verification rule and each recovery can be driven exactly.

#include <algorithm>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "errand/common/text.hpp"
#include "errand/planner/map_view.hpp"
#include "errand/planner/task_planner.hpp"
#include "errand/transport/transport.hpp"

namespace errand::planner::testing {

using tasks::Parameter;
using tasks::TaskStatus;

struct Behaviour {
  enum class Kind { succeed, fail, freeze, run_until_stopped };
  Kind kind = Kind::succeed;
  double duration = 1.0;
  std::string reason;
  std::vector<Parameter> results;
};

inline Behaviour succeed(double seconds = 1.0, std::vector<Parameter> results = {}) {
  return {Behaviour::Kind::succeed, seconds, "", std::move(results)};
}
inline Behaviour fail(std::string reason, double seconds = 1.0, std::vector<Parameter> results = {}) {
  return {Behaviour::Kind::fail, seconds, std::move(reason), std::move(results)};
}
inline Behaviour freeze() { return {Behaviour::Kind::freeze, 0.0, "", {}}; }
inline Behaviour run_until_stopped() { return {Behaviour::Kind::run_until_stopped, 0.0, "", {}}; }

// Rooms are boxes along x: each location stands at a point inside its room.
struct FakePlace {
  std::string name;
  PlaceKind kind;
  std::string room;
  double x = 0.0;
  double y = 0.0;
};

struct FakeObject {
  std::string name;
  std::string category;
  std::string location;
};

class FakeMap final : public MapView {
 public:
  FakeMap() {
    // living room [0,5) - kitchen [5,10) - bedroom [10,15), in a row; office [15,20) beyond.
    rooms_ = {{"living room", 0}, {"kitchen", 5}, {"bedroom", 10}, {"office", 15}};
    for (const auto& [name, x0] : rooms_) places_.push_back({name, PlaceKind::room, name, x0 + 2.5, 2.5});
    places_.push_back({"sofa", PlaceKind::location, "living room", 1, 1});
    places_.push_back({"tv stand", PlaceKind::location, "living room", 4, 1});
    places_.push_back({"cabinet", PlaceKind::location, "kitchen", 6, 1});
    places_.push_back({"counter", PlaceKind::location, "kitchen", 8, 1});
    places_.push_back({"bed", PlaceKind::location, "bedroom", 12, 1});
    places_.push_back({"desk", PlaceKind::location, "office", 17, 1});
    places_.push_back({"bedroom door", PlaceKind::door, "", 9.5, 2.5});  // its kitchen side
    places_.push_back({"kitchen door", PlaceKind::door, "", 4.5, 2.5});   // its living-room side
    doors_ = {{"kitchen door", "living room", "kitchen"}, {"bedroom door", "kitchen", "bedroom"}};
    objects_ = {{"cola", "drink", "cabinet"}, {"juice", "drink", "counter"}, {"plate", "dish", "tv stand"},
                {"sponge", "cleaning supply", "counter"}};
    usual_ = {{"drink", {"counter", "cabinet"}}, {"dish", {"cabinet"}}, {"food", {"counter"}}};
    people_ = {{"robin", "bedroom"}, {"jane", "sofa"}};
  }

  [[nodiscard]] const FakePlace* find_place(std::string_view name) const {
    for (const auto& place : places_) {
      if (same_name(place.name, name)) return &place;
    }
    return nullptr;
  }

  std::optional<PlaceInfo> place(std::string_view name) const override {
    const auto* found = find_place(name);
    if (found == nullptr) return std::nullopt;
    return PlaceInfo{found->name, found->kind, found->room};
  }
  std::optional<std::string> room_at(double x, double y) const override {
    if (y < 0 || y > 5) return std::nullopt;
    for (const auto& [name, x0] : rooms_) {
      if (x >= x0 && x < x0 + 5) return name;
    }
    return std::nullopt;
  }
  std::vector<std::string> rooms_nearest_first(std::string_view from_room) const override {
    double from = 0;
    for (const auto& [name, x0] : rooms_) {
      if (same_name(name, from_room)) from = x0;
    }
    std::vector<std::pair<double, std::string>> ranked;
    for (const auto& [name, x0] : rooms_) ranked.emplace_back(std::abs(x0 - from), name);
    std::stable_sort(ranked.begin(), ranked.end(), [](auto& a, auto& b) { return a.first < b.first; });
    std::vector<std::string> names;
    for (auto& entry : ranked) names.push_back(entry.second);
    return names;
  }
  bool is_object(std::string_view name) const override {
    return std::any_of(objects_.begin(), objects_.end(), [&](auto& o) { return same_name(o.name, name); });
  }
  bool is_category(std::string_view name) const override {
    return std::any_of(objects_.begin(), objects_.end(), [&](auto& o) { return same_name(o.category, name); }) ||
           usual_.count(std::string(name)) > 0;
  }
  std::string category_of(std::string_view object) const override {
    for (const auto& o : objects_) {
      if (same_name(o.name, object)) return o.category;
    }
    return {};
  }
  std::vector<ObjectCandidate> object_candidates(std::string_view wanted, std::string_view near) const override {
    std::vector<ObjectCandidate> near_list;
    std::vector<ObjectCandidate> far_list;
    const auto* near_place = near.empty() ? nullptr : find_place(near);
    auto is_near = [&](const std::string& location) {
      if (near_place == nullptr) return true;
      const auto* place = find_place(location);
      return near_place->kind == PlaceKind::room ? place && same_name(place->room, near_place->name)
                                                 : same_name(location, near_place->name);
    };
    bool named = is_object(wanted);
    for (const auto& o : objects_) {
      if (named ? same_name(o.name, wanted) : same_name(o.category, wanted)) {
        (is_near(o.location) ? near_list : far_list).push_back({o.name, o.location, "seen there"});
      }
    }
    if (near_place != nullptr && near_place->kind != PlaceKind::room && near_list.empty()) {
      near_list.push_back({named ? std::string(wanted) : std::string{}, near_place->name, "you said so"});
    }
    auto category = named ? category_of(wanted) : std::string(wanted);
    for (const auto& usual : usual_places(category)) {
      bool known = false;
      for (auto& c : near_list) known |= same_name(c.location, usual);
      for (auto& c : far_list) known |= same_name(c.location, usual);
      if (!known) (is_near(usual) ? near_list : far_list).push_back({named ? std::string(wanted) : "", usual, "usually kept there"});
    }
    near_list.insert(near_list.end(), far_list.begin(), far_list.end());
    return near_list;
  }
  std::vector<std::string> usual_places(std::string_view category) const override {
    auto found = usual_.find(std::string(category));
    return found == usual_.end() ? std::vector<std::string>{} : found->second;
  }
  std::optional<std::string> person_place(std::string_view name) const override {
    auto found = people_.find(normalize_name(name));
    if (found == people_.end()) return std::nullopt;
    return found->second;
  }

  std::vector<DoorInfo> doors() const override { return doors_; }
  std::vector<std::string> surfaces_in(std::string_view room) const override {
    std::vector<std::string> surfaces;
    for (const auto& place : places_)
      if (place.kind == PlaceKind::location && same_name(place.room, room)) surfaces.push_back(place.name);
    return surfaces;
  }

  std::vector<std::pair<std::string, double>> rooms_;
  std::vector<FakePlace> places_;
  std::vector<DoorInfo> doors_;
  std::vector<FakeObject> objects_;
  std::map<std::string, std::vector<std::string>> usual_;
  std::map<std::string, std::string> people_;
};

// The skill side: one scripted run per request, in order per type; unscripted requests succeed
// after one second.
class FakeSkills final : public transport::PlannerEndpoint {
 public:
  explicit FakeSkills(const FakeMap& map) : map_(map) {
    types_ = {"navigate", "find_object", "grab", "place", "deliver", "find_person", "greet", "follow", "guide",
              "talk", "answer", "count", "describe", "learn", "recognize", "hear"};
  }

  void send(const tasks::TaskRequest& request) override {
    requests.push_back(request);
    inbox_.push_back(request);
  }
  std::vector<TaskStatus> receive() override {
    std::vector<TaskStatus> out;
    out.swap(outbox_);
    return out;
  }
  std::vector<tasks::TaskType> served_types() const override { return types_; }
  // The served types with the parameters `declarations` gives them (none for the others).
  std::vector<tasks::TaskDeclaration> served_tasks() const override {
    std::vector<tasks::TaskDeclaration> served;
    for (const auto& type : types_) {
      const auto* declared = tasks::find_declaration(declarations, type);
      served.push_back(declared ? *declared : tasks::TaskDeclaration{type, {}});
    }
    return served;
  }
  std::vector<tasks::TaskDeclaration> declarations;

  void script(const std::string& type, std::vector<Behaviour> runs) {
    for (auto& run : runs) scripts_[type].push_back(std::move(run));
  }
  void add_type(const std::string& type) { types_.push_back(type); }
  void remove_type(const std::string& type) { types_.erase(std::remove(types_.begin(), types_.end(), type), types_.end()); }
  void set_robot(double x, double y) {
    pose_.x = x;
    pose_.y = y;
  }

  void update(double now) {
    auto inbox = std::move(inbox_);
    inbox_.clear();
    for (const auto& request : inbox) handle(request, now);
    for (auto& [type, task] : active_) {
      if (!task.running) continue;
      const auto& b = task.behaviour;
      if (b.kind == Behaviour::Kind::freeze) continue;
      if (b.kind == Behaviour::Kind::run_until_stopped) continue;
      if (now >= task.started + b.duration) {
        task.running = false;
        if (b.kind == Behaviour::Kind::succeed) {
          apply_effects(task.info);
          publish(task, tasks::Status::SUCCESS, tasks::State::READY, "", b.results, now);
        } else {
          publish(task, tasks::Status::ERROR, tasks::State::READY, b.reason, b.results, now);
        }
      }
    }
  }

  [[nodiscard]] std::vector<tasks::StartTask> starts() const {
    std::vector<tasks::StartTask> out;
    for (const auto& r : requests) {
      if (const auto* s = std::get_if<tasks::StartTask>(&r)) out.push_back(*s);
    }
    return out;
  }
  [[nodiscard]] std::vector<std::string> started_types() const {
    std::vector<std::string> out;
    for (const auto& s : starts()) out.push_back(s.info.type);
    return out;
  }
  template <class T>
  [[nodiscard]] int count() const {
    return static_cast<int>(std::count_if(requests.begin(), requests.end(), [](auto& r) { return std::holds_alternative<T>(r); }));
  }
  // True when no task is running any more (the robot is in a clean state).
  [[nodiscard]] bool idle() const {
    return std::none_of(active_.begin(), active_.end(), [](auto& entry) { return entry.second.running; });
  }

  std::vector<tasks::TaskRequest> requests;
  bool answers_everyone = true;  // CheckTaskStatus with an empty type answered by every type
  std::string holding;
  tasks::Pose pose_;

 private:
  struct Active {
    tasks::TaskInfo info;
    std::uint64_t request_id = 0;
    Behaviour behaviour;
    double started = 0.0;
    bool running = false;
  };

  Behaviour next_behaviour(const std::string& type) {
    auto& queue = scripts_[type];
    if (queue.empty()) return succeed();
    auto b = queue.front();
    queue.pop_front();
    return b;
  }

  void handle(const tasks::TaskRequest& request, double now) {
    if (const auto* start = std::get_if<tasks::StartTask>(&request)) {
      auto& task = active_[start->info.type];
      task.info = start->info;
      task.request_id = start->request_id;
      task.behaviour = next_behaviour(start->info.type);
      task.started = now;
      task.running = true;
      if (task.behaviour.kind != Behaviour::Kind::freeze) {
        publish(task, tasks::Status::RUNNING, tasks::State::PERFORMING_TASK, "", {}, now);
      }
    } else if (const auto* restart = std::get_if<tasks::RestartTask>(&request)) {
      auto& task = active_[restart->type];
      if (restart->request_id != 0) task.request_id = restart->request_id;
      task.behaviour = next_behaviour(restart->type);
      task.started = now;
      task.running = true;
      if (task.behaviour.kind != Behaviour::Kind::freeze) {
        publish(task, tasks::Status::RUNNING, tasks::State::PERFORMING_TASK, "", {}, now);
      }
    } else if (const auto* stop = std::get_if<tasks::StopTask>(&request)) {
      auto found = active_.find(stop->type);
      if (found == active_.end()) return;
      auto& task = found->second;
      // A frozen skill is stuck for good: it never answers, not even a stop.
      if (task.running && task.behaviour.kind == Behaviour::Kind::freeze) return;
      bool was_running = task.running;
      task.running = false;
      publish(task, tasks::Status::ERROR, tasks::State::READY, was_running ? "stopped" : "", {}, now);
    } else if (const auto* check = std::get_if<tasks::CheckTaskStatus>(&request)) {
      if (check->type.empty() && answers_everyone) {
        for (const auto& type : types_) {
          if (active_.count(type) == 0) {
            Active idle;
            idle.info.type = type;
            publish(idle, tasks::Status::NOT_STARTED, tasks::State::READY, "", {}, now);
          }
        }
      }
      for (auto& [type, task] : active_) {
        if (!check->type.empty() && type != check->type) continue;
        if (task.running && task.behaviour.kind == Behaviour::Kind::freeze) continue;
        if (task.running) publish(task, tasks::Status::RUNNING, tasks::State::PERFORMING_TASK, "", {}, now);
      }
    }
  }

  void apply_effects(const tasks::TaskInfo& info) {
    if (info.type == "navigate" || info.type == "guide" || info.type == "follow") {
      if (const auto* place = map_.find_place(info.location)) set_robot(place->x, place->y);
    } else if (info.type == "grab") {
      holding = info.object.empty() ? info.category : info.object;
    } else if (info.type == "place" || info.type == "deliver") {
      holding.clear();
    }
  }

  void publish(const Active& task, tasks::Status status, tasks::State state, const std::string& reason,
               std::vector<Parameter> results, double now) {
    TaskStatus message;
    message.request_id = task.request_id;
    message.type = task.info.type;
    message.status = status;
    message.state = state;
    message.reason = reason.empty() ? tasks::Reason::none : tasks::parse_reason(reason).value_or(tasks::Reason::internal_error);
    message.info = reason.empty() ? "" : task.info.type + " failed: " + reason;
    message.results = std::move(results);
    message.robot_pose = pose_;
    message.holding = holding;
    message.stamp = now;
    outbox_.push_back(std::move(message));
  }

  const FakeMap& map_;
  std::vector<tasks::TaskType> types_;
  std::deque<tasks::TaskRequest> inbox_;
  std::vector<TaskStatus> outbox_;
  std::map<std::string, std::deque<Behaviour>> scripts_;
  std::map<std::string, Active> active_;
};

// Steps skills and planner on 0.1 s ticks until the planner is finished or the limit passes.
inline double run(FakeSkills& skills, TaskPlanner& planner, double from = 0.0, double limit = 3000.0) {
  double now = from;
  while (!planner.finished() && now < limit) {
    now += 0.1;
    skills.update(now);
    planner.step(now);
  }
  return now;
}

}  // namespace errand::planner::testing
