#include "errand/sim/simulated_robot.hpp"

#include <cmath>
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
    for (const auto& request : endpoint_->receive()) server_->handle(request, body_->now());
  }
  body_->advance(now);
  server_->update(now);
  if (endpoint_) {
    for (const auto& status : server_->take_statuses()) endpoint_->publish(status);
  }
}

}  // namespace errand::sim
