// The studio's JSON API over real HTTP: a server started in-process on an ephemeral loopback port.
#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "errand/studio/folder_revisions.hpp"
#include "errand/studio/world_json.hpp"
#include "../evaluation_jobs.hpp"  // records_per_answer
#include "errand/common/atomic_file.hpp"
#include "studio_fixture.hpp"

namespace errand::studio {
namespace {

using nlohmann::json;
using testing::RunningStudio;

StudioOptions options_for(const std::filesystem::path& world_dir) {
  StudioOptions options;
  options.world_dir = world_dir;
  options.port = 0;
  options.max_body_bytes = 64 * 1024;
  return options;
}

json body_of(const httplib::Result& result) {
  EXPECT_TRUE(result) << "no response";
  if (!result) return json();
  return json::parse(result->body);
}

httplib::Result put_world(httplib::Client& client, const json& body) {
  return client.Put("/api/world", body.dump(), "application/json");
}

class StudioApi : public ::testing::Test {
 protected:
  std::filesystem::path world_dir = testing::write_small_world("api");
};

TEST_F(StudioApi, ServesTheSemanticLayersWithTheirRevision) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  auto result = client.Get("/api/world");
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 200);
  EXPECT_EQ(result->get_header_value("Content-Type"), "application/json");
  json world = body_of(result);
  EXPECT_EQ(world["revision"], 1);
  EXPECT_EQ(world["name"], "test home");
  ASSERT_EQ(world["rooms"].size(), 2u);
  EXPECT_EQ(world["rooms"][0]["id"], "kitchen");
  EXPECT_EQ(world["rooms"][0]["outline"][1], (json{{"x", 5.0}, {"y", 0.0}}));
  EXPECT_EQ(world["objects"][0]["placement"]["location"], "table");
  EXPECT_TRUE(world["diagnostics"].is_array());
}

TEST_F(StudioApi, SavedWorldIsWhatAReloadAndTheFolderShow) {
  json edited;
  {
    RunningStudio studio(options_for(world_dir));
    auto client = studio.client();
    edited = body_of(client.Get("/api/world"));
    edited["rooms"].push_back({{"id", "hallway"},
                               {"name", "hallway"},
                               {"category", edited["rooms"][0]["category"]},
                               {"outline", json::array({{{"x", 0}, {"y", 8}}, {{"x", 10}, {"y", 8}},
                                                        {{"x", 10}, {"y", 10}}, {{"x", 0}, {"y", 10}}})}});
    edited["people"][0]["position"] = {{"x", 8.5}, {"y", 2.25}, {"yaw", 1.5}};
    auto saved = put_world(client, edited);
    ASSERT_TRUE(saved);
    ASSERT_EQ(saved->status, 200) << saved->body;
    EXPECT_EQ(body_of(saved)["revision"], 2);

    json reloaded = body_of(client.Get("/api/world"));
    EXPECT_EQ(reloaded["revision"], 2);
    EXPECT_EQ(semantic_map_from_json(reloaded, {"revision", "diagnostics", "suggestions"}),
              semantic_map_from_json(edited, {"revision", "diagnostics", "suggestions"}));
  }
  // A new studio on the same folder (a restarted server) shows exactly what was saved.
  auto from_disk = world::load_world(world_dir);
  EXPECT_EQ(from_disk.world.semantic(), semantic_map_from_json(edited, {"revision", "diagnostics", "suggestions"}));
  RunningStudio restarted(options_for(world_dir));
  auto client = restarted.client();
  json again = body_of(client.Get("/api/world"));
  EXPECT_EQ(again["rooms"].size(), 3u);
  EXPECT_EQ(again["rooms"][2]["id"], "hallway");
  EXPECT_EQ(again["people"][0]["position"]["x"], 8.5);
}

TEST_F(StudioApi, StaleSaveIsRefusedAndLosesNothing) {
  RunningStudio studio(options_for(world_dir));
  auto first_tab = studio.client();
  auto second_tab = studio.client();
  json first = body_of(first_tab.Get("/api/world"));
  json second = body_of(second_tab.Get("/api/world"));

  first["rooms"][0]["name"] = "cooking area";
  ASSERT_EQ(put_world(first_tab, first)->status, 200);

  second["rooms"][1]["name"] = "lounge";
  auto refused = put_world(second_tab, second);
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 409);
  json answer = body_of(refused);
  EXPECT_EQ(answer["revision"], 2);
  EXPECT_NE(answer["error"].get<std::string>().find("reload"), std::string::npos);

  json now = body_of(first_tab.Get("/api/world"));
  EXPECT_EQ(now["rooms"][0]["name"], "cooking area");  // the first save is kept
  EXPECT_EQ(now["rooms"][1]["name"], "living room");   // the stale one changed nothing
  EXPECT_EQ(world::load_world(world_dir).world.semantic().rooms[1].name, "living room");
}

TEST_F(StudioApi, SaveWithValidationErrorsIsRefusedWithTheEntityNamed) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json world = body_of(client.Get("/api/world"));
  world["objects"][0]["placement"]["location"] = "no_such_table";
  auto refused = put_world(client, world);
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 422);
  json answer = body_of(refused);
  bool names_the_cup = false;
  for (const auto& diagnostic : answer["diagnostics"]) {
    if (diagnostic["entity"] == "cup" && diagnostic["severity"] == "error") names_the_cup = true;
  }
  EXPECT_TRUE(names_the_cup) << answer.dump(2);
  EXPECT_EQ(body_of(client.Get("/api/world"))["revision"], 1);
}

