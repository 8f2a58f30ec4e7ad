// `errand planner`, `errand skill-server` and `errand command`: errand as separate processes
// talking over DDS (Cyclone DDS, ROS 2's middleware), one namespace per robot (docs/ros2.md,
// docs/skill-server.md).
//
//   errand skill-server --transport dds --ns robot1 --sim --world data/worlds/incheon2026
//   errand planner --transport dds --ns robot1 --world data/worlds/incheon2026
//   errand command --transport dds --ns robot1 "go to the kitchen"
//
// The domain is --domain, else ROS_DOMAIN_ID, else 0; Cyclone reads CYCLONEDDS_URI itself.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "command_registry.hpp"
#include "errand/common/text.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/task_planner.hpp"
#include "errand/planner/world_map_view.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/tasks/clock.hpp"
#include "errand/transport/dds/command_channel.hpp"
#include "errand/transport/dds/dds_transport.hpp"
#include "errand/transport/dds/entities.hpp"
#include "errand/world/world_folder.hpp"
#include "speech_options.hpp"

namespace {

// SIGINT/SIGTERM end a process's loop, so it leaves the domain cleanly (its peers see it go at
// once instead of when its lease runs out).
std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) { stop_requested = true; }
void install_stop_handlers() {
  stop_requested = false;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

struct DdsCommandOptions {
  std::string transport = "dds";
  int domain = -1;  // -1: ROS_DOMAIN_ID, else 0
  std::string ros_namespace;
  std::string world;
  double speed = 1.0;
};

void add_dds_options(CLI::App* command, DdsCommandOptions& options) {
  command->add_option("--transport", options.transport, "How the processes talk: dds (the only one across processes)")
      ->check(CLI::IsMember({"dds"}));
  command->add_option("--domain", options.domain, "DDS domain id (default: ROS_DOMAIN_ID, else 0)")
      ->check(CLI::Range(0, 232));
  command->add_option("--ns", options.ros_namespace, "The robot's namespace: topics are /<ns>/command, ...")
      ->required();
}

namespace dds = errand::transport::dds;

dds::DdsOptions transport_options(const DdsCommandOptions& options, const std::string& role) {
  dds::DdsOptions result;
  if (options.domain >= 0) result.domain = static_cast<std::uint32_t>(options.domain);
  result.ros_namespace = options.ros_namespace;
  char host[128] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  result.name = std::string(host) + "/" + std::to_string(getpid()) + "/" + role;
  return result;
}

void sleep_seconds(double seconds) {
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

// ---- errand command ---------------------------------------------------------------------------

struct CommandOptions {
  DdsCommandOptions dds;
  std::string text;
  double wait = 10.0;      // seconds to find a planner
  double timeout = 900.0;  // seconds for the whole command
  bool json = false;
};

void print_event(const dds::CommandEvent& event, bool json) {
  if (json) {
    std::printf("%s\n", dds::encode_event(event).c_str());
  } else if (!event.message.empty()) {
    std::printf("%s\n", event.message.c_str());
  }
  std::fflush(stdout);
}

int run_command(const CommandOptions& options) {
  install_stop_handlers();
  dds::DdsTransport transport(transport_options(options.dds, "command"));
  dds::CommandClient client(transport);
  const auto& ns = options.dds.ros_namespace;
  auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  while (!client.planner_present()) {
    if (elapsed() > options.wait || stop_requested) {
      spdlog::error("errand command: no errand planner answers on namespace '{}' (domain {}) after {:.0f} s",
                    ns, transport.domain(), options.wait);
      return 1;
    }
    sleep_seconds(0.01);
  }
  dds::CommandRequest request{dds::new_command_id(), options.text};
  bool accepted = false;
  double last_sent = -1.0;
  while (true) {
    // Until the planner confirms, the command is sent again: discovery may not have completed in
    // both directions yet. The planner takes each id once.
    if (!accepted && elapsed() - last_sent >= 0.5) {
      client.send(request);
      last_sent = elapsed();
    }
    for (const auto& event : client.take_events()) {
      if (event.id != request.id) continue;
      if (event.event == "accepted") {
        if (accepted) continue;
        accepted = true;
      }
      print_event(event, options.json);
      if (event.final()) return event.event == "done" && event.success ? 0 : 1;
    }
    if (client.planner_lost()) {
      spdlog::error(
          "errand command: the planner on '{}' went away (it stopped or froze) before the command was "
          "carried out; it was not finished",
          ns);
      return 1;
    }
    if (elapsed() > options.timeout) {
      spdlog::warn("errand command: no outcome within {:.0f} s; the command may still be running on '{}'",
                   options.timeout, ns);
      return 1;
    }
    if (stop_requested) {
      spdlog::warn("errand command: interrupted; the planner on '{}' goes on with the command", ns);
      return 1;
    }
    sleep_seconds(0.005);
  }
}

using errand::tasks::TaskRequest;
using errand::tasks::TaskStatus;
using errand::tasks::TaskType;

// ---- errand skill-server ----------------------------------------------------------------------

// Offers only some of a skill server's types: the others are neither announced nor answered,
// so another process on the same namespace can serve them.
class TypeFilter final : public errand::transport::Transport {
 public:
  TypeFilter(errand::transport::Transport& inner, std::set<TaskType> allowed)
      : inner_(inner), allowed_(std::move(allowed)) {}

  std::unique_ptr<errand::transport::PlannerEndpoint> planner_endpoint() override { return inner_.planner_endpoint(); }
  std::unique_ptr<errand::transport::SkillEndpoint> skill_endpoint() override {
    return std::make_unique<Endpoint>(inner_.skill_endpoint(), allowed_);
  }

 private:
  class Endpoint final : public errand::transport::SkillEndpoint {
   public:
    Endpoint(std::unique_ptr<errand::transport::SkillEndpoint> inner, const std::set<TaskType>& allowed)
        : inner_(std::move(inner)), allowed_(allowed) {}
    std::vector<TaskRequest> receive() override {
      std::vector<TaskRequest> requests;
      for (auto& request : inner_->receive()) {
        const auto& type = errand::tasks::request_type(request);
        if (type.empty() || allowed_.count(type) != 0) requests.push_back(std::move(request));
      }
      return requests;
    }
    void publish(const TaskStatus& status) override {
      if (allowed_.count(status.type) != 0) inner_->publish(status);
    }
    using errand::transport::SkillEndpoint::announce;
    void announce(const std::vector<errand::tasks::TaskDeclaration>& tasks) override {
      std::vector<errand::tasks::TaskDeclaration> offered;
      for (const auto& task : tasks) {
        if (allowed_.count(task.type) != 0) offered.push_back(task);
      }
      inner_->announce(offered);
    }

   private:
    std::unique_ptr<errand::transport::SkillEndpoint> inner_;
    const std::set<TaskType>& allowed_;
  };

  errand::transport::Transport& inner_;
  std::set<TaskType> allowed_;
};

struct SkillServerOptions {
  DdsCommandOptions dds;
  bool sim = false;
  std::vector<std::string> tasks;
  std::string faults = "none";
  std::uint64_t seed = 1;
  errand::app::SpeechOptions speech;
};

std::string join(const std::vector<TaskType>& types) {
  std::string text;
  for (const auto& type : types) text += (text.empty() ? "" : ", ") + type;
  return text;
}

int run_skill_server(const SkillServerOptions& options) {
  if (!options.sim) {
    spdlog::error(
        "errand skill-server: only the simulated robot is built in (--sim); a robot's own skills run in its "
        "own skill server (docs/skill-server.md)");
    return 2;
  }
  auto world_dir = options.dds.world.empty() ? errand::language::default_world_dir() : std::filesystem::path(options.dds.world);
  auto loaded = errand::world::load_world(world_dir);
  auto sim_options = errand::sim::default_sim_options(options.faults);
  sim_options.seed = options.seed;
  errand::sim::SimulatedRobot robot(loaded.world, sim_options);
  auto all_types = robot.served_types();
  std::set<TaskType> allowed(all_types.begin(), all_types.end());
  if (!options.tasks.empty()) {
    allowed.clear();
    for (const auto& type : options.tasks) {
      if (std::find(all_types.begin(), all_types.end(), type) == all_types.end()) {
        spdlog::error("errand skill-server: --tasks: the simulated robot has no task '{}'; it has: {}", type,
                      join(all_types));
        return 2;
      }
      allowed.insert(type);
    }
  }
  install_stop_handlers();
  dds::DdsTransport transport(transport_options(options.dds, "skill-server"));
  TypeFilter filtered(transport, allowed);
  // The robot's lines are printed, and spoken too with --speak / --speak-to.
  auto speaker = errand::app::make_speaker(options.speech);
  robot.set_speech_output([print = errand::sim::print_speech_to(std::cout), &speaker](const errand::sim::SpeechLine& line) {
    print(line);
    std::cout.flush();
    errand::app::speak_line(speaker, line.text);
  });
  robot.connect(filtered);
  std::printf("errand skill-server: serving %s on '%s' (domain %u)\n",
              join(std::vector<TaskType>(allowed.begin(), allowed.end())).c_str(),
              options.dds.ros_namespace.c_str(), transport.domain());
  std::fflush(stdout);
  errand::tasks::RealTimeClock clock(options.dds.speed);
  const double tick = 0.1;  // simulated seconds per update, as errand run steps
  while (!stop_requested) {
    robot.update(clock.now());
    std::cout.flush();
    sleep_seconds(std::max(0.002, tick / clock.speed()));
  }
  return 0;
}

// ---- errand planner ---------------------------------------------------------------------------

struct PlannerOptions {
  DdsCommandOptions dds;
  std::string language;
  std::string operator_place;
};

class PlannerProcess {
 public:
  PlannerProcess(const PlannerOptions& options, errand::world::LoadedWorld& loaded,
                 const errand::language::Parser& parser)
      : options_(options),
        transport_(transport_options(options.dds, "planner")),
        endpoint_(transport_.dds_planner_endpoint()),
        commands_(transport_),
        world_(loaded.world),
        map_(loaded.world, loaded.knowledge),
        planner_(*endpoint_, map_, errand::planner::default_planner_config()),
        parser_(parser),
        clock_(options.dds.speed) {
    // Only this planner's own requests matter to it; a task a previous planner left running is
    // stopped and said so.
    endpoint_->deliver_foreign_statuses(false);
    endpoint_->on_stray_task([this](const TaskStatus& stray) { abandon(stray); });
    planner_.set_event_sink([this](const errand::planner::PlannerEvent& event) { on_planner_event(event); });
  }

  int run() {
    std::printf("errand planner: listening on /%s/command (domain %u)\n", options_.dds.ros_namespace.c_str(),
                transport_.domain());
    std::fflush(stdout);
    while (!stop_requested) {
      double now = clock_.now();
      look_for_new_servers();
      take_commands();
      if (!current_) start_next(now);
      if (current_) {
        planner_.step(now);
        if (planner_.finished()) finish_current();
      } else {
        // Idle: late statuses, strays of a previous planner, and where the robot is.
        for (const auto& status : endpoint_->receive()) observe_robot(status);
      }
      sleep_seconds(0.005);
    }
    if (current_) stop_current();
    return 0;
  }

 private:
  void publish(const std::string& event, bool success, const std::string& message) {
    if (!current_) return;
    dds::CommandEvent out{current_->id, current_->text, event, success, message};
    if (out.final()) remember_final(out);
    commands_.publish(out);
  }

  void remember_final(const dds::CommandEvent& event) {
    finals_[event.id] = event;
    final_order_.push_back(event.id);
    if (final_order_.size() > 256) {  // enough to answer a client that sent again
      finals_.erase(final_order_.front());
      final_order_.pop_front();
    }
  }

  void look_for_new_servers() {
    auto servers = endpoint_->servers();
    std::size_t alive = 0;
    for (const auto& server : servers) alive += server.alive && server.ready ? 1 : 0;
    if (alive > alive_servers_) {
      // Every task answers: a task still running for a request of a previous planner shows up.
      endpoint_->send(errand::tasks::CheckTaskStatus{});
    }
    alive_servers_ = alive;
  }

  // The room the robot reports standing in, for the next command's "me" and starting point.
  void observe_robot(const TaskStatus& status) {
    if (status.stamp <= 0.0 && status.robot_pose == errand::tasks::Pose{}) return;
    if (auto room = map_.room_at(status.robot_pose.x, status.robot_pose.y)) robot_room_ = *room;
  }

  void abandon(const TaskStatus& stray) {
    if (!abandoned_.insert(stray.request_id).second) return;
    endpoint_->stop_stray(stray);
    std::string message = "stopped the " + stray.type + " task that a previous planner on '" +
                          options_.dds.ros_namespace + "' left running (request " + std::to_string(stray.request_id) +
                          "); its command was abandoned";
    std::printf("errand planner: %s\n", message.c_str());
    std::fflush(stdout);
    commands_.publish({"", "", "abandoned", false, message});
  }

  bool known(const std::string& id) const {
    if (current_ && current_->id == id) return true;
    return std::any_of(queue_.begin(), queue_.end(), [&](const auto& queued) { return queued.id == id; });
  }

  void take_commands() {
    for (auto& command : commands_.take_commands()) {
      if (auto final_event = finals_.find(command.id); final_event != finals_.end()) {
        commands_.publish(final_event->second);  // a client sent again: the outcome once more
        continue;
      }
      if (known(command.id)) {
        commands_.publish({command.id, command.text, "accepted", false, ""});
        continue;
      }
      std::string message = current_ ? "queued behind " + std::to_string(queue_.size() + 1) + " command(s)" : "";
      commands_.publish({command.id, command.text, "accepted", false, message});
      std::printf("errand planner: command %s: %s\n", command.id.c_str(), command.text.c_str());
      std::fflush(stdout);
      queue_.push_back(std::move(command));
    }
  }

  void start_next(double now) {
    if (queue_.empty()) return;
    // A skill server that just started may not be discovered yet: a command waits for one a
    // few seconds before it is turned down.
    if (endpoint_->served_types().empty()) {
      if (!waiting_for_servers_) waiting_for_servers_ = std::chrono::steady_clock::now();
      if (std::chrono::steady_clock::now() - *waiting_for_servers_ < std::chrono::seconds(5)) return;
    }
    waiting_for_servers_.reset();
    current_ = queue_.front();
    queue_.pop_front();
    // One line a command: several lines are several commands given at once, carried out as one
    // interleaved schedule (as in the GPSR test).
    std::vector<std::vector<errand::language::Frame>> commands;
    for (const auto& text : command_lines(current_->text)) {
      auto parsed = parser_.parse(text);
      if (!parsed.ok) {
        std::string message = "I did not understand \"" + text + "\": " + parsed.error;
        if (!parsed.question.empty()) message += " " + parsed.question;
        std::printf("errand planner: %s\n", message.c_str());
        publish("rejected", false, message);
        current_.reset();
        return;
      }
      commands.push_back(std::move(parsed.steps));
    }
    errand::planner::PlanContext context;
    context.robot = planner_.belief();
    if (context.robot.room.empty()) context.robot.room = robot_room_;
    // As in `errand run`: the operator gives the command where the robot is, unless told.
    context.operator_place = options_.operator_place.empty() ? context.robot.room : options_.operator_place;
    context.served_types = endpoint_->served_types();
    if (context.served_types.empty()) {
      std::string message = "no skill server serves anything on '" + options_.dds.ros_namespace +
                            "': start one (errand skill-server) and say it again";
      std::printf("errand planner: %s\n", message.c_str());
      publish("rejected", false, message);
      current_.reset();
      return;
    }
    std::vector<errand::language::Frame> frames;
    if (commands.size() == 1) {
      frames = std::move(commands.front());
    } else {
      errand::planner::InterleaveOptions interleaving;
      // "me" is the operator where they wait; without a position, rooms' ranks price the travel.
      std::optional<errand::world::Point2> operator_at;
      if (auto found = world_.find(context.operator_place)) operator_at = world_.position_of(found->id);
      if (operator_at) interleaving.distance = errand::planner::straight_line_distances(world_, *operator_at);
      auto operator_place = map_.place(context.operator_place);
      const std::string operator_room = operator_place && !operator_place->room.empty() ? operator_place->room : context.robot.room;
      auto at_once = errand::planner::schedule_commands(commands, map_, operator_room, interleaving);
      std::string message = std::to_string(commands.size()) + " commands at once, " + at_once.schedule.why + ": " + at_once.order;
      std::printf("errand planner: %s\n", message.c_str());
      publish("progress", false, message);
      frames = std::move(at_once.frames);
      context.reports_at_end = std::move(at_once.reports_at_end);
    }
    planner_.start(frames, context, now);
  }

  // The commands of a request: its non-blank lines.
  static std::vector<std::string> command_lines(const std::string& text) {
    auto lines = errand::non_blank_lines(text);
    if (lines.empty()) lines.push_back(text);  // an empty command is refused by the parser
    return lines;
  }

  void on_planner_event(const errand::planner::PlannerEvent& event) {
    auto line = errand::planner::to_text_line(event);
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
    if (event.kind != errand::planner::EventKind::report) publish("progress", false, line);
  }

  void finish_current() {
    const auto& report = planner_.report();
    auto text = report.to_text();
    std::printf("%s\n", text.c_str());
    std::fflush(stdout);
    publish("done", report.carried_out, text);
    current_.reset();
  }

  // Asked to end mid-command: STOP the running task and report, bounded by the stop timeout.
  void stop_current() {
    double now = clock_.now();
    planner_.interrupt(errand::planner::Interrupt::stop, now);
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!planner_.finished() && std::chrono::steady_clock::now() < deadline) {
      planner_.step(clock_.now());
      sleep_seconds(0.005);
    }
    if (planner_.finished()) {
      finish_current();
    } else {
      publish("abandoned", false, "the planner was stopped before the command ended");
    }
  }

  const PlannerOptions& options_;
  dds::DdsTransport transport_;
  std::unique_ptr<dds::DdsPlannerEndpoint> endpoint_;
  dds::CommandServer commands_;
  const errand::world::World& world_;
  errand::planner::WorldMapView map_;
  errand::planner::TaskPlanner planner_;
  const errand::language::Parser& parser_;
  errand::tasks::RealTimeClock clock_;
  std::deque<dds::CommandRequest> queue_;
  std::optional<dds::CommandRequest> current_;
  std::map<std::string, dds::CommandEvent> finals_;
  std::deque<std::string> final_order_;
  std::set<std::uint64_t> abandoned_;
  std::size_t alive_servers_ = 0;
  std::string robot_room_;
  std::optional<std::chrono::steady_clock::time_point> waiting_for_servers_;
};

int run_planner(const PlannerOptions& options) {
  auto world_dir = options.dds.world.empty() ? errand::language::default_world_dir() : std::filesystem::path(options.dds.world);
  auto loaded = errand::world::load_world(world_dir);
  auto language = options.language.empty() ? errand::language::default_language_file() : std::filesystem::path(options.language);
  errand::language::Parser parser(errand::language::vocabulary_for_world(world_dir),
                                  errand::language::load_language_file(language));
  install_stop_handlers();
  PlannerProcess process(options, loaded, parser);
  return process.run();
}

// Runs a process body, turning DDS and namespace errors into a clear message and exit code 2.
template <typename Body>
void guarded(int& exit_code, const char* command, Body body) {
  try {
    exit_code = body();
  } catch (const dds::DdsError& error) {
    spdlog::error("errand {}: DDS: {} (check CYCLONEDDS_URI and --domain)", command, error.what());
    exit_code = 2;
  } catch (const std::invalid_argument& error) {
    spdlog::error("errand {}: {}", command, error.what());
    exit_code = 2;
  }
}

void setup(CLI::App& root, int& exit_code) {
  static DdsCommandOptions planner_dds;
  static std::string planner_language;
  static std::string operator_place;
  auto* planner = root.add_subcommand("planner", "Host the planner and the world over DDS: take commands on /<ns>/command");
  add_dds_options(planner, planner_dds);
  planner->add_option("--world", planner_dds.world, "World folder (default: data/worlds/incheon2026)");
  planner->add_option("--language", planner_language, "Language file (default: data/language/en.yaml)");
  planner->add_option("--operator", operator_place, "Where the operator (\"me\") waits: a room or location");
  planner->add_option("--speed", planner_dds.speed, "The planner's clock runs F times real time (default 1)")
      ->check(CLI::PositiveNumber);
  planner->callback([&exit_code] {
    guarded(exit_code, "planner", [] {
      return run_planner({planner_dds, planner_language, operator_place});
    });
  });

  static DdsCommandOptions skill_dds;
  static bool sim = false;
  static std::vector<std::string> task_types;
  static std::string faults = "none";
  static std::uint64_t seed = 1;
  static errand::app::SpeechOptions skill_speech;
  auto* skills = root.add_subcommand("skill-server", "Host a robot's skills over DDS (the simulated robot with --sim)");
  add_dds_options(skills, skill_dds);
  skills->add_flag("--sim", sim, "Serve the simulated robot's skills");
  skills->add_option("--world", skill_dds.world, "World folder: the simulated robot's ground truth");
  skills->add_option("--speed", skill_dds.speed, "Simulated time runs F times real time (default 1)")
      ->check(CLI::PositiveNumber);
  skills->add_option("--tasks", task_types, "Serve only these task types (comma separated)")->delimiter(',');
  skills->add_option("--faults", faults, "Simulated faults: none, default, or a faults YAML file");
  skills->add_option("--seed", seed, "Seed of the simulated robot");
  errand::app::add_speech_options(skills, skill_speech);
  skills->callback([&exit_code] {
    guarded(exit_code, "skill-server", [] {
      return run_skill_server({skill_dds, sim, task_types, faults, seed, skill_speech});
    });
  });

  static DdsCommandOptions command_dds;
  static std::vector<std::string> texts;
  static double wait = 10.0;
  static double timeout = 900.0;
  static bool json = false;
  auto* command = root.add_subcommand("command", "Send a command to a robot's planner over DDS and follow it to the end");
  add_dds_options(command, command_dds);
  command->add_option("text", texts,
                      "What the robot should do; several commands are given at once and interleaved (as in the GPSR test)")
      ->required();
  command->add_option("--wait", wait, "Seconds to wait for a planner (default 10)")->check(CLI::PositiveNumber);
  command->add_option("--timeout", timeout, "Seconds to wait for the outcome (default 900)")->check(CLI::PositiveNumber);
  command->add_flag("--json", json, "Print the command's events as JSON lines");
  command->callback([&exit_code] {
    guarded(exit_code, "command", [] {
      // One line a command: the planner reads several lines as several commands at once.
      std::string text;
      for (const auto& one : texts) text += (text.empty() ? "" : "\n") + one;
      return run_command({command_dds, text, wait, timeout, json});
    });
  });
}

}  // namespace

ERRAND_COMMAND(dds_processes, setup);
