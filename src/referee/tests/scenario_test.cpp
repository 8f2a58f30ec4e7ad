// The referee's set-up: what a command names is made true in the ground truth, nothing it asks
// for holds before the robot moves, and the rest of the home is scrambled away from the map.
#include "errand/referee/scenario.hpp"

#include <gtest/gtest.h>

#include "../../sim/tests/test_home.hpp"
#include "errand/frames/json.hpp"
#include "errand/referee/checks.hpp"
#include "errand/referee/scramble.hpp"
#include "referee_testing.hpp"

namespace errand::referee {
namespace {

using language::Frame;
using sim::testing::home_world;

using testing::frames_of;
using testing::quiet;

TEST(Scenario, PutsWhatTheCommandNamesWhereItSays) {
  auto map = home_world();
  auto frames = frames_of(R"([{"task": "grab", "object": "sponge", "from": "table"},
                              {"task": "deliver", "object": "sponge", "to": "me"}])");
  auto scenario = set_up_scenario(map, frames, quiet());
  ASSERT_TRUE(scenario.problem.empty()) << scenario.problem;
  EXPECT_EQ(scenario.truth.object("sponge")->placement.location, "table");
  EXPECT_EQ(map.object("sponge")->placement.location, "cabinet") << "the robot's map stays as annotated";
  ASSERT_EQ(scenario.checks.size(), 2u);
  EXPECT_EQ(scenario.checks[0].kind, CheckKind::object_taken);
  EXPECT_EQ(scenario.checks[1].kind, CheckKind::object_with_person);
  EXPECT_EQ(scenario.checks[1].person.id, "operator");
}

TEST(Scenario, TheRobotDoesNotStartWhereItIsSent) {
  auto map = home_world();
  for (const char* room : {"kitchen", "living room", "bedroom"}) {
    auto scenario = set_up_scenario(
        map, frames_of(("[{\"task\": \"navigate\", \"to\": \"" + std::string(room) + "\"}]").c_str()),
        quiet());
    ASSERT_FALSE(scenario.trivial) << room;
    const auto* start = scenario.truth.room_at(scenario.start_pose.position());
    ASSERT_NE(start, nullptr);
    EXPECT_NE(start->name, room);
  }
}

TEST(Scenario, APersonToBeGuidedIsNotAlreadyThere) {
  auto map = home_world();
  // Bob sits in the bedroom; guiding him to the bedroom must start elsewhere.
  auto scenario = set_up_scenario(
      map, frames_of(R"([{"task": "guide", "person": {"name": "Bob"}, "to": "bedroom"}])"), quiet());
  ASSERT_TRUE(scenario.problem.empty()) << scenario.problem;
  EXPECT_FALSE(scenario.trivial);
  const auto* bob = scenario.truth.person("bob");
  ASSERT_NE(bob, nullptr);
  EXPECT_NE(scenario.truth.room_at(bob->position.position())->id, "bedroom");
}

TEST(Scenario, ACommandThatCannotBeMadeToMatterIsTrivial) {
  auto map = home_world();
  auto frames = frames_of(
      R"([{"task": "guide", "person": {"name": "Bob", "at": "bedroom"}, "from": "bedroom", "to": "bedroom"}])");
  auto scenario = set_up_scenario(map, frames, quiet());
  // Bob must stand in the bedroom and be taken to it: whatever the referee does, it holds.
  EXPECT_TRUE(scenario.trivial ||
              scenario.truth.room_at(scenario.truth.person("bob")->position.position())->id != "bedroom");
}

TEST(Scenario, AnAnswerIsAskedAndItsTrueAnswerChecked) {
  auto map = home_world();
  auto scenario = set_up_scenario(
      map, frames_of(R"([{"task": "answer", "kind": "question", "person": {"name": "Jane"}}])"), quiet());
  ASSERT_EQ(scenario.heard.size(), 1u);
  EXPECT_EQ(scenario.heard.front(), "what is the capital of korea");
  ASSERT_EQ(scenario.checks.size(), 1u);
  EXPECT_EQ(scenario.checks[0].phrases, std::vector<std::string>{"Seoul"});
  EXPECT_EQ(scenario.checks[0].person.id, "jane");
}

// "Where is the sponge?": the true place said to the one who asked; another place, or the right
// place said to someone else, is no answer.
TEST(Scenario, AWhereQuestionIsCheckedAgainstWhereTheThingTrulyIs) {
  auto map = home_world();
  auto scenario = set_up_scenario(
      map,
      frames_of(R"([{"task": "tell_info", "info": "location", "about": {"object": "sponge"}, "to": "me"}])"),
      quiet());
  ASSERT_TRUE(scenario.problem.empty()) << scenario.problem;
  ASSERT_EQ(scenario.checks.size(), 1u);
  const auto& check = scenario.checks[0];
  EXPECT_EQ(check.kind, CheckKind::said_to);
  EXPECT_EQ(check.person.id, "operator");
  auto before = scenario.truth;
  RunRecord record;
  record.before = &before;
  record.after = &scenario.truth;
  record.reach = 1.2;
  const std::string truly = scenario.truth.name_of(scenario.truth.object("sponge")->placement.location);
  record.speech = {{5.0, "The sponge is on the bed", "operator", 1.0}};
  EXPECT_FALSE(judge_check(check, record, 0.0).done) << "a wrong place";
  record.speech = {{5.0, "The sponge is on the " + truly, "jane", 1.0}};
  EXPECT_FALSE(judge_check(check, record, 0.0).done) << "said to someone else";
  record.speech = {{5.0, "The sponge is on the " + truly, "operator", 1.0}};
  EXPECT_TRUE(judge_check(check, record, 0.0).done);
}

// "Is there a sponge on the table?": the referee makes the answer yes or no in the truth, and
// only that answer, said to the one who asked, holds.
TEST(Scenario, APresenceQuestionHasOneTrueAnswer) {
  auto map = home_world();
  int yes = 0, no = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    auto scenario = set_up_scenario(
        map,
        frames_of(
            R"([{"task": "tell_info", "info": "presence", "about": {"object": "sponge", "at": "table"}, "to": "me"}])"),
        quiet(false, seed));
    ASSERT_TRUE(scenario.problem.empty()) << scenario.problem;
    ASSERT_EQ(scenario.checks.size(), 1u);
    const auto& check = scenario.checks[0];
    ASSERT_EQ(check.phrases.size(), 1u);
    bool there = scenario.truth.object("sponge")->placement.location == "table";
    EXPECT_EQ(check.phrases[0], there ? "yes" : "no") << "the answer the truth gives";
    (there ? yes : no) += 1;
    auto before = scenario.truth;
    RunRecord record;
    record.before = &before;
    record.after = &scenario.truth;
    record.speech = {
        {5.0, there ? "No, I did not see any sponge on the table" : "Yes, there is a sponge on the table",
         "operator", 1.0}};
    EXPECT_FALSE(judge_check(check, record, 0.0).done) << "the wrong answer";
    record.speech = {
        {5.0, there ? "Yes, there is a sponge on the table" : "No, I did not see any sponge on the table",
         "operator", 1.0}};
    EXPECT_TRUE(judge_check(check, record, 0.0).done);
  }
  EXPECT_GT(yes, 0);
  EXPECT_GT(no, 0);
}