TEST_F(StudioApi, ValidateReportsWithoutSaving) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json world = body_of(client.Get("/api/world"));
  world["doors"][0]["room_b"] = "attic";
  auto result = client.Post("/api/world/validate", world.dump(), "application/json");
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 200);
  bool names_the_door = false;
  json answer = body_of(result);
  for (const auto& diagnostic : answer["diagnostics"]) {
    if (diagnostic["entity"] == "kitchen_door") names_the_door = true;
  }
  EXPECT_TRUE(names_the_door) << result->body;
  EXPECT_EQ(body_of(client.Get("/api/world"))["doors"][0]["room_b"], "living_room");
}

TEST_F(StudioApi, MalformedBodiesGetA400ThatSaysWhere) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  auto not_json = client.Put("/api/world", "{\"revision\": 1, \"rooms\": [", "application/json");
  ASSERT_TRUE(not_json);
  EXPECT_EQ(not_json->status, 400);
  EXPECT_NE(body_of(not_json)["error"].get<std::string>().find("malformed JSON"), std::string::npos);
  auto overflow = client.Post("/api/evaluations", R"({"corpus": "{}", "seed": 1e99999})", "application/json");
  ASSERT_TRUE(overflow);
  EXPECT_EQ(overflow->status, 400) << "a number no double holds is malformed JSON, not a server error";
  EXPECT_NE(body_of(overflow)["error"].get<std::string>().find("number overflow"), std::string::npos);

  json wrong_type = body_of(client.Get("/api/world"));
  wrong_type["rooms"][1]["outline"][2]["x"] = "ten";
  auto typed = put_world(client, wrong_type);
  ASSERT_TRUE(typed);
  EXPECT_EQ(typed->status, 400);
  EXPECT_EQ(body_of(typed)["path"], "rooms[1].outline[2].x");

  json no_revision = body_of(client.Get("/api/world"));
  no_revision.erase("revision");
  auto unversioned = put_world(client, no_revision);
  EXPECT_EQ(unversioned->status, 400);
  EXPECT_NE(body_of(unversioned)["error"].get<std::string>().find("revision"), std::string::npos);

  auto array_body = client.Put("/api/world", "[1, 2, 3]", "application/json");
  EXPECT_EQ(array_body->status, 400);
  auto deep = client.Put("/api/world", std::string(200, '[') + std::string(200, ']'), "application/json");
  EXPECT_EQ(deep->status, 400);
  auto text_body = client.Put("/api/world", "revision=1", "text/plain");
  EXPECT_EQ(text_body->status, 415);
  auto empty = client.Post("/api/parse", "", "application/json");
  EXPECT_EQ(empty->status, 400);

  json unknown_field = body_of(client.Get("/api/world"));
  unknown_field["rooms"][0]["colour"] = "red";
  auto unknown = put_world(client, unknown_field);
  EXPECT_EQ(unknown->status, 400);
  EXPECT_EQ(body_of(unknown)["path"], "rooms[0].colour");
  EXPECT_EQ(body_of(client.Get("/api/world"))["revision"], 1);
}

TEST_F(StudioApi, BodiesOverTheLimitGet413) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  std::string huge = "{\"revision\": 1, \"name\": \"" + std::string(100 * 1024, 'x') + "\"}";
  auto result = client.Put("/api/world", huge, "application/json");
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 413);
  EXPECT_NE(body_of(result)["error"].get<std::string>().find("limit"), std::string::npos);
  EXPECT_EQ(body_of(client.Get("/api/world"))["name"], "test home");
}

TEST_F(StudioApi, UnknownRoutesAndRunsAre404) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  EXPECT_EQ(client.Get("/api/nothing")->status, 404);
  auto run = client.Get("/api/runs/run-999");
  EXPECT_EQ(run->status, 404);
  EXPECT_NE(body_of(run)["error"].get<std::string>().find("run-999"), std::string::npos);
  EXPECT_EQ(client.Get("/api/runs/run-999/events")->status, 404);
  EXPECT_EQ(client.Delete("/api/world")->status, 404);
}

TEST_F(StudioApi, TokenIsRequiredOnEveryApiRequest) {
  auto options = options_for(world_dir);
  options.token = "s3cret-token";
  RunningStudio studio(options);
  auto anonymous = studio.client();
  auto refused = anonymous.Get("/api/world");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 401);
  EXPECT_EQ(refused->get_header_value("WWW-Authenticate"), "Bearer");
  EXPECT_EQ(anonymous.Put("/api/world", "{}", "application/json")->status, 401);
  EXPECT_EQ(anonymous.Get("/api/map.png")->status, 401);

  auto wrong = studio.client("s3cret-tokeN");
  EXPECT_EQ(wrong.Get("/api/world")->status, 401);
  auto shorter = studio.client("s3cret");
  EXPECT_EQ(shorter.Get("/api/world")->status, 401);

  auto allowed = studio.client("s3cret-token");
  EXPECT_EQ(allowed.Get("/api/world")->status, 200);
}

TEST_F(StudioApi, NonLoopbackAddressWithoutTokenIsRefusedAtStart) {
  auto options = options_for(world_dir);
  options.host = "0.0.0.0";
  StudioServer server(options, nullptr);
  try {
    (void)server.bind();
    FAIL() << "bound to 0.0.0.0 without a token";
  } catch (const StudioError& error) {
    EXPECT_NE(std::string(error.what()).find("token"), std::string::npos);
  }
  EXPECT_TRUE(is_loopback_host("127.0.0.1"));
  EXPECT_TRUE(is_loopback_host("127.1.2.3"));
  EXPECT_TRUE(is_loopback_host("localhost"));
  EXPECT_TRUE(is_loopback_host("::1"));
  EXPECT_FALSE(is_loopback_host("0.0.0.0"));
  EXPECT_FALSE(is_loopback_host("192.168.1.5"));
  EXPECT_FALSE(is_loopback_host("::"));
}

