#include <gtest/gtest.h>

#include <algorithm>

#include "errand/report/report.hpp"

namespace {

using errand::report::detect_kind;
using errand::report::Json;
using errand::report::parse_run;
using errand::report::reason_class;
using errand::report::RunKind;
using errand::report::summarize;

bool has_note(const Json& model, const std::string& words) {
  return std::any_of(model["notes"].begin(), model["notes"].end(), [&](const Json& note) {
    return note.get<std::string>().find(words) != std::string::npos;
  });
}

// Today's eval run --json: only id, ok and reason, then a summary.
const char* old_run = R"run({"id":"c1","ok":true,"reason":""}
{"id":"c2","ok":false,"reason":"not understood: no verb"}
{"id":"c3","ok":false,"reason":"reported done, but expected the robot to say the name (Mike)"}
{"id":"c4","ok":false,"reason":"not understood: unknown word 'zorp'"}
{"summary":true,"total":4,"ok":1,"rate":0.25,"faults":"none","seconds":1.5,"by_type":{"navigate":{"ok":1,"total":4}}}
)run";

// The contract's eval run lines (docs: /work/helpers/eval-contract.md).
const char* new_run =
    R"({"id":"a","type":"bring","text":"bring me a cup","ok":true,"reason":"","cause":"","sim_time":10,"oracle_time":8,"frames_done":2,"frames_total":2}
{"id":"b","type":"bring","text":"bring me a plate","ok":false,"reason":"could not find the plate","cause":"not_found","sim_time":30,"oracle_time":9,"frames_done":1,"frames_total":2,"parse":[{"task":"find_object"}],"plan":["find plate"],"events":["looked at the table"],"future_field":1}
{"id":"c","type":"greet","text":"greet Mike","ok":false,"reason":"x","cause":"not_found","sim_time":5,"oracle_time":4}
{"id":"d","type":"greet","text":"greet Anna","ok":true,"reason":"","sim_time":7,"oracle_time":null}
{"summary":true,"total":4,"ok":2,"rate":0.5,"errand_version":"0.2.0","by_type":{}}
)";

TEST(DetectKind, TellsEachEvalCommandApart) {
  EXPECT_EQ(detect_kind(parse_run(old_run, "r")), RunKind::eval_run);
  EXPECT_EQ(detect_kind(parse_run(
                R"({"corpus":"c","total":1,"passed":1,"accuracy":1,"types":{},"failures":[]})", "p")),
            RunKind::eval_parse);
  EXPECT_EQ(
      detect_kind(parse_run(R"({"corpus":"c","voices":{"en-us":{}},"all":{"word_error_rate":0.1}})", "l")),
      RunKind::eval_listen);
  EXPECT_EQ(detect_kind(parse_run(
                "{\"test\":1,\"score\":40,\"items\":{}}\n{\"summary\":true,\"mean\":40,\"p10\":40}\n", "g")),
            RunKind::eval_gpsr);
}

TEST(DetectKind, SaysUnknownForOtherFiles) {
  EXPECT_EQ(detect_kind(parse_run(R"({"name":"cup","weight":0.2})", "x")), RunKind::unknown);
  EXPECT_EQ(detect_kind(parse_run(R"({"id":"no ok field"})", "x")), RunKind::unknown);
  auto model = summarize(parse_run(R"({"name":"cup","weight":0.2})", "x"));
  EXPECT_EQ(model["kind"], "unknown");
  EXPECT_TRUE(has_note(model, "nothing can be shown"));
  EXPECT_TRUE(has_note(model, "name, weight"));
}

TEST(ReasonClass, GroupsReasonsWithoutTheNamesInThem) {
  EXPECT_EQ(reason_class("not understood: unknown word 'zorp'"), "not understood");
  EXPECT_EQ(reason_class("referee could not set the world up: no object 'x' can be put there"),
            "referee could not set the world up");
  EXPECT_EQ(reason_class("reported done, but expected the robot to say the name (Mike)"),
            "reported done, but did not say what was asked");
  EXPECT_EQ(reason_class("reported done, but expected the cup handed to Mike, but nobody holds it"),
            "reported done, but did not hand it over");
  EXPECT_EQ(reason_class("take the cup: failed (the cup is not there)"), "not carried out: failed");
  EXPECT_EQ(reason_class("[2].object: expected \"cup\", got \"mug\""), "wrong object");
  EXPECT_EQ(reason_class("[1].missing 'to' (expected \"kitchen\")"), "missing 'to'");
  EXPECT_EQ(reason_class("expected 3 items, got 2"), "wrong number of task frames");
  EXPECT_EQ(reason_class("anything", "fault:grasp"), "fault:grasp");
  EXPECT_EQ(reason_class(""), "(no reason given)");
  // Different things under one reason are one class; different reasons are not.
  EXPECT_EQ(reason_class("not understood: a"), reason_class("not understood: b"));
  EXPECT_NE(reason_class("not understood: a"),
            reason_class("reported done, but expected the robot to say a"));
}

