#include "errand/sim/simulated_robot.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>

#include "errand/common/data_dir.hpp"

namespace errand::sim {
namespace {

// Where the robot starts when nobody says: a free spot in the first room of the world.
world::Pose2D default_start(RobotBody& body) {
  const auto& rooms = body.world().semantic().rooms;
  if (rooms.empty()) return {};
  tasks::TaskInfo info;
  info.location = rooms.front().id;
  auto goal = body.resolve_goal(info);
  world::Point2 point = goal ? goal->point : world::interior_point(rooms.front().outline);
  return {point.x, point.y, 0.0};
}

world::World with_knowledge(world::World world, std::shared_ptr<const knowledge::KnowledgeBase> knowledge) {
  if (knowledge) world.set_knowledge(std::move(knowledge));
  return world;
}

}  // namespace

SimOptions default_sim_options(std::string_view faults) {
  SimOptions options;
  options.config = load_default_sim_config();
  options.faults = load_faults(faults);
  options.tasks = tasks::load_default_task_config();
  return options;
}

std::function<void(const SpeechLine&)> print_speech_to(std::ostream& out) {
  return [&out](const SpeechLine& line) {
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "[%7.1f s]", line.time);
    out << stamp << " robot: " << line.text << '\n';
  };
}

SimulatedRobot::SimulatedRobot(world::World world, SimOptions options)
    : world_(std::make_unique<world::World>(std::move(world))) {
  if (options.robot_speed && *options.robot_speed > 0.0) options.config.robot_speed = *options.robot_speed;
  body_ = std::make_unique<RobotBody>(*world_, options.config, options.faults, options.seed);
  body_->set_pose(options.start_pose ? *options.start_pose : default_start(*body_));
  if (options.add_operator && !world_->person("operator")) add_operator();
  body_->close_doors_by_faults();
  register_sim_tasks(registry_, *body_);
  server_ = std::make_unique<tasks::SkillServer>(registry_, options.tasks);
  server_->set_status_decorator([body = body_.get()](tasks::TaskStatus& status) { body->decorate(status); });
}

SimulatedRobot::SimulatedRobot(world::World world, std::shared_ptr<const knowledge::KnowledgeBase> knowledge,
                               SimOptions options)
    : SimulatedRobot(with_knowledge(std::move(world), std::move(knowledge)), std::move(options)) {}

SimulatedRobot::~SimulatedRobot() = default;

void SimulatedRobot::add_operator() {
  const world::Pose2D start = body_->pose();
  world::Point2 ahead{start.x + std::cos(start.yaw), start.y + std::sin(start.yaw)};
  const world::Room* room = world_->room_at(start.position());
  auto spot = body_->free_point_near(ahead, 2.0, room ? room->id : "").value_or(start.position());
  world::Person me;
  me.id = "operator";
  me.name = "operator";
  me.pose = "standing";
  me.position = {spot.x, spot.y, start.yaw + 3.141592653589793};
  (void)world_->apply(world::UpdateRequest().add(std::move(me)));
}

void SimulatedRobot::connect(transport::Transport& transport) {
  endpoint_ = transport.skill_endpoint();
  endpoint_->announce(server_->served_tasks());
}

void SimulatedRobot::update(double now) {
  if (endpoint_) {
    for (const auto& request : endpoint_->receive()) {
      record_request(request);
      server_->handle(request, body_->now());
    }
  }
  body_->advance(now);
  server_->update(now);
  if (endpoint_) {
    for (const auto& status : server_->take_statuses()) {
      record_status(status);
      endpoint_->publish(status);
    }
  }
}

const std::string* SkillRecord::result(std::string_view key) const { return tasks::find_parameter(results, key); }

void SimulatedRobot::record_request(const tasks::TaskRequest& request) {
  auto open = [&](std::uint64_t id, tasks::TaskInfo info) {
    SkillRecord run;
    run.request_id = id;
    run.info = std::move(info);
    run.started = body_->now();
    run.start_pose = body_->pose();
    open_runs_.push_back(std::move(run));
  };
  if (const auto* start = std::get_if<tasks::StartTask>(&request)) {
    if (server_->serves(start->info.type)) open(start->request_id, start->info);
  } else if (const auto* restart = std::get_if<tasks::RestartTask>(&request)) {
    // The same parameters as the type's latest run, under the new id (or the old one).
    const SkillRecord* last = nullptr;
    for (const auto* runs : {&finished_runs_, &open_runs_}) {
      for (const auto& run : *runs) {
        if (run.info.type == restart->type && (last == nullptr || run.started >= last->started)) last = &run;
      }
    }
    if (last != nullptr) open(restart->request_id != 0 ? restart->request_id : last->request_id, last->info);
  }
}

void SimulatedRobot::record_status(const tasks::TaskStatus& status) {
  if (status.status != tasks::Status::SUCCESS && status.status != tasks::Status::ERROR) return;
  auto run = std::find_if(open_runs_.begin(), open_runs_.end(), [&](const SkillRecord& candidate) {
    return candidate.request_id == status.request_id && candidate.info.type == status.type;
  });
  if (run == open_runs_.end()) return;
  run->ended = body_->now();
  run->end_pose = body_->pose();
  run->succeeded = status.status == tasks::Status::SUCCESS;
  run->reason = std::string(tasks::to_string(status.reason));
  run->results = status.results;
  for (const auto& person : world_->semantic().people) run->people.emplace_back(person.id, person.position);
  finished_runs_.push_back(std::move(*run));
  open_runs_.erase(run);
}

std::vector<SkillRecord> SimulatedRobot::skill_log() const {
  std::vector<SkillRecord> log = finished_runs_;
  log.insert(log.end(), open_runs_.begin(), open_runs_.end());
  return log;
}

}  // namespace errand::sim