TEST_F(StudioApi, RequestsForAnotherHostNameAreRefusedWithoutToken) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  httplib::Headers rebinding = {{"Host", "attacker.example:8080"}};
  auto result = client.Get("/api/world", rebinding);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 403);
}

TEST_F(StudioApi, ServesTheMapImageAndItsPlacement) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json map = body_of(client.Get("/api/map"));
  EXPECT_EQ(map["width"], 200);
  EXPECT_EQ(map["height"], 160);
  EXPECT_DOUBLE_EQ(map["resolution"].get<double>(), 0.05);
  auto image = client.Get("/api/map.png");
  ASSERT_TRUE(image);
  EXPECT_EQ(image->status, 200);
  EXPECT_EQ(image->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(image->body.substr(1, 3), "PNG");
}

TEST_F(StudioApi, ListsTheKnowledgeCategoriesWithTheirAncestors) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json categories = body_of(client.Get("/api/categories"))["categories"];
  ASSERT_TRUE(categories.is_array());
  for (const auto& category : categories) {
    EXPECT_TRUE(category["name"].is_string());
    EXPECT_TRUE(category["ancestors"].is_array());
  }
}

TEST_F(StudioApi, CommandRoutesSay503WithoutARobot) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  auto parse = client.Post("/api/parse", R"({"text": "go to the kitchen"})", "application/json");
  EXPECT_EQ(parse->status, 503);
  auto run = client.Post("/api/runs", R"({"text": "go to the kitchen"})", "application/json");
  EXPECT_EQ(run->status, 503);
  EXPECT_EQ(client.Post("/api/runs", R"({"text": ""})", "application/json")->status, 400);
}

// A robot whose run the test controls: it emits two events, then waits until released.
class ScriptedCommands : public CommandService {
 public:
  json parse(const std::string& text, const world::World& world) const override {
    return {{"text", text}, {"ok", true}, {"rooms", world.semantic().rooms.size()}};
  }
  json run(const std::string& text, const world::World& /*world*/, const RunOptions& options, const RunEmitter& emit,
           const std::atomic<bool>& cancelled) const override {
    {
      std::lock_guard lock(mutex_);
      last_options_ = options;
    }
    emit({"plan", {{"steps", json::array({{{"task", "navigate"}, {"to", text}}})}}});
    emit({"robot", {{"x", 1.0}, {"y", 2.0}, {"yaw", 0.0}}});
    std::unique_lock lock(mutex_);
    released_.wait_for(lock, std::chrono::seconds(20), [&] { return release_ || cancelled.load(); });
    emit({"report", {{"done", 1}}});
    return {{"ok", true}};
  }
  void release() const {
    {
      std::lock_guard lock(mutex_);
      release_ = true;
    }
    released_.notify_all();
  }
  void check(const RunOptions& options) const override {
    if (options.faults == "stormy") throw std::invalid_argument("faults: no such profile");
  }
  RunOptions last_options() const {
    std::lock_guard lock(mutex_);
    return last_options_;
  }

 private:
  mutable RunOptions last_options_;
  mutable std::mutex mutex_;
  mutable std::condition_variable released_;
  mutable bool release_ = false;
};