TEST(SummarizeRun, OldRecordsShowWhatTheyHaveAndSayWhatIsMissing) {
  auto model = summarize(parse_run(old_run, "old.jsonl"));
  EXPECT_EQ(model["kind"], "eval run");
  EXPECT_EQ(model["totals"]["total"], 4);
  EXPECT_EQ(model["totals"]["ok"], 1);
  ASSERT_EQ(model["failures"].size(), 3U);
  ASSERT_EQ(model["reasons"].size(), 2U);
  EXPECT_EQ(model["reasons"][0]["reason"], "not understood");
  EXPECT_EQ(model["reasons"][0]["count"], 2);
  EXPECT_EQ(model["reasons"][0]["failures"], Json::array({0, 2}));
  EXPECT_TRUE(has_note(model, "no \"type\""));
  EXPECT_TRUE(has_note(model, "no \"sim_time\""));
  EXPECT_TRUE(has_note(model, "no \"text\""));
  EXPECT_TRUE(has_note(model, "--details"));
  EXPECT_EQ(model["run"]["faults"], "none");
}

TEST(SummarizeRun, ContractRecordsGiveTypesTimesAndDetails) {
  auto model = summarize(parse_run(new_run, "new.jsonl"));
  ASSERT_EQ(model["types"].size(), 2U);
  const auto& bring = model["types"][0];
  EXPECT_EQ(bring["type"], "bring");
  EXPECT_EQ(bring["ok"], 1);
  EXPECT_EQ(bring["total"], 2);
  EXPECT_DOUBLE_EQ(bring["p50"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(bring["p95"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(bring["oracle_p50"].get<double>(), 8.0);
  EXPECT_TRUE(model["has_oracle"].get<bool>());
  // greet: one oracle time of two.
  EXPECT_DOUBLE_EQ(model["types"][1]["oracle_p95"].get<double>(), 4.0);
  ASSERT_EQ(model["failures"].size(), 2U);
  const auto& failure = model["failures"][0];
  EXPECT_EQ(failure["text"], "bring me a plate");
  EXPECT_EQ(failure["class"], "not_found");
  EXPECT_EQ(failure["plan"], Json::array({"find plate"}));
  EXPECT_EQ(failure["events"], Json::array({"looked at the table"}));
  EXPECT_EQ(failure["parse"][0]["task"], "find_object");
  ASSERT_EQ(model["reasons"].size(), 1U);
  EXPECT_EQ(model["reasons"][0]["count"], 2);
  EXPECT_TRUE(has_note(model, "future_field"));
  EXPECT_FALSE(has_note(model, "no \"type\""));
  EXPECT_FALSE(has_note(model, "no summary"));
  EXPECT_EQ(model["run"]["errand_version"], "0.2.0");
}

TEST(SummarizeRun, TruncatedRunSaysItAndKeepsTheCommandsBefore) {
  std::string text = std::string(new_run).substr(0, std::string(new_run).find("{\"id\":\"c\"") + 20);
  auto model = summarize(parse_run(text, "cut.jsonl"));
  EXPECT_EQ(model["totals"]["total"], 2);
  EXPECT_TRUE(has_note(model, "cut short"));
  EXPECT_TRUE(has_note(model, "no summary line"));
}

TEST(SummarizeRun, SummaryCountingMoreThanTheFileHasIsSaid) {
  auto model = summarize(
      parse_run("{\"id\":\"a\",\"ok\":true}\n{\"summary\":true,\"total\":3,\"by_type\":{}}\n", "x"));
  EXPECT_TRUE(has_note(model, "counts 3 commands but the file has 1"));
}

TEST(SummarizeRun, LongEventLogsAreCut) {
  Json record = {{"id", "a"}, {"ok", false}, {"reason", "x"}, {"events", Json::array()}};
  for (int i = 0; i < 1000; ++i) record["events"].push_back("event " + std::to_string(i));
  auto model = summarize(parse_run(record.dump() + "\n", "x"));
  const auto& events = model["failures"][0]["events"];
  EXPECT_EQ(events.size(), 301U);
  EXPECT_NE(events.back().get<std::string>().find("700 more"), std::string::npos);
}

TEST(SummarizeParse, TypesAndFailuresFromTheReport) {
  auto model = summarize(parse_run(R"({
  "corpus": "dev.jsonl", "total": 3, "passed": 1, "accuracy": 0.3333,
  "types": {"bring": {"total": 2, "passed": 1, "accuracy": 0.5}, "greet": {"total": 1, "passed": 0, "accuracy": 0.0}},
  "failures": [
    {"id": "2", "type": "bring", "text": "bring the cup", "expected": [], "got": [], "why": "[1].object: expected \"cup\", got \"mug\""},
    {"id": "3", "type": "greet", "text": "greet him", "expected": [], "got": [], "why": "not understood: no verb"}]
})",
                                   "parse.json"));
  EXPECT_EQ(model["kind"], "eval parse");
  EXPECT_EQ(model["types"].size(), 2U);
  EXPECT_DOUBLE_EQ(model["types"][0]["rate"].get<double>(), 0.5);
  ASSERT_EQ(model["failures"].size(), 2U);
  EXPECT_EQ(model["failures"][0]["class"], "wrong object");
  EXPECT_EQ(model["reasons"].size(), 2U);
  EXPECT_EQ(model["corpus"], "dev.jsonl");
}

TEST(SummarizeListen, VoicesWithTheirNoiseLevel) {
  auto model = summarize(parse_run(R"({"corpus":"c","noise_db":-45,"voices":{
    "en-gb":{"commands":10,"frames_right":8,"frame_accuracy":0.8,"word_error_rate":0.05},
    "en-us":{"commands":10,"frames_right":9,"frame_accuracy":0.9,"word_error_rate":0.02}},
    "all":{"commands":20,"frames_right":17,"frame_accuracy":0.85,"word_error_rate":0.035},
    "failures":[{"id":"4","voice":"en-gb","text":"go","heard":"no","heard_by":"shapes","ask_back":"","why":"not understood: x"}]})",
                                   "listen.json"));
  EXPECT_EQ(model["kind"], "eval listen");
  ASSERT_EQ(model["voices"].size(), 2U);
  EXPECT_EQ(model["voices"][0]["noise_db"], -45);
  EXPECT_DOUBLE_EQ(model["voices"][1]["word_error_rate"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(model["totals"]["rate"].get<double>(), 0.85);
  ASSERT_EQ(model["failures"].size(), 1U);
  EXPECT_EQ(model["failures"][0]["heard"], "no");
  EXPECT_EQ(model["failures"][0]["words"], Json::array());
  EXPECT_TRUE(model["failures"][0]["shapes_misfit"].is_null());
}

// What decided between acting and asking again: each heard word's confidence, the shapes'
// misfit, how many were heard by the language model and how many requests to refuse were.
TEST(SummarizeListen, WordConfidencesMisfitAndRefusals) {
  auto model = summarize(parse_run(R"({"voices":{"en-us":{"commands":4,"frames_right":2,"frame_accuracy":0.5,
    "heard_by_language_model":3,"to_refuse":2,"refused_or_asked":1,"to_serve":2,"served_accuracy":0.5}},
    "failures":[{"id":"1","voice":"en-us","text":"tell jane","heard":"okay jane","heard_by":"language_model",
      "words":[["okay",0.2],["jane",1.0],"stray",[1,2],["x"]],"shapes_misfit":26.7,"ask_back":"","why":"x"}]})",
                                   "listen.json"));
  ASSERT_EQ(model["voices"].size(), 1U);
  EXPECT_EQ(model["voices"][0]["heard_by_language_model"], 3);
  EXPECT_EQ(model["voices"][0]["to_refuse"], 2);
  EXPECT_EQ(model["voices"][0]["refused_or_asked"], 1);
  EXPECT_EQ(model["voices"][0]["to_serve"], 2);
  EXPECT_DOUBLE_EQ(model["voices"][0]["served_accuracy"].get<double>(), 0.5);
  ASSERT_EQ(model["failures"].size(), 1U);
  // Only [word, confidence] pairs are words.
  EXPECT_EQ(model["failures"][0]["words"], Json::parse(R"([["okay",0.2],["jane",1.0]])"));
  EXPECT_DOUBLE_EQ(model["failures"][0]["shapes_misfit"].get<double>(), 26.7);
  // No misfit is shown for a command the shapes were not heard for (written as 0).
  auto unheard = summarize(
      parse_run(R"({"failures":[{"id":"2","heard_by":"language_model","shapes_misfit":0}]})", "l.json"));
  EXPECT_TRUE(unheard["failures"][0]["shapes_misfit"].is_null());
  // A report from before the language model of what people say counted it as the fallback.
  auto older =
      summarize(parse_run(R"({"voices":{"en-us":{"commands":1,"heard_by_fallback":1}}})", "old.json"));
  EXPECT_EQ(older["voices"][0]["heard_by_language_model"], 1);
}

