// The studio's command service on errand's real parser, planner and simulated robot, with the
// shipped Incheon world.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <vector>

#include "errand/common/data_dir.hpp"
#include "errand/studio/command_service.hpp"
#include "errand/world/world_folder.hpp"

namespace errand::studio {
namespace {

world::World shipped_world() { return world::load_world(data_dir() / "worlds" / "incheon2026").world; }

TEST(SimulatedCommands, ParsesAgainstTheWorldsVocabulary) {
  auto service = make_simulated_command_service(0.0);
  ASSERT_NE(service, nullptr);
  auto result = service->parse("go to the kitchen", shipped_world());
  EXPECT_EQ(result["ok"], true) << result.dump();
  ASSERT_EQ(result["steps"].size(), 1u);
  EXPECT_EQ(result["steps"][0]["task"], "navigate");
}

TEST(SimulatedCommands, RunReportsThePlanTheRobotAndTheEnd) {
  auto service = make_simulated_command_service(0.0);
  std::vector<RunEvent> events;
  std::atomic<bool> cancelled{false};
  auto report = service->run("go to the living room", shipped_world(), {},
                             [&](RunEvent event) { events.push_back(std::move(event)); }, cancelled);
  EXPECT_EQ(report["carried_out"], true) << report.dump(2);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().type, "parse");
  auto count = [&](const std::string& type) {
    return std::count_if(events.begin(), events.end(), [&](const RunEvent& e) { return e.type == type; });
  };
  EXPECT_GE(count("plan"), 1);
  EXPECT_GE(count("step_started"), 1);
  EXPECT_GE(count("robot"), 2);
  // The last robot event stands in the living room.
  auto last_robot = std::find_if(events.rbegin(), events.rend(), [](const RunEvent& e) { return e.type == "robot"; });
  EXPECT_EQ(last_robot->data["room"], "living_room");
}

// Several lines are several commands given at once: one schedule, its order said, both done; a
// line not understood is named; the referee judges one command at a time.
TEST(SimulatedCommands, SeveralLinesAreCommandsGivenAtOnce) {
  auto service = make_simulated_command_service(0.0);
  std::vector<RunEvent> events;
  std::atomic<bool> cancelled{false};
  auto report = service->run("go to the bedroom and say hello\n\ngo to the kitchen and say goodbye", shipped_world(), {},
                             [&](RunEvent event) { events.push_back(std::move(event)); }, cancelled);
  EXPECT_EQ(report["carried_out"], true) << report.dump(2);
  const std::string order = report["order"];
  EXPECT_NE(order.find("1.1 navigate"), std::string::npos) << order;
  EXPECT_NE(order.find("2.2 talk"), std::string::npos) << order;
  auto schedule = std::find_if(events.begin(), events.end(), [](const RunEvent& e) { return e.type == "schedule"; });
  ASSERT_NE(schedule, events.end());
  EXPECT_EQ(schedule->data["commands"], 2);
  EXPECT_EQ(events.front().data["steps"].size(), 4U) << "the frames of both commands: " << events.front().data.dump();

  auto not_understood = service->run("go to the bedroom\ncook dinner", shipped_world(), {}, [](RunEvent) {}, cancelled);
  EXPECT_EQ(not_understood["carried_out"], false);
  EXPECT_NE(not_understood["message"].get<std::string>().find("line 2 (\"cook dinner\")"), std::string::npos)
      << not_understood.dump();
  RunOptions judged;
  judged.judge = true;
  auto refused = service->run("go to the bedroom\ngo to the kitchen", shipped_world(), judged, [](RunEvent) {}, cancelled);
  EXPECT_EQ(refused["carried_out"], false);
  EXPECT_NE(refused["message"].get<std::string>().find("one command at a time"), std::string::npos);
}

// A judged run's scene: where the truth was, and where the robot looked, drawn at the place it
// looked at (found by the name the planner uses, not only by id), with what it saw there.
TEST(SimulatedCommands, AJudgedRunSaysWhereTheTruthWasAndWhereTheRobotLooked) {
  auto service = make_simulated_command_service(0.0);
  std::atomic<bool> cancelled{false};
  RunOptions judged;
  judged.judge = true;
  judged.scramble = false;
  const auto world = shipped_world();
  auto report = service->run("find the apple on the dinner table", world, judged, [](RunEvent) {}, cancelled);
  ASSERT_TRUE(report.contains("verdict")) << report.dump(2);
  const auto& scene = report["verdict"]["scene"];
  ASSERT_FALSE(scene["looked"].empty()) << scene.dump(2);
  const auto& look = scene["looked"][0];
  EXPECT_EQ(look["task"], "find_object");
  EXPECT_EQ(look["saw"], "apple");
  auto table = world.position_of(world.find("dinner table")->id);
  ASSERT_TRUE(table.has_value());
  EXPECT_DOUBLE_EQ(look["x"].get<double>(), table->x) << "drawn at the table, not where the robot stood";
  EXPECT_DOUBLE_EQ(look["y"].get<double>(), table->y);
  bool apple = false;
  for (const auto& mark : scene["truth"]) apple = apple || (mark["name"] == "apple" && !mark["before"].is_null());
  EXPECT_TRUE(apple) << scene["truth"].dump(2);
}

TEST(SimulatedCommands, NotUnderstoodCommandEndsWithItsReason) {
  auto service = make_simulated_command_service(0.0);
  std::vector<RunEvent> events;
  std::atomic<bool> cancelled{false};
  auto report = service->run("xyzzy plugh", shipped_world(), {},
                             [&](RunEvent event) { events.push_back(std::move(event)); }, cancelled);
  EXPECT_EQ(report["carried_out"], false);
  EXPECT_NE(report["message"].get<std::string>().find("did not understand"), std::string::npos);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].data["ok"], false);
}