TEST_F(StudioApi, RunStreamsItsEventsAndRefusesASecondCommandMeanwhile) {
  auto commands = std::make_unique<ScriptedCommands>();
  const ScriptedCommands* robot = commands.get();
  RunningStudio studio(options_for(world_dir), std::move(commands));
  auto client = studio.client();

  auto parsed = client.Post("/api/parse", R"({"text": "go to the kitchen"})", "application/json");
  ASSERT_EQ(parsed->status, 200);
  EXPECT_EQ(body_of(parsed)["rooms"], 2);
  EXPECT_EQ(client.Post("/api/parse", R"({"text": 42})", "application/json")->status, 400);
  EXPECT_EQ(client.Post("/api/parse", R"({"text": "   "})", "application/json")->status, 400);

  auto started = client.Post("/api/runs", R"({"text": "kitchen"})", "application/json");
  ASSERT_EQ(started->status, 202) << started->body;
  std::string id = body_of(started)["id"];
  auto busy = client.Post("/api/runs", R"({"text": "living room"})", "application/json");
  EXPECT_EQ(busy->status, 409);
  EXPECT_NE(body_of(busy)["error"].get<std::string>().find(id), std::string::npos);

  std::string stream;
  auto follower = studio.client();
  std::thread release_after_two_events([&] {
    // Wait until the stream has shown the events so far, then let the run finish.
    for (int i = 0; i < 200; ++i) {
      if (body_of(studio.client().Get("/api/runs/" + id))["events"] >= 2) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    robot->release();
  });
  auto followed = follower.Get(("/api/runs/" + id + "/events").c_str(), [&](const char* data, size_t length) {
    stream.append(data, length);
    return true;
  });
  release_after_two_events.join();
  ASSERT_TRUE(followed);
  EXPECT_EQ(followed->status, 200);
  EXPECT_EQ(followed->get_header_value("Content-Type"), "text/event-stream");
  EXPECT_NE(stream.find("id: 0\nevent: plan\ndata: "), std::string::npos) << stream;
  EXPECT_NE(stream.find("event: robot"), std::string::npos);
  EXPECT_NE(stream.find("event: report"), std::string::npos);
  EXPECT_NE(stream.find("event: end\ndata: {\"report\":{\"ok\":true},\"status\":\"finished\"}"), std::string::npos)
      << stream;
  EXPECT_LT(stream.find("event: plan"), stream.find("event: end"));

  // A late follower resumes after the last event it saw.
  std::string resumed;
  auto late = studio.client();
  auto tail = late.Get(("/api/runs/" + id + "/events").c_str(), httplib::Headers{{"Last-Event-ID", "2"}},
                       [&](const char* data, size_t length) {
                         resumed.append(data, length);
                         return true;
                       });
  ASSERT_TRUE(tail);
  EXPECT_EQ(resumed.find("event: plan"), std::string::npos);
  EXPECT_NE(resumed.find("event: end"), std::string::npos);

  json finished = body_of(client.Get("/api/runs/" + id));
  EXPECT_EQ(finished["status"], "finished");
  EXPECT_EQ(finished["log"].size(), 4u);
  EXPECT_EQ(client.Post("/api/runs", R"({"text": "living room"})", "application/json")->status, 202);
  robot->release();
}

TEST_F(StudioApi, AJudgedRunTakesItsOptionsAndRefusesBadOnes) {
  auto commands = std::make_unique<ScriptedCommands>();
  const ScriptedCommands* robot = commands.get();
  RunningStudio studio(options_for(world_dir), std::move(commands));
  auto client = studio.client();
  auto post = [&](const std::string& body) { return client.Post("/api/runs", body, "application/json"); };
  auto refused = [&](const std::string& body, const std::string& says) {
    auto res = post(body);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400) << body;
    EXPECT_NE(res->body.find(says), std::string::npos) << body << " -> " << res->body;
  };
  refused(R"({"text": "go to the kitchen", "judge": "yes"})", "judge: expected true or false");
  refused(R"({"text": "go to the kitchen", "judge": true, "seed": -3})", "seed:");
  refused(R"({"text": "go to the kitchen", "judge": true, "expected": {"task": "navigate"}})", "expected: expected a list");
  refused(R"({"text": "go to the kitchen", "judge": true, "faults": 7})", "faults:");
  refused(R"({"text": "go to the kitchen", "judge": true, "faults": "stormy"})", "faults: no such profile");
  refused(R"({"text": "go to the kitchen", "referee": true})", "referee: unknown field");

  auto run = post(R"({"text": "go to the kitchen", "judge": true, "faults": "rough", "scramble": false, "seed": 12,
                      "expected": [{"task": "navigate", "to": "kitchen"}]})");
  ASSERT_TRUE(run);
  ASSERT_EQ(run->status, 202) << run->body;
  const std::string id = json::parse(run->body)["id"].get<std::string>();
  for (int i = 0; i < 200 && robot->last_options().seed != 12; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  robot->release();
  const RunOptions seen = robot->last_options();
  EXPECT_TRUE(seen.judge);
  EXPECT_EQ(seen.faults, "rough");
  EXPECT_FALSE(seen.scramble);
  EXPECT_EQ(seen.seed, 12u);
  EXPECT_EQ(seen.expected.dump(), R"([{"task":"navigate","to":"kitchen"}])");
}

// An evaluation the test paces: each line waits for a permit; a line whose text says "fail"
// fails, "skip" is trivial.
class GatedEvaluation : public CorpusEvaluation {
 public:
  struct Gate {
    std::mutex mutex;
    std::condition_variable changed;
    std::size_t permits = 0;
    std::vector<std::size_t> line_numbers;
    EvaluationOptions options;
    void allow(std::size_t more) {
      {
        std::lock_guard lock(mutex);
        permits += more;
      }
      changed.notify_all();
    }
  };
  explicit GatedEvaluation(std::shared_ptr<Gate> gate) : gate_(std::move(gate)) {}
  [[nodiscard]] CorpusShape line_shape() const override {
    return {.fields = {{"text", FieldKind::string, true}}};
  }
  nlohmann::ordered_json evaluate(const CorpusLine& corpus_line) override {
    const std::string line = corpus_line.string("text");
    const std::size_t line_number = corpus_line.number;
    std::unique_lock lock(gate_->mutex);
    gate_->changed.wait_for(lock, std::chrono::seconds(20), [&] { return gate_->permits > 0; });
    if (gate_->permits > 0) --gate_->permits;
    gate_->line_numbers.push_back(line_number);
    ++evaluated_;
    const bool fails = line.find("fail") != std::string::npos;
    return {{"id", "line-" + std::to_string(line_number)}, {"text", line}, {"ok", !fails},
            {"trivial", line.find("skip") != std::string::npos}, {"reason", fails ? "it failed" : ""}};
  }
  nlohmann::ordered_json summary(double seconds) const override {
    return {{"summary", true}, {"total", evaluated_}, {"seconds", seconds}};
  }

 private:
  std::shared_ptr<Gate> gate_;
  std::size_t evaluated_ = 0;
};

class EvaluatingCommands : public ScriptedCommands {
 public:
  std::shared_ptr<GatedEvaluation::Gate> gate = std::make_shared<GatedEvaluation::Gate>();
  std::unique_ptr<CorpusEvaluation> evaluate_corpus(const world::World& /*world*/,
                                                    const EvaluationOptions& options) const override {
    if (options.faults == "stormy") throw std::invalid_argument("faults: no such profile");
    {
      std::lock_guard lock(gate->mutex);
      gate->options = options;
    }
    return std::make_unique<GatedEvaluation>(gate);
  }
};