TEST(SummarizeGpsr, ScoresItemsAndDistribution) {
  auto model = summarize(
      parse_run(R"({"test":1,"score":100,"items":{"understood":50,"done":50},"commands":["a"],"sim_time":60}
{"test":2,"score":20,"items":{"understood":20,"done":0},"commands":["b"],"sim_time":70}
{"test":3,"score":60,"items":{"understood":40,"asked":20},"commands":["c"],"sim_time":80}
{"summary":true,"mean":60,"p10":20,"worst":20,"max_possible":150}
)",
                "gpsr.jsonl"));
  EXPECT_EQ(model["kind"], "eval gpsr");
  EXPECT_EQ(model["tests"].size(), 3U);
  EXPECT_EQ(model["item_names"], Json::array({"understood", "done", "asked"}));
  EXPECT_DOUBLE_EQ(model["scores"]["mean"].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(model["scores"]["worst"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(model["scores"]["best"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(model["scores"]["max_possible"].get<double>(), 150.0);
  EXPECT_FALSE(has_note(model, "no summary"));
}

TEST(SummarizeGpsr, ReadsTheRulebookSheetEvalGpsrWrites) {
  // eval gpsr's own line: the sheet as a list of items per command, the commands as objects.
  auto model = summarize(parse_run(
      R"({"test":1,"score":530,"items":[)"
      R"({"item":"understand","points":80,"possible":80,"command":1},)"
      R"({"item":"solve","points":125,"possible":250,"command":1,"why":"50% of the command done"},)"
      R"({"item":"understand","points":80,"possible":80,"command":2},)"
      R"({"item":"solve","points":250,"possible":250,"command":2},)"
      R"({"item":"bypass","points":-5,"possible":0,"command":2,"why":"speech recognition bypassed"},)"
      R"({"item":"interleave","points":0,"possible":200,"why":"not interleaved"}],)"
      R"("commands":[{"id":"dev-1","text":"bring me a cup"},{"id":"dev-2","text":"greet Jane"}],)"
      R"("order":"1.1 grab, 2.1 greet, 1.2 deliver","interleaved":true})"
      "\n",
      "gpsr.jsonl"));
  ASSERT_EQ(model["tests"].size(), 1U);
  const auto& test = model["tests"][0];
  EXPECT_DOUBLE_EQ(test["items"]["understand"].get<double>(), 160.0);
  EXPECT_DOUBLE_EQ(test["items"]["solve"].get<double>(), 375.0);
  EXPECT_DOUBLE_EQ(test["items"]["bypass"].get<double>(), -5.0);
  EXPECT_EQ(model["item_names"], Json::array({"understand", "solve", "bypass", "interleave"}));
  EXPECT_EQ(test["commands"], Json::array({"bring me a cup", "greet Jane"}));
  EXPECT_EQ(test["order"], "1.1 grab, 2.1 greet, 1.2 deliver");
  EXPECT_EQ(test["interleaved"], true);
  ASSERT_EQ(test["lost"].size(), 3U);  // the full marks of understand and solve are not "lost"
  EXPECT_EQ(test["lost"][0], "command 1 solve 125 of 250: 50% of the command done");
  EXPECT_EQ(test["lost"][1], "command 2 bypass -5: speech recognition bypassed");
  // Ranked: the bonus not claimed (200) before the half-solved command (125) and the penalty (5).
  ASSERT_EQ(model["points_lost"].size(), 3U);
  EXPECT_EQ(model["points_lost"][0]["item"], "interleave");
  EXPECT_EQ(model["points_lost"][1]["item"], "solve");
  EXPECT_DOUBLE_EQ(model["points_lost"][1]["points"].get<double>(), 125.0);
  EXPECT_EQ(model["points_lost"][2]["item"], "bypass");
}

TEST(SummarizeGpsr, WithoutSummaryItIsSaid) {
  auto model =
      summarize(parse_run("{\"test\":1,\"score\":10,\"items\":{}}\n{\"test\":2,\"items\":{}}\n", "g"));
  EXPECT_TRUE(has_note(model, "no summary line"));
  EXPECT_TRUE(has_note(model, "1 tests have no \"score\""));
}

}  // namespace
