// One GPSR test on the simulated robot (see gpsr_test.hpp).
#include "errand/gpsr/gpsr_test.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "errand/common/corpus.hpp"
#include "errand/common/error.hpp"
#include "errand/common/random.hpp"
#include "errand/common/text.hpp"
#include "errand/language/json.hpp"
#include "errand/frames/json.hpp"
#include "errand/planner/interleave.hpp"
#include "errand/planner/world_map_view.hpp"

namespace errand::gpsr {

using language::Frame;
using Json = nlohmann::ordered_json;

std::vector<GpsrCommand> load_gpsr_corpus(const std::filesystem::path& file) {
  CorpusShape shape{.fields = {{"id", FieldKind::string},
                               {"type", FieldKind::string},
                               {"text", FieldKind::text, true},
                               {"expected", FieldKind::array, true},
                               {"rephrasings", FieldKind::array}}};
  shape.check = [](const nlohmann::ordered_json& entry) {
    // A GPSR test is judged from the expected frames.
    std::vector<Frame> expected;
    try {
      expected = frames::frames_from_json(entry["expected"]);
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("bad \"expected\" frames: ") + e.what());
    }
    if (expected.empty()) throw std::invalid_argument("\"expected\" has no frames");
    for (const auto& text : entry.value("rephrasings", nlohmann::ordered_json::array()))
      if (!text.is_string()) throw std::invalid_argument("\"rephrasings\" must be a list of texts");
  };
  std::vector<GpsrCommand> commands;
  for (const auto& line : read_corpus(file, shape).lines) {
    GpsrCommand command;
    command.id = line.string("id", "line-" + std::to_string(line.number));
    command.type = line.string("type");
    command.text = line.string("text");
    command.expected = frames::frames_from_json(line.entry["expected"]);
    for (const auto& text : line.entry.value("rephrasings", nlohmann::ordered_json::array()))
      command.rephrasings.push_back(text.get<std::string>());
    commands.push_back(std::move(command));
  }
  if (commands.size() < 3)
    throw LoadError({file.string(), 0, 0}, "a GPSR test needs three commands; the corpus has " +
                                               std::to_string(commands.size()) + " usable line(s)");
  return commands;
}

Attempt TextFrontEnd::hear(const std::string& text, std::uint64_t /*seed*/) {
  Attempt attempt;
  attempt.parse = parser_.parse(text);
  attempt.ask_back = !attempt.parse.ok;
  return attempt;
}

std::vector<std::string> instruction_points(const world::World& map) {
  std::vector<std::string> points;
  for (const auto& room : map.semantic().rooms) points.push_back(room.name.empty() ? room.id : room.name);
  return points;
}

namespace {

std::size_t word_count(const std::string& text) { return split_words(text).size(); }

// A free spot for the robot near a point (the point itself when it is free).
std::optional<world::Pose2D> free_pose_near(const world::World& map, world::Point2 point, double radius) {
  for (double r = 0.0; r <= 4.0; r += 0.25) {
    int steps = r == 0.0 ? 1 : 16;
    for (int i = 0; i < steps; ++i) {
      double angle = 2.0 * std::numbers::pi * i / steps;
      world::Pose2D pose{point.x + r * std::cos(angle), point.y + r * std::sin(angle), 0.0};
      if (map.is_free(pose, radius)) return pose;
    }
  }
  return std::nullopt;
}

// The entrance: a door of the home (one side outside), else the first door; nullopt without doors.
std::optional<world::Point2> entrance(const world::World& map) {
  const auto& doors = map.semantic().doors;
  for (const auto& door : doors)
    if (normalize_name(door.name).find("entrance") != std::string::npos) return door.midpoint();
  for (const auto& door : doors)
    if (door.room_a.empty() || door.room_b.empty()) return door.midpoint();
  if (!doors.empty()) return doors.front().midpoint();
  return std::nullopt;
}

struct Place {
  std::string name;
  world::Pose2D pose;
};

Place instruction_place(const world::World& map, const std::string& wanted, std::uint64_t seed,
                        double radius) {
  auto points = instruction_points(map);
  if (points.empty()) throw std::invalid_argument("the world has no rooms for an instruction point");
  std::string name = wanted;
  if (name.empty()) {
    Random random(seed);
    name = points[random.below(points.size())];
  }
  auto found = map.find(name);
  if (!found)
    throw std::invalid_argument("unknown instruction point '" + name + "' (a room or location of the world)");
  auto position = map.position_of(found->id);
  if (!position)
    throw std::invalid_argument("the instruction point '" + name + "' has no position in the map");
  auto pose = free_pose_near(map, *position, radius);
  if (!pose)
    throw std::invalid_argument("no free spot for the robot near the instruction point '" + name + "'");
  return {map.name_of(found->id).empty() ? name : map.name_of(found->id), *pose};
}

// Frames as the spec's JSON, to compare what the robot understood with what was meant.
nlohmann::json frames_json(const std::vector<Frame>& frames) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& frame : frames) list.push_back(nlohmann::json::parse(language::to_json(frame).dump()));
  return list;
}