json wait_for_evaluation(RunningStudio& studio, const std::string& id, const std::function<bool(const json&)>& until) {
  json status;
  for (int i = 0; i < 500; ++i) {
    status = body_of(studio.client().Get("/api/evaluations/" + id));
    if (until(status)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return status;
}

TEST_F(StudioApi, AnEvaluationShowsItsProgressAndRecordsAsTheyCome) {
  auto commands = std::make_unique<EvaluatingCommands>();
  auto gate = commands->gate;
  RunningStudio studio(options_for(world_dir), std::move(commands));
  auto client = studio.client();
  const json corpus = {{"corpus", "{\"text\":\"a\"}\n\n{\"text\":\"fail b\"}\n{\"text\":\"skip c\"}\n{\"text\":\"d\"}\n"},
                       {"name", "dev.jsonl"}, {"faults", "default"}, {"seed", 7}, {"scramble", false}};
  auto started = client.Post("/api/evaluations", corpus.dump(), "application/json");
  ASSERT_EQ(started->status, 202) << started->body;
  json first = body_of(started);
  const std::string id = first["id"];
  EXPECT_EQ(first["total"], 4) << "blank lines are not commands";
  EXPECT_EQ(first["status"], "running");
  EXPECT_EQ(first["name"], "dev.jsonl");
  EXPECT_EQ(first["settings"], (json{{"faults", "default"}, {"scramble", false}, {"seed", 7}})) << "a page that follows it replays alike";
  // One evaluation at a time.
  auto busy = client.Post("/api/evaluations", corpus.dump(), "application/json");
  EXPECT_EQ(busy->status, 409);
  EXPECT_NE(body_of(busy)["error"].get<std::string>().find(id), std::string::npos);

  gate->allow(2);
  json partway = wait_for_evaluation(studio, id, [](const json& s) { return s["done"] == 2; });
  EXPECT_EQ(partway["done"], 2);
  EXPECT_EQ(partway["status"], "running");
  EXPECT_EQ(partway["ok"], 1);
  EXPECT_DOUBLE_EQ(partway["rate"].get<double>(), 0.5);
  EXPECT_FALSE(partway["eta"].is_null());
  ASSERT_EQ(partway["records"].size(), 2U);
  EXPECT_EQ(partway["records"][1]["reason"], "it failed");
  EXPECT_EQ(partway["next"], 2);

  gate->allow(2);
  json ended = wait_for_evaluation(studio, id, [](const json& s) { return s["status"] != "running"; });
  EXPECT_EQ(ended["status"], "finished");
  EXPECT_EQ(ended["done"], 4);
  EXPECT_EQ(ended["judged"], 3) << "the trivial line is left out of the rate";
  EXPECT_EQ(ended["summary"]["total"], 4);
  EXPECT_TRUE(ended["eta"].is_null());
  // Only the records after `since`.
  json tail = body_of(client.Get("/api/evaluations/" + id + "?since=3"));
  ASSERT_EQ(tail["records"].size(), 1U);
  EXPECT_EQ(tail["records"][0]["id"], "line-5");
  {
    std::lock_guard lock(gate->mutex);
    EXPECT_EQ(gate->line_numbers, (std::vector<std::size_t>{1, 3, 4, 5})) << "numbered as in the file";
    EXPECT_EQ(gate->options.faults, "default");
    EXPECT_EQ(gate->options.seed, 7U);
    EXPECT_FALSE(gate->options.scramble);
  }
  // Finished: another may start.
  gate->allow(100);
  EXPECT_EQ(client.Post("/api/evaluations", corpus.dump(), "application/json")->status, 202);
}

TEST_F(StudioApi, AnEvaluationCanBeStoppedAndKeepsWhatItDid) {
  auto commands = std::make_unique<EvaluatingCommands>();
  auto gate = commands->gate;
  RunningStudio studio(options_for(world_dir), std::move(commands));
  auto client = studio.client();
  const json corpus = {{"corpus", "{\"text\":\"a\"}\n{\"text\":\"b\"}\n{\"text\":\"c\"}\n"}, {"limit", 2}};
  auto started = client.Post("/api/evaluations", corpus.dump(), "application/json");
  ASSERT_EQ(started->status, 202) << started->body;
  const std::string id = body_of(started)["id"];
  EXPECT_EQ(body_of(started)["total"], 2) << "limit: the first two lines";
  gate->allow(1);
  wait_for_evaluation(studio, id, [](const json& s) { return s["done"] == 1; });
  auto cancelled = client.Post("/api/evaluations/" + id + "/cancel", "", "application/json");
  EXPECT_EQ(cancelled->status, 202);
  gate->allow(1);  // the line at hand ends, then it stops
  json ended = wait_for_evaluation(studio, id, [](const json& s) { return s["status"] != "running"; });
  EXPECT_EQ(ended["status"], "cancelled");
  EXPECT_LE(ended["done"].get<int>(), 2);
  EXPECT_GE(ended["records"].size(), 1U);
  EXPECT_EQ(client.Get("/api/evaluations/evaluation-99")->status, 404);
  EXPECT_EQ(client.Post("/api/evaluations/evaluation-99/cancel", "", "application/json")->status, 404);
}

TEST_F(StudioApi, BadEvaluationRequestsSayWhatIsWrong) {
  RunningStudio studio(options_for(world_dir), std::make_unique<EvaluatingCommands>());
  auto client = studio.client();
  auto refused = [&](const std::string& body, const std::string& says) {
    auto res = client.Post("/api/evaluations", body, "application/json");
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400) << body;
    EXPECT_NE(res->body.find(says), std::string::npos) << body << " -> " << res->body;
  };
  refused(R"({})", "corpus: expected the corpus's JSON lines");
  refused(R"({"corpus": ["a"]})", "corpus: expected");
  refused(R"({"corpus": "\n  \n"})", "corpus: no lines");
  refused(R"({"corpus": "{}", "limit": -1})", "limit:");
  refused(R"({"corpus": "{}", "seed": "seven"})", "seed:");
  refused(R"({"corpus": "{}", "scramble": 1})", "scramble:");
  refused(R"({"corpus": "{}", "faults": "stormy"})", "faults: no such profile");
  refused(R"({"corpus": "{}", "name": 3})", "name:");
  refused(R"({"corpus": "{}", "speed": 3})", "speed: unknown field");
  // A line that is no command is refused with its place, before any line is evaluated.
  refused(R"({"corpus": "{\"text\": \"a\"}\n\n{\"text\": go}", "name": "dev.jsonl"})", "corpus: dev.jsonl:3:10: not valid JSON");
  refused(R"({"corpus": "{\"text\": \"a\"}\n{\"id\": \"b\"}"})", "corpus: corpus:2: no ");
  refused(R"({"corpus": "[1]"})", "corpus: corpus:1: a JSON array, not an object");
  refused(R"([1, 2])", "expected an object");
  EXPECT_EQ(client.Get("/api/evaluations/evaluation-1?since=abc")->status, 400);
}

// Long runs come to the page a thousand records at a time; too many lines or too large a seed
// are refused before anything runs.
TEST_F(StudioApi, EvaluationRecordsComeInPagesAndHugeCorporaAreRefused) {
  auto commands = std::make_unique<EvaluatingCommands>();
  auto gate = commands->gate;
  auto options = options_for(world_dir);
  options.max_body_bytes = 1 << 20;
  RunningStudio studio(options, std::move(commands));
  auto client = studio.client();
  std::string many;
  for (int i = 0; i < 1200; ++i) many += "{\"text\":\"a\"}\n";
  gate->allow(1200);
  auto started = client.Post("/api/evaluations", json{{"corpus", many}}.dump(), "application/json");
  ASSERT_EQ(started->status, 202) << started->body;
  const std::string id = body_of(started)["id"];
  wait_for_evaluation(studio, id, [](const json& s) { return s["status"] != "running"; });
  json first = body_of(client.Get("/api/evaluations/" + id));
  EXPECT_EQ(first["records"].size(), EvaluationJobs::records_per_answer);
  EXPECT_EQ(first["next"], 1000);
  EXPECT_EQ(first["done"], 1200);
  json rest = body_of(client.Get("/api/evaluations/" + id + "?since=1000"));
  EXPECT_EQ(rest["records"].size(), 200U);
  EXPECT_EQ(rest["next"], 1200);

  std::string too_many;
  for (int i = 0; i < 100001; ++i) too_many += "1\n";
  auto refused = client.Post("/api/evaluations", json{{"corpus", too_many}}.dump(), "application/json");
  EXPECT_EQ(refused->status, 400);
  EXPECT_NE(refused->body.find("more than 100000 lines"), std::string::npos) << refused->body;
  auto seed = client.Post("/api/evaluations", R"({"corpus": "{}", "seed": 9000000000})", "application/json");
  EXPECT_EQ(seed->status, 400);
  EXPECT_NE(seed->body.find("seed:"), std::string::npos) << seed->body;
}

TEST_F(StudioApi, EvaluationsSay503WithoutARobot) {
  RunningStudio studio(options_for(world_dir));
  auto res = studio.client().Post("/api/evaluations", R"({"corpus": "{}"})", "application/json");
  EXPECT_EQ(res->status, 503);
}

}  // namespace
}  // namespace errand::studio