// "If there is a coke on the table, bring it to me; otherwise bring me the sponge": the referee
// makes the condition true or false; when false no coke stands there, bringing one from
// elsewhere fails, and the sponge must come.
TEST(Scenario, AConditionIsMadeTrueOrFalseAndWhatItGuardsJudgedAccordingly) {
  auto map = home_world();
  const char* command = R"([{"task": "find_object", "object": "coke", "at": "table", "condition": true,
                            "otherwise": [{"task": "grab", "object": "sponge"}, {"task": "deliver", "object": "sponge", "to": "me"}]},
                           {"task": "grab", "object": "coke"}, {"task": "deliver", "object": "coke", "to": "me"}])";
  int held = 0, not_held = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    auto scenario = set_up_scenario(map, frames_of(command), quiet(false, seed));
    ASSERT_TRUE(scenario.problem.empty()) << scenario.problem;
    const bool coke_there = scenario.truth.object("coke")->placement.location == "table";
    const bool any_must_not = std::any_of(scenario.checks.begin(), scenario.checks.end(),
                                          [](const Check& check) { return check.must_not; });
    EXPECT_TRUE(any_must_not) << "what a false condition guards, or the alternative of a true one, must not happen";
    (coke_there ? held : not_held) += 1;
    // A run in which the robot took `object` (or nothing): does some ruled-out check fail?
    auto something_ruled_out_was_done = [&](const std::string& object) {
      auto before = scenario.truth;
      RunRecord record;
      record.before = &before;
      record.after = &scenario.truth;
      if (!object.empty()) {
        sim::SkillRecord grab;
        grab.info.type = "grab";
        grab.started = 10.0;
        grab.ended = 14.0;
        grab.succeeded = true;
        grab.results = {{"object_id", object}};
        record.skills.push_back(grab);
      }
      return std::any_of(scenario.checks.begin(), scenario.checks.end(), [&](const Check& check) {
        return check.must_not && !judge_check(check, record, 0.0).done;
      });
    };
    // The alternative must not be done as well when the coke is there; when it is not, a robot
    // that searched on and brought the coke from elsewhere is judged failed.
    EXPECT_TRUE(something_ruled_out_was_done(coke_there ? "sponge" : "coke"));
    EXPECT_FALSE(something_ruled_out_was_done("")) << "doing nothing of it breaks no rule";
  }
  EXPECT_GT(held, 0);
  EXPECT_GT(not_held, 0);
}

