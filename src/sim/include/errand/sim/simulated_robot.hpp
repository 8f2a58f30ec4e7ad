#pragma once
// errand's simulated robot, the default robot behind `errand run` and `errand eval run`: a
// skill server with a sim task for every task type of the command-frames spec, acting on its
// own copy of the world (the ground truth, which may differ from the planner's map), on the
// simulated clock, with seeded faults. A referee reads (and before a run may change) the ground
// truth, what the robot holds and what it said.
//
//   SimulatedRobot robot(loaded.world, options);
//   InProcessTransport transport;
//   robot.connect(transport);
//   Runner runner;  runner.add([&](double now) { robot.update(now); });  runner.add(planner step)

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "errand/sim/body.hpp"
#include "errand/sim/config.hpp"
#include "errand/tasks/config.hpp"
#include "errand/tasks/registry.hpp"
#include "errand/tasks/skill_server.hpp"
#include "errand/transport/transport.hpp"
#include "errand/world/world.hpp"

namespace errand::sim {

struct SimOptions {
  std::uint64_t seed = 1;
  SimConfig config{};        // data/config/sim.yaml
  FaultConfig faults{};      // none by default; load_faults("default") for transient faults
  tasks::TaskConfig tasks{}; // per-type timeouts, data/config/tasks.yaml
  std::optional<double> robot_speed{};         // overrides config.robot_speed
  std::optional<world::Pose2D> start_pose{};   // default: a free spot in the first room
  // Puts the operator ("me": the person who gives the commands) into the ground truth as the
  // person "operator", a metre in front of the start pose, unless the world has one already.
  bool add_operator = true;
};

// One run of a skill as the robot itself recorded it, for referees: what it was asked, where
// the robot stood when it began and ended, how it ended and what it reported, and where every
// person stood at the end. The planner's own verdict is not in it.
struct SkillRecord {
  std::uint64_t request_id = 0;
  tasks::TaskInfo info;
  double started = 0.0;
  double ended = -1.0;  // -1 while running (or never ended: stopped without a status)
  world::Pose2D start_pose;
  world::Pose2D end_pose;
  bool succeeded = false;
  std::string reason;  // when it failed
  std::vector<tasks::Parameter> results;
  std::vector<std::pair<std::string, world::Pose2D>> people;  // id, pose at the end
  [[nodiscard]] const std::string* result(std::string_view key) const;
};

// sim.yaml and tasks.yaml from data_dir(), faults by name ("none", "default") or path.
[[nodiscard]] SimOptions default_sim_options(std::string_view faults = "none");

// The task types the simulated robot serves, in registration order.
void register_sim_tasks(tasks::TaskRegistry& registry, RobotBody& body);

// Prints every sentence the robot says, "[12.3 s] robot: hello", to `out`.
[[nodiscard]] std::function<void(const SpeechLine&)> print_speech_to(std::ostream& out);

class SimulatedRobot {
 public:
  // The world is copied: it becomes the ground truth.
  explicit SimulatedRobot(world::World world, SimOptions options = {});
  // The same, with the knowledge base categories are matched against (the world's own when null).
  SimulatedRobot(world::World world, std::shared_ptr<const knowledge::KnowledgeBase> knowledge, SimOptions options = {});
  ~SimulatedRobot();
  SimulatedRobot(const SimulatedRobot&) = delete;
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  // Takes a skill endpoint of the transport and announces the served types. Call once.
  void connect(transport::Transport& transport);
  // Handles the requests received, moves the robot and the people, advances every task to
  // `now` (simulated seconds) and publishes the statuses.
  void update(double now);

  [[nodiscard]] std::vector<tasks::TaskType> served_types() const { return server_->served_types(); }
  [[nodiscard]] std::vector<tasks::TaskDeclaration> served_tasks() const { return server_->served_tasks(); }
  [[nodiscard]] tasks::SkillServer& server() { return *server_; }

  // --- For referees and tests -----------------------------------------------------------
  // The sim's World, mutable for a referee's set-up before a run (move objects, close doors).
  [[nodiscard]] world::World& ground_truth() { return *world_; }
  [[nodiscard]] const world::World& ground_truth() const { return *world_; }
  [[nodiscard]] const std::string& held_object() const { return body_->held_object(); }
  // "robot", a person's id ("operator" for the operator), or empty.
  [[nodiscard]] std::string holder_of(std::string_view object_id) const { return body_->holder_of(object_id); }
  [[nodiscard]] const std::vector<SpeechLine>& speech_log() const { return body_->speech_log(); }
  // Every skill run, in the order they ended (runs still going at the end come last).
  [[nodiscard]] std::vector<SkillRecord> skill_log() const;
  [[nodiscard]] const std::vector<FaultEvent>& fault_log() const { return body_->fault_log(); }
  [[nodiscard]] world::Pose2D robot_pose() const { return body_->pose(); }
  void set_robot_pose(const world::Pose2D& pose) { body_->set_pose(pose); }
  [[nodiscard]] bool base_moving() const { return body_->driving(); }
  [[nodiscard]] ArmState arm() const { return body_->arm(); }
  // What hear (and answer) take next, before the config's hear_script.
  void script_answers(const std::vector<std::string>& answers) { body_->script_answers(answers); }
  // Where speech goes besides the log (the terminal, later espeak-ng).
  void set_speech_output(std::function<void(const SpeechLine&)> output) { body_->set_speech_output(std::move(output)); }
  void set_faults(FaultConfig faults) { body_->set_faults(std::move(faults)); }
  [[nodiscard]] RobotBody& body() { return *body_; }
  [[nodiscard]] double now() const { return body_->now(); }

 private:
  void add_operator();
  void record_request(const tasks::TaskRequest& request);
  void record_status(const tasks::TaskStatus& status);

  std::unique_ptr<world::World> world_;
  std::unique_ptr<RobotBody> body_;
  tasks::TaskRegistry registry_;
  std::unique_ptr<tasks::SkillServer> server_;
  std::unique_ptr<transport::SkillEndpoint> endpoint_;
  std::vector<SkillRecord> finished_runs_;
  std::vector<SkillRecord> open_runs_;
};

}  // namespace errand::sim