namespace errand::studio {
namespace {

void overwrite(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::trunc) << text;
}

TEST_F(StudioApi, RevisionsSurviveARestartAndAChangeMadeMeanwhileCountsAsOne) {
  json loaded_before;
  {
    RunningStudio studio(options_for(world_dir));
    auto client = studio.client();
    json world = body_of(client.Get("/api/world"));
    ASSERT_EQ(put_world(client, world)->status, 200);
    world["revision"] = 2;
    ASSERT_EQ(put_world(client, world)->status, 200);
    loaded_before = body_of(client.Get("/api/world"));
    EXPECT_EQ(loaded_before["revision"], 3);
  }
  {
    RunningStudio restarted(options_for(world_dir));
    auto client = restarted.client();
    EXPECT_EQ(body_of(client.Get("/api/status"))["revision"], 3) << "not back at 1";
  }
  // Edited while no studio ran: the next studio counts it, so a tab from before cannot save over it.
  auto semantic = world_dir / world::semantic_file_name;
  std::string text = read_file(semantic);
  text.replace(text.find("name: kitchen"), 13, "name: scullery");
  overwrite(semantic, text);
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json now = body_of(client.Get("/api/world"));
  EXPECT_EQ(now["revision"], 4);
  EXPECT_EQ(now["rooms"][0]["name"], "scullery");
  EXPECT_EQ(put_world(client, loaded_before)->status, 409);
  EXPECT_NE(read_file(semantic).find("scullery"), std::string::npos);
}

TEST_F(StudioApi, AnEditMadeOutsideIsNoticedAndLoaded) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json tab = body_of(client.Get("/api/world"));
  EXPECT_EQ(body_of(client.Get("/api/status"))["revision"], 1) << "nothing changed yet";
  auto semantic = world_dir / world::semantic_file_name;
  std::string text = read_file(semantic);
  text.replace(text.find("name: kitchen"), 13, "name: scullery");
  overwrite(semantic, text);
  json status = body_of(client.Get("/api/status"));
  EXPECT_EQ(status["revision"], 2);
  EXPECT_FALSE(status.contains("outside_problem"));
  EXPECT_EQ(body_of(client.Get("/api/world"))["rooms"][0]["name"], "scullery");
  tab["rooms"][1]["name"] = "lounge";
  EXPECT_EQ(put_world(client, tab)->status, 409) << "the tab's edit started before the outside one";