Frame go_to(const std::string& place) {
  Frame frame;
  frame.task = "navigate";
  frame.to = place;
  return frame;
}

}  // namespace

TestResult run_gpsr_test(const world::World& map, std::shared_ptr<const knowledge::KnowledgeBase> knowledge,
                         const std::vector<const GpsrCommand*>& commands, FrontEnd& front_end, Judge& judge,
                         const GpsrOptions& options, std::uint64_t seed) {
  TestResult test;
  test.delivery = options.delivery;
  const double radius = 0.3;

  // 0. The referee sets the arena up for all three commands before the test.
  std::vector<Frame> expected;
  std::vector<std::size_t> expected_offset;
  for (const auto* command : commands) {
    expected_offset.push_back(expected.size());
    expected.insert(expected.end(), command->expected.begin(), command->expected.end());
  }
  auto scenario = judge.set_up(expected, seed);
  scenario->command_starts = expected_offset;
  Place point;
  if (options.instruction_point.empty() && scenario->start_pose) {
    auto room = map.room_at(scenario->start_pose->position());
    point = {room != nullptr ? (room->name.empty() ? room->id : room->name) : std::string("start"),
             *scenario->start_pose};
  } else {
    point = instruction_place(map, options.instruction_point, seed, radius);
  }
  test.instruction_point = point.name;

  // 1. The door opens; the robot drives from the entrance to the instruction point.
  simulation::SimulationRequest entry;
  entry.map = &map;
  entry.knowledge = knowledge;
  entry.ground_truth = map;
  entry.sim = options.sim;
  entry.sim.seed = seed * 31 + 1;
  entry.sim.add_operator = false;
  if (auto door = entrance(map))
    if (auto pose = free_pose_near(map, *door, radius)) entry.sim.start_pose = *pose;
  entry.planner = options.planner;
  entry.time_limit = options.rules.time_limit;
  auto entered = simulation::run_in_simulation(std::move(entry), {go_to(point.name)});
  test.entry_time = options.door_seconds + entered.sim_time;

  // 2. It asks for its commands, hears each (asking for a rephrasing when it did not understand),
  // repeats what it understood and shows its plan.
  const double say = 1.0 / options.words_per_second;
  test.listening_time = say * 12;  // how it wants its commands
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const auto& command = *commands[i];
    CommandResult result;
    result.command = &command;
    result.outcome.custom_operator = options.custom_operator;
    result.outcome.bypassed_speech = front_end.bypasses_speech();
    std::vector<std::string> wordings{command.text};
    for (std::size_t r = 0;
         r < command.rephrasings.size() && r < static_cast<std::size_t>(options.rules.max_rephrasings); ++r)
      wordings.push_back(command.rephrasings[r]);
    for (std::size_t w = 0; w < wordings.size(); ++w) {
      auto attempt = front_end.hear(wordings[w], seed * 1000003 + i * 101 + w);
      test.listening_time += say * static_cast<double>(word_count(wordings[w]));
      bool confirmed = !attempt.confirm || language::json_matches(frames_json(command.expected),
                                                                  frames_json(attempt.parse.steps));
      if (attempt.confirm) test.listening_time += say * 6;  // "Did you say ...?" "Yes." / "No."
      if (!attempt.ask_back && attempt.parse.ok && confirmed) {
        result.text_acted_on = wordings[w];
        result.acted_on = attempt.parse.steps;
        result.outcome.rephrasings = static_cast<int>(w);
        break;
      }
      result.outcome.why_not_understood = !attempt.parse.ok  ? attempt.parse.error
                                          : attempt.ask_back ? "asked back"
                                                             : "the operator said no to what the robot heard";
      test.listening_time += say * 4;  // "Could you say it in other words?"
      if (w + 1 == wordings.size()) result.outcome.rephrasings = static_cast<int>(w);
    }
    if (!result.acted_on.empty()) {
      std::string why;
      auto meant = frames_json(command.expected);
      auto got = frames_json(result.acted_on);
      result.outcome.understood = language::json_matches(meant, got, &why);
      if (!result.outcome.understood)
        result.outcome.why_not_understood = "understood otherwise: " + why;
      else
        result.outcome.why_not_understood.clear();
      // The robot repeats the command and shows its plan.
      result.outcome.plan_shown = true;
      test.listening_time +=
          say * static_cast<double>(word_count(result.text_acted_on)) + options.plan_seconds;
    }
    test.commands.push_back(std::move(result));
  }

  // 3. The robot carries out what it understood and returns to the instruction point.
  std::vector<std::size_t> acting;  // indexes of commands with frames to run
  for (std::size_t i = 0; i < test.commands.size(); ++i)
    if (!test.commands[i].acted_on.empty()) acting.push_back(i);
  double time_left = options.rules.time_limit - test.entry_time - test.listening_time;
  if (!acting.empty()) {
    if (!scenario->problem.empty()) {
      test.problem = "the referee could not set the world up: " + scenario->problem;
    } else {
      planner::WorldMapView view(map, knowledge);
      std::vector<std::vector<Frame>> acted;
      for (auto i : acting) acted.push_back(test.commands[i].acted_on);
      auto one_by_one_frames = [&] {
        std::vector<Frame> frames;
        for (const auto& command : acted) {
          frames.insert(frames.end(), command.begin(), command.end());
          frames.push_back(go_to(point.name));
        }
        return frames;
      };
      auto room = view.room_at(point.pose.x, point.pose.y).value_or(point.name);
      planner::Schedule schedule;
      std::vector<Frame> frames;
      if (options.delivery == Delivery::one_by_one) {
        frames = one_by_one_frames();
      } else {
        planner::InterleaveOptions interleave_options;
        if (!options.interleave) interleave_options.max_blocks = 0;
        // Straight-line metres between places on the robot's map; "me" is the operator at the
        // instruction point.
        interleave_options.distance = planner::straight_line_distances(map, point.pose.position());
        schedule = planner::interleave(acted, view, room, interleave_options);
        frames = planner::scheduled_frames(schedule, acted);
        frames.push_back(go_to(point.name));
        test.interleaved = schedule.interleaved;
        test.order = planner::describe_order(schedule, acted);
      }
      auto run = [&](std::vector<Frame> to_run, double limit, std::vector<std::size_t> reports_at_end = {},
                     bool traced = false) {
        simulation::SimulationRequest request;
        request.map = &map;
        request.knowledge = knowledge;
        request.ground_truth = scenario->truth;
        request.sim = options.sim;
        request.sim.seed = seed * 7919 + 3;
        request.sim.start_pose = point.pose;
        request.planner = options.planner;
        request.heard = scenario->heard;
        request.time_limit = std::max(1.0, limit);
        request.reports_at_end = std::move(reports_at_end);
        if (traced) request.sink = options.sink;
        return simulation::run_in_simulation(std::move(request), to_run);
      };
      auto result = run(frames, time_left, schedule.reports_at_end, true);
      test.run_time = result.sim_time;
      test.time_ran_out = result.time_limit_reached;
      // Judged from what was meant: a command not understood is judged too, and scores nothing.
      auto checks = judge.judge(*scenario, expected, frames, result);
      for (auto a : acting) {
        auto& command = test.commands[a];
        std::size_t total = 0, done = 0;
        std::string failure;
        for (std::size_t f = 0; f < command.command->expected.size(); ++f) {
          std::size_t at = expected_offset[a] + f;
          if (at < checks.size() && !checks[at].checked) continue;
          ++total;
          bool ok = at < checks.size() && checks[at].done;
          done += ok ? 1 : 0;
          if (!ok && failure.empty()) failure = at < checks.size() ? checks[at].failure : "not checked";
        }
        command.frames_done = done;
        command.frames_checked = total;
        command.outcome.share_solved =
            total == 0 ? 0.0 : static_cast<double>(done) / static_cast<double>(total);
        command.outcome.why_not_solved = failure;
        if (test.time_ran_out && done < total) {
          command.ran_out_of_time = true;
          command.outcome.why_not_solved = "ran out of time" + (failure.empty() ? "" : " (" + failure + ")");
        }
      }
      // The bonus needs the time the same commands take one by one: the referee measures it on
      // the same world, only when the robot interleaved.
      if (test.interleaved)
        test.one_by_one_time = run(one_by_one_frames(), options.rules.time_limit * 4).sim_time;
    }
  }
  for (auto& command : test.commands) {
    if (command.acted_on.empty() && command.outcome.why_not_solved.empty())
      command.outcome.why_not_solved = "not carried out: not understood";
    if (!test.problem.empty() && !command.acted_on.empty()) command.outcome.why_not_solved = test.problem;
  }
  test.sim_time = test.entry_time + test.listening_time + test.run_time;

  TestOutcome outcome;
  outcome.delivery = options.delivery;
  for (const auto& command : test.commands) outcome.commands.push_back(command.outcome);
  outcome.interleaved = test.interleaved;
  outcome.interleaved_time = test.run_time;
  outcome.one_by_one_time = test.one_by_one_time;
  test.sheet = score_test(outcome, options.rules);
  return test;
}