// A judged run is refereed as `errand eval run` referees a line: judged against the truth from
// what was meant, and a misunderstanding carried out perfectly is a failure.
TEST(SimulatedCommands, AJudgedRunCarriesTheRefereesVerdict) {
  auto service = make_simulated_command_service(0.0);
  std::atomic<bool> cancelled{false};
  auto ignore = [](RunEvent) {};
  RunOptions judged;
  judged.judge = true;
  auto report = service->run("go to the living room", shipped_world(), judged, ignore, cancelled);
  ASSERT_TRUE(report.contains("verdict")) << report.dump(2);
  const auto& verdict = report["verdict"];
  EXPECT_EQ(verdict["judged"], true);
  EXPECT_EQ(verdict["solved"], true) << verdict.dump(2);
  EXPECT_EQ(verdict["judged_from"], "parse");
  ASSERT_EQ(verdict["checks"].size(), 1u);
  EXPECT_EQ(verdict["checks"][0]["task"], "navigate");
  EXPECT_EQ(verdict["checks"][0]["done"], true);

  RunOptions meant_otherwise = judged;
  meant_otherwise.expected = nlohmann::json::parse(R"([{"task": "navigate", "to": "bedroom"}])");
  report = service->run("go to the living room", shipped_world(), meant_otherwise, ignore, cancelled);
  const auto& wrong = report["verdict"];
  EXPECT_EQ(wrong["judged_from"], "expected");
  EXPECT_EQ(wrong["solved"], false) << wrong.dump(2);
  EXPECT_EQ(wrong["cause"].get<std::string>().rfind("misunderstood", 0), 0u) << wrong.dump(2);
  EXPECT_EQ(report["carried_out"], true) << "the robot did what it understood, which was not what was meant";

  RunOptions plain;
  report = service->run("go to the living room", shipped_world(), plain, ignore, cancelled);
  EXPECT_FALSE(report.contains("verdict")) << "an unjudged run claims no verdict";
}

TEST(SimulatedCommands, RefusesRunOptionsItCannotRun) {
  auto service = make_simulated_command_service(0.0);
  RunOptions options;
  options.judge = true;
  options.faults = "stormy";
  EXPECT_THROW(service->check(options), std::invalid_argument);
  options.faults = "rough";
  EXPECT_NO_THROW(service->check(options));
  options.expected = nlohmann::json::parse(R"([{"task": 5}])");
  EXPECT_THROW(service->check(options), std::invalid_argument);
  options.expected = nlohmann::json::parse(R"([{"task": "navigate", "to": "bedroom"}])");
  EXPECT_NO_THROW(service->check(options));
  options.judge = false;
  EXPECT_THROW(service->check(options), std::invalid_argument) << "expected frames need a judged run";
}

// The studio's evaluation judges corpus lines as `errand eval run` does: the command carried out
// is solved, the one meant otherwise is not, the request to be asked back is asked back.
TEST(SimulatedCommands, EvaluatesACorpusAsEvalRunDoes) {
  auto service = make_simulated_command_service(4.0);
  EvaluationOptions options;
  EvaluationOptions stormy = options;
  stormy.faults = "stormy";
  EXPECT_THROW((void)service->evaluate_corpus(shipped_world(), stormy), std::invalid_argument);
  auto evaluation = service->evaluate_corpus(shipped_world(), options);
  const auto shape = evaluation->line_shape();
  const auto corpus = read_corpus_text("mine.jsonl", R"({"id":"a","text":"go to the kitchen","expected":[{"task":"navigate","to":"kitchen"}]}
{"id":"b","text":"go to the bedroom","expected":[{"task":"navigate","to":"kitchen"}]}
{"id":"c","text":"cook dinner","ok":false}
{"id":"d","text":"go to the moon"})",
                                       shape);
  auto solved = evaluation->evaluate(corpus.lines[0]);
  auto meant_otherwise = evaluation->evaluate(corpus.lines[1]);
  auto asked_back = evaluation->evaluate(corpus.lines[2]);
  auto not_understood = evaluation->evaluate(corpus.lines[3]);
  EXPECT_TRUE(solved["ok"].get<bool>()) << solved.dump();
  EXPECT_GT(solved["sim_time"].get<double>(), 0.0);
  EXPECT_FALSE(meant_otherwise["ok"].get<bool>());
  EXPECT_TRUE(asked_back["ok"].get<bool>()) << asked_back.dump();
  EXPECT_EQ(not_understood["cause"], "not_understood");
  // The evaluation's lines are eval run's: a line with expected frames that are no frames is refused.
  EXPECT_THROW((void)read_corpus_text("mine.jsonl", R"({"text":"go","expected":[{"to":"kitchen"}]})", shape), LoadError);
  auto summary = evaluation->summary(2.0);
  EXPECT_EQ(summary["total"], 4);
  EXPECT_EQ(summary["ok"], 2);
}

}  // namespace
}  // namespace errand::studio