  // An outside edit that breaks the file keeps the last good world and says why.
  overwrite(semantic, "rooms: [\n");
  status = body_of(client.Get("/api/status"));
  EXPECT_EQ(status["revision"], 3);
  ASSERT_TRUE(status.contains("outside_problem"));
  EXPECT_NE(status["outside_problem"].get<std::string>().find("semantic.yaml"), std::string::npos) << status;
  EXPECT_EQ(body_of(client.Get("/api/world"))["rooms"][0]["name"], "scullery");
}

TEST_F(StudioApi, WhileTheFolderDoesNotLoadNothingIsSavedOverIt) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  auto semantic = world_dir / world::semantic_file_name;
  overwrite(semantic, "rooms: [\n");  // someone's edit, half done
  json status = body_of(client.Get("/api/status"));
  ASSERT_TRUE(status.contains("outside_problem"));
  json world = body_of(client.Get("/api/world"));  // the last good world, at the new revision
  auto refused = put_world(client, world);
  EXPECT_EQ(refused->status, 409) << refused->body;
  EXPECT_NE(body_of(refused)["error"].get<std::string>().find("does not load"), std::string::npos);
  EXPECT_EQ(read_file(semantic), "rooms: [\n") << "their half-done edit is still theirs";
  // Once the folder loads again, saving works again.
  world::save_world(world_dir, world::World(testing::small_home(), testing::small_grid()));
  json again = body_of(client.Get("/api/world"));
  EXPECT_FALSE(body_of(client.Get("/api/status")).contains("outside_problem"));
  EXPECT_EQ(put_world(client, again)->status, 200);
}

TEST_F(StudioApi, ANewMapFromOutsideIsSeenBeforeASaveAndKept) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json world = body_of(client.Get("/api/world"));
  auto image = world_dir / "map.pgm";
  std::string other = read_file(image);
  other[other.size() - 1] = static_cast<char>(other.back() == '\0' ? 100 : 0);  // map_saver wrote a new map
  // The layers saved at the revision the tab loaded: the new map is seen first, and refused as a change...
  overwrite(image, other);
  EXPECT_EQ(put_world(client, world)->status, 409);
  // ...and a save from the new revision keeps the new map as it is.
  json fresh = body_of(client.Get("/api/world"));
  fresh["rooms"][0]["name"] = "scullery";
  ASSERT_EQ(put_world(client, fresh)->status, 200);
  EXPECT_EQ(read_file(image), other);
}

TEST_F(StudioApi, OtherFilesInTheFolderAreNotEditsOfTheWorld) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  overwrite(world_dir / "semantic.yaml~", "an editor's backup");
  overwrite(world_dir / "notes.txt", "the flat's wifi password");
  EXPECT_EQ(body_of(client.Get("/api/status"))["revision"], 1);
}

TEST_F(StudioApi, PaintedCellsAreSavedIntoTheMapImage) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json world = body_of(client.Get("/api/world"));
  // Close a gap: a wall of three cells, and clear one cell of the bottom wall.
  world["grid_edits"] = json::array({{{"state", "occupied"}, {"cells", {40, 50, 41, 50, 42, 50}}},
                                     {{"state", "free"}, {"cells", {10, 0}}}});
  auto saved = put_world(client, world);
  ASSERT_EQ(saved->status, 200) << saved->body;
  EXPECT_EQ(body_of(saved)["revision"], 2);
  auto grid = world::load_world(world_dir).world.grid();
  EXPECT_EQ(grid.state({41, 50}), world::CellState::occupied);
  EXPECT_EQ(grid.state({10, 0}), world::CellState::free);
  EXPECT_EQ(grid.state({11, 0}), world::CellState::occupied) << "only the painted cell";
  EXPECT_EQ(grid.state({43, 50}), world::CellState::free);
}

TEST_F(StudioApi, BadPaintIsRefusedAndWritesNothing) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  std::string map_before = read_file(world_dir / "map.pgm");
  json world = body_of(client.Get("/api/world"));
  auto refused = [&](const json& edits) {
    json body = world;
    body["grid_edits"] = edits;
    auto result = put_world(client, body);
    EXPECT_EQ(result->status, 400) << edits;
    return body_of(result)["error"].get<std::string>();
  };
  EXPECT_EQ(refused(json::array({{{"state", "occupied"}, {"cells", {200, 0}}}})),
            "grid_edits[0].cells[0]: expected a cell of the 200 x 160 grid");
  EXPECT_EQ(refused(json::array({{{"state", "wall"}, {"cells", {1, 1}}}})),
            "grid_edits[0].state: expected \"free\", \"occupied\" or \"unknown\"");
  EXPECT_EQ(refused(json::array({{{"state", "free"}, {"cells", {1}}}})), "grid_edits[0].cells: expected a list of x, y pairs");
  EXPECT_EQ(refused(json::array({{{"state", "free"}, {"cells", {-1, 2}}}})),
            "grid_edits[0].cells[0]: expected a cell of the 200 x 160 grid");
  EXPECT_EQ(refused(json{{"state", "free"}}), "grid_edits: expected a list of {state, cells}");
  EXPECT_EQ(read_file(world_dir / "map.pgm"), map_before);
  EXPECT_EQ(body_of(client.Get("/api/status"))["revision"], 1);
}

json corners(std::initializer_list<std::pair<double, double>> points) {
  json list = json::array();
  for (auto [x, y] : points) list.push_back({{"x", x}, {"y", y}});
  return list;
}