// "Bring me all the drinks from the table": at least two stand there, and every one of them
// must be taken and handed over; one is not all.
TEST(Scenario, AllOfAKindMeansEveryOneThatStandsThere) {
  auto map = home_world();
  auto scenario = set_up_scenario(map, frames_of(R"([{"task": "grab", "category": "drink", "from": "table", "quantity": "all"},
                                                     {"task": "deliver", "category": "drink", "to": "me", "quantity": "all"}])"),
                                  quiet());
  ASSERT_TRUE(scenario.problem.empty()) << scenario.problem;
  int drinks_there = 0;
  for (const auto& object : scenario.truth.semantic().objects) {
    if (object.placement.location == "table" && scenario.truth.category_matches(object.category, "drink")) ++drinks_there;
  }
  EXPECT_GE(drinks_there, 2);
  ASSERT_EQ(scenario.checks.size(), 2u);
  EXPECT_EQ(scenario.checks[0].count, drinks_there) << "the grab: every one";
  EXPECT_EQ(scenario.checks[1].count, drinks_there) << "the deliver: every one";
}

TEST(Scenario, AFrameWithoutCheckSaysWhy) {
  auto map = home_world();
  auto scenario =
      set_up_scenario(map, frames_of(R"([{"task": "deliver", "object": "coke", "to": "table"}])"), quiet());
  ASSERT_EQ(scenario.unchecked.size(), 1u);
  EXPECT_NE(scenario.unchecked[0].find("nothing was taken"), std::string::npos);
}

TEST(Scramble, MovesWhatTheCommandDoesNotNameAndKeepsWhatItDoes) {
  auto map = home_world();
  auto frames = frames_of(R"([{"task": "grab", "object": "coke", "from": "table"}])");
  int moved_or_gone = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto scenario = set_up_scenario(map, frames, quiet(true, seed));
    ASSERT_NE(scenario.truth.object("coke"), nullptr);
    EXPECT_EQ(scenario.truth.object("coke")->placement.location, "table") << "seed " << seed;
    const auto* milk = scenario.truth.object("milk");
    const auto* sponge = scenario.truth.object("sponge");
    moved_or_gone += (milk == nullptr || milk->placement.location != "table") +
                     (sponge == nullptr || sponge->placement.location != "cabinet");
    EXPECT_NE(scenario.truth.person("jane"), nullptr);
  }
  EXPECT_GT(moved_or_gone, 5) << "the map must go stale";
  EXPECT_LT(moved_or_gone, 40) << "not everything moves";
}

TEST(Scramble, PutsNothingOnAPlaceWhoseContentsAreCounted) {
  auto map = home_world();
  auto frames = frames_of(R"([{"task": "count", "what": "objects", "category": "drink", "at": "table"}])");
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    auto scenario = set_up_scenario(map, frames, quiet(true, seed));
    ASSERT_EQ(scenario.checks.size(), 1u);
    std::size_t drinks = 0;
    for (const auto& object : scenario.truth.semantic().objects) {
      drinks +=
          object.placement.location == "table" && scenario.truth.category_matches(object.category, "drink");
    }
    EXPECT_EQ(scenario.checks[0].phrases.front(),
              drinks == 1 ? "there is 1" : "there are " + std::to_string(drinks));
  }
}

}  // namespace
}  // namespace errand::referee