Json to_json(const TestResult& result) {
  Json items = Json::array();
  for (const auto& item : result.sheet.items) {
    Json entry = {{"item", item.item}, {"points", item.points}, {"possible", item.possible}};
    if (item.command > 0) entry["command"] = item.command;
    if (!item.why.empty()) entry["why"] = item.why;
    items.push_back(entry);
  }
  Json commands = Json::array();
  for (const auto& command : result.commands) {
    commands.push_back({{"id", command.command->id},
                        {"type", command.command->type},
                        {"text", command.command->text},
                        {"acted_on", command.text_acted_on},
                        {"understood", command.outcome.understood},
                        {"rephrasings", command.outcome.rephrasings},
                        {"frames_done", command.frames_done},
                        {"frames_total", command.frames_checked},
                        {"ran_out_of_time", command.ran_out_of_time},
                        {"why", command.outcome.understood ? command.outcome.why_not_solved
                                                           : command.outcome.why_not_understood}});
  }
  Json out = {{"score", result.sheet.total},
              {"max_possible", result.sheet.max_possible},
              {"instruction_point", result.instruction_point},
              {"delivery", to_string(result.delivery)},
              {"interleaved", result.interleaved},
              {"order", result.order},
              {"sim_time", result.sim_time},
              {"entry_time", result.entry_time},
              {"listening_time", result.listening_time},
              {"run_time", result.run_time},
              {"one_by_one_time", result.one_by_one_time > 0 ? Json(result.one_by_one_time) : Json(nullptr)},
              {"time_ran_out", result.time_ran_out},
              {"items", items},
              {"commands", commands}};
  if (!result.problem.empty()) out["problem"] = result.problem;
  return out;
}

std::string to_table(const TestResult& result, std::size_t number) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "test %zu: %d of %d, %.0f s simulated (%s, instruction point %s%s)\n",
                number, result.sheet.total, result.sheet.max_possible, result.sim_time,
                to_string(result.delivery), result.instruction_point.c_str(),
                result.time_ran_out ? ", ran out of time" : "");
  out += line;
  for (const auto& command : result.commands) {
    std::snprintf(line, sizeof line, "  %s [%s] %s\n", command.command->id.c_str(),
                  command.command->type.c_str(), command.command->text.c_str());
    out += line;
  }
  if (!result.order.empty()) out += "  order: " + result.order + "\n";
  for (const auto& item : result.sheet.items) {
    std::string what = item.command > 0 ? item.item + " " + std::to_string(item.command) : item.item;
    std::snprintf(line, sizeof line, "  %-14s %5d / %-4d %s\n", what.c_str(), item.points, item.possible,
                  item.why.c_str());
    out += line;
  }
  return out;
}

}  // namespace errand::gpsr