TEST_F(StudioApi, SuggestsARoomCategoryFromTheFurnitureInIt) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json world = body_of(client.Get("/api/world"));
  EXPECT_EQ(world["suggestions"], json::array()) << "a table says nothing about its room";
  world["rooms"][1]["category"] = "room";
  world["locations"].push_back({{"id", "fridge"}, {"category", "refrigerator"}, {"room", "living_room"},
                                {"footprint", corners({{6, 1}, {7, 1}, {7, 2}, {6, 2}})}});
  json answer = body_of(client.Post("/api/world/validate", world.dump(), "application/json"));
  ASSERT_EQ(answer["suggestions"].size(), 1u) << answer;
  EXPECT_EQ(answer["suggestions"][0]["room"], "living_room");
  EXPECT_EQ(answer["suggestions"][0]["category"], "kitchen");
  EXPECT_EQ(answer["suggestions"][0]["because"], json::array({"fridge"}));
}

TEST_F(StudioApi, MergesRoomsSideBySideAndSplitsARoomInTwo) {
  RunningStudio studio(options_for(world_dir));
  auto client = studio.client();
  json a = corners({{0, 0}, {5, 0}, {5, 8}, {0, 8}});
  json b = corners({{5, 0}, {10, 0}, {10, 8}, {5, 8}});
  auto merged = client.Post("/api/rooms/merge", json{{"a", a}, {"b", b}}.dump(), "application/json");
  ASSERT_EQ(merged->status, 200) << merged->body;
  EXPECT_EQ(body_of(merged)["outline"].size(), 4u);
  auto apart = client.Post("/api/rooms/merge", json{{"a", a}, {"b", corners({{6, 0}, {9, 0}, {9, 3}})}}.dump(),
                           "application/json");
  EXPECT_EQ(apart->status, 422);
  EXPECT_NE(body_of(apart)["error"].get<std::string>().find("share no wall"), std::string::npos);

  json cut = {{"outline", a}, {"from", {{"x", 0}, {"y", 4}}}, {"to", {{"x", 1}, {"y", 4}}}};
  auto split = client.Post("/api/rooms/split", cut.dump(), "application/json");
  ASSERT_EQ(split->status, 200) << split->body;
  json parts = body_of(split);
  EXPECT_EQ(parts["passage"].size(), 2u);
  EXPECT_EQ(parts["left"].size(), 4u);
  cut["from"] = {{"x", 20}, {"y", 0}};
  cut["to"] = {{"x", 20}, {"y", 1}};
  EXPECT_EQ(client.Post("/api/rooms/split", cut.dump(), "application/json")->status, 422);
  EXPECT_EQ(client.Post("/api/rooms/split", json{{"outline", a}}.dump(), "application/json")->status, 400);
  EXPECT_EQ(client.Post("/api/rooms/merge", json{{"a", 3}}.dump(), "application/json")->status, 400);
}

TEST_F(StudioApi, RoomEditsRefuseOutlinesTheGeometryCannotTake) {
  auto options = options_for(world_dir);
  options.max_body_bytes = 1 << 20;  // room for 5 001 corners
  RunningStudio studio(options);
  auto client = studio.client();
  json square = corners({{0, 0}, {5, 0}, {5, 5}, {0, 5}});
  auto merge = [&](const json& a) {
    return client.Post("/api/rooms/merge", json{{"a", a}, {"b", square}}.dump(), "application/json");
  };
  auto crossed = merge(corners({{0, 0}, {5, 5}, {5, 0}, {0, 5}}));  // a bow tie
  EXPECT_EQ(crossed->status, 422);
  EXPECT_NE(body_of(crossed)["error"].get<std::string>().find("crosses itself"), std::string::npos);
  auto far = merge(corners({{0, 0}, {1e308, 0}, {0, 1}}));
  EXPECT_EQ(far->status, 400);
  EXPECT_NE(body_of(far)["error"].get<std::string>().find("a[1]"), std::string::npos) << far->body;
  json many = json::array();
  for (int i = 0; i < 5001; ++i) many.push_back({{"x", i}, {"y", 0}});
  EXPECT_EQ(merge(many)->status, 400);
  json cut = {{"outline", corners({{0, 0}, {5, 5}, {5, 0}, {0, 5}})}, {"from", {{"x", 1}, {"y", 0}}}, {"to", {{"x", 1}, {"y", 1}}}};
  EXPECT_EQ(client.Post("/api/rooms/split", cut.dump(), "application/json")->status, 422);
}

}  // namespace
}  // namespace errand::studio

namespace errand::studio {
namespace {

TEST(FolderRevisionsTest, AWriteRightAfterTheStudiosOwnIsTheirsNotOurs) {
  auto folder = testing::write_small_world("revisions");
  FolderRevisions revisions(folder);
  EXPECT_EQ(revisions.revision(), 1u);
  EXPECT_FALSE(revisions.changed_outside());
  // The studio wrote semantic.yaml (it says what), and it is what the file holds: no outside edit.
  std::string ours = read_file(folder / world::semantic_file_name);
  EXPECT_EQ(revisions.saved(ours), 2u);
  EXPECT_FALSE(revisions.changed_outside());
  // Someone else's write landed between the studio's write and its look: the file is not ours.
  std::ofstream(folder / world::semantic_file_name, std::ios::app) << "# theirs\n";
  EXPECT_EQ(revisions.saved(ours), 3u);
  EXPECT_TRUE(revisions.changed_outside()) << "their write is counted as a change of theirs";
  EXPECT_EQ(revisions.revision(), 4u);
  EXPECT_FALSE(revisions.changed_outside());
}

}  // namespace
}  // namespace errand::studio
