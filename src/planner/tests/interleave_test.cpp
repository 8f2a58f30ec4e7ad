// Interleaving several commands: it keeps each command's order, never carries two things, takes
// the way that saves travel, and says no when nothing is saved.
#include "errand/planner/interleave.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "fake_robot.hpp"

namespace errand::planner::testing {
namespace {

using language::Frame;
using language::PersonRef;

Frame grab(std::string object, std::string from) {
  return Frame{.task = "grab", .object = object, .from = from};
}
Frame deliver_to_me(std::string object) {
  return Frame{.task = "deliver", .object = object, .to_person = PersonRef{.me = true}};
}
Frame find_person(std::string name, std::string at) {
  return Frame{.task = "find_person", .person = PersonRef{.name = name, .at = at}};
}
Frame talk(std::string topic) { return Frame{.task = "talk", .topic = topic}; }

// True when every command's frames come in their own order and each frame exactly once.
bool keeps_each_order(const Schedule& schedule, const std::vector<std::vector<Frame>>& commands) {
  std::vector<std::size_t> next(commands.size(), 0);
  for (const auto& step : schedule.order) {
    if (step.frame != next[step.command]) return false;
    ++next[step.command];
  }
  for (std::size_t c = 0; c < commands.size(); ++c)
    if (next[c] != commands[c].size()) return false;
  return true;
}

// True when no second object is picked up before the first is put down.
bool one_hand(const std::vector<Frame>& frames) {
  bool holding = false;
  for (const auto& frame : frames) {
    if (frame.task == "grab") {
      if (holding) return false;
      holding = true;
    }
    if (frame.task == "deliver" || frame.task == "place") holding = false;
  }
  return true;
}

TEST(Interleave, DoesWhatIsOnTheWayWhileCarrying) {
  FakeMap map;
  // The operator is in the living room; the cola and Robin are in the kitchen.
  std::vector<std::vector<Frame>> commands{{grab("cola", "cabinet"), deliver_to_me("cola")},
                                           {find_person("robin", "kitchen"), talk("time")}};
  auto schedule = interleave(commands, map, "living room");
  EXPECT_TRUE(schedule.interleaved) << schedule.why;
  EXPECT_LT(schedule.estimated_cost, schedule.one_after_another_cost);
  EXPECT_TRUE(keeps_each_order(schedule, commands));
  auto frames = scheduled_frames(schedule, commands);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[0].task, "grab");
  EXPECT_EQ(frames[1].task, "find_person");
  EXPECT_EQ(frames[2].task, "talk");
  EXPECT_EQ(frames[3].task, "deliver") << "the cola is delivered only afterwards";
  EXPECT_EQ(describe_order(schedule, commands), "1.1 grab, 2.1 find_person, 2.2 talk, 1.2 deliver");
}

Frame count_on(std::string category, std::string at) {
  Frame frame;
  frame.task = "count";
  frame.what = "objects";
  frame.category = std::move(category);
  frame.at = std::move(at);
  return frame;
}

TEST(Interleave, TellsWhatItCountedWhenBackWithTheOperatorWhenThatSavesATrip) {
  FakeMap map;
  // The operator is in the living room; the bed is in the bedroom, the office beyond it.
  std::vector<std::vector<Frame>> commands{{count_on("dish", "bed")}, {find_person("jane", "office"), talk("time")}};
  auto schedule = interleave(commands, map, "living room");
  EXPECT_TRUE(schedule.interleaved) << schedule.why;
  EXPECT_LT(schedule.estimated_cost, schedule.one_after_another_cost);
  EXPECT_TRUE(keeps_each_order(schedule, commands));
  EXPECT_EQ(schedule.reports_at_end, (std::vector<std::size_t>{0}));
  EXPECT_EQ(describe_order(schedule, commands), "1.1 count (told at the end), 2.1 find_person, 2.2 talk");
}

TEST(Interleave, TellsWhatItCountedAtOnceWhenWaitingSavesNothing) {
  FakeMap map;
  // Jane is in the living room with the operator: telling first costs nothing.
  std::vector<std::vector<Frame>> commands{{count_on("drink", "counter")}, {find_person("jane", "living room"), talk("time")}};
  auto schedule = interleave(commands, map, "living room");
  EXPECT_FALSE(schedule.interleaved) << schedule.why;
  EXPECT_TRUE(schedule.reports_at_end.empty());
  EXPECT_EQ(describe_order(schedule, commands), "1.1 count, 2.1 find_person, 2.2 talk");
}

// "Bring me two cups" is planned as rounds, and the plan then tells every report at once: the
// schedule does not count on a report waiting.
TEST(Interleave, NoReportWaitsWhenAQuantityMakesRounds) {
  FakeMap map;
  Frame two_colas = grab("cola", "cabinet");
  two_colas.quantity = 2;
  Frame deliver_two = deliver_to_me("cola");
  deliver_two.quantity = 2;
  std::vector<std::vector<Frame>> commands{{count_on("dish", "bed")}, {find_person("jane", "office"), talk("time")},
                                           {two_colas, deliver_two}};
  auto schedule = interleave(commands, map, "living room");
  EXPECT_TRUE(schedule.reports_at_end.empty()) << describe_order(schedule, commands);
  EXPECT_TRUE(keeps_each_order(schedule, commands));
}

TEST(Interleave, NeverCarriesTwoThings) {
  FakeMap map;
  std::vector<std::vector<Frame>> commands{{grab("cola", "cabinet"), deliver_to_me("cola")},
                                           {grab("plate", "bed"), deliver_to_me("plate")},
                                           {find_person("robin", "bedroom"), talk("time")}};
  auto schedule = interleave(commands, map, "living room");
  EXPECT_TRUE(keeps_each_order(schedule, commands));
  EXPECT_TRUE(one_hand(scheduled_frames(schedule, commands)));
}

TEST(Interleave, SaysNoWhenNothingIsSaved) {
  FakeMap map;
  // Everything happens in the operator's room: no order saves travel.
  std::vector<std::vector<Frame>> commands{{grab("plate", "tv stand"), deliver_to_me("plate")},
                                           {find_person("jane", "sofa"), talk("time")}};
  auto schedule = interleave(commands, map, "living room");
  EXPECT_FALSE(schedule.interleaved);
  EXPECT_EQ(schedule.why, "no interleaved order saves travel");
  EXPECT_EQ(describe_order(schedule, commands), "1.1 grab, 1.2 deliver, 2.1 find_person, 2.2 talk")
      << "the commands in the order given";
}

TEST(Interleave, SaysNoWhenAlreadyInTheBestOrder) {
  FakeMap map;
  // Robin's command first, then the fetch: interleaving would not shorten the way.
  std::vector<std::vector<Frame>> commands{{find_person("robin", "bedroom"), talk("time")},
                                           {find_person("jane", "sofa"), talk("date")}};
  auto schedule = interleave(commands, map, "living room");
  EXPECT_FALSE(schedule.interleaved) << "person commands stay whole: " << describe_order(schedule, commands);
}

TEST(Interleave, OneCommandIsNotInterleaved) {
  FakeMap map;
  std::vector<std::vector<Frame>> commands{{grab("cola", "cabinet"), deliver_to_me("cola")}};
  auto schedule = interleave(commands, map, "living room");
  EXPECT_FALSE(schedule.interleaved);
  EXPECT_EQ(schedule.order.size(), 2u);
}

TEST(Interleave, TooManyStepsRunInTheOrderGiven) {
  FakeMap map;
  std::vector<std::vector<Frame>> commands{{grab("cola", "cabinet"), deliver_to_me("cola")},
                                           {find_person("robin", "bedroom"), talk("time")}};
  InterleaveOptions options;
  options.max_blocks = 2;
  auto schedule = interleave(commands, map, "living room", options);
  EXPECT_FALSE(schedule.interleaved);
  EXPECT_TRUE(keeps_each_order(schedule, commands));
}

TEST(Interleave, ThePersonFoundStaysWithWhatIsDoneWithThem) {
  FakeMap map;
  std::vector<std::vector<Frame>> commands{{find_person("robin", "bedroom"), talk("time")},
                                           {grab("cola", "cabinet"), deliver_to_me("cola")}};
  auto schedule = interleave(commands, map, "living room");
  auto frames = scheduled_frames(schedule, commands);
  for (std::size_t i = 0; i + 1 < frames.size(); ++i)
    if (frames[i].task == "find_person") {
      EXPECT_EQ(frames[i + 1].task, "talk");
    }
}

// Places on a line, in metres: the FakeMap's x coordinates, the operator on the sofa.
std::optional<double> metres(const std::string& from, const std::string& to) {
  static const std::map<std::string, double> x{
      {"me", 1},        {"sofa", 1}, {"tv stand", 4},   {"living room", 2.5}, {"cabinet", 6},  {"counter", 8},
      {"kitchen", 7.5}, {"bed", 12}, {"bedroom", 12.5}, {"desk", 17},         {"office", 17.5}};
  auto a = x.find(from), b = x.find(to);
  if (a == x.end() || b == x.end()) return std::nullopt;
  return std::abs(a->second - b->second);
}

TEST(Interleave, MetresDecideWhereRoomRanksTie) {
  FakeMap map;
  // The cola on the cabinet, Robin by the counter further in: in room ranks every order ties,
  // in metres talking to Robin while carrying the cola saves the walk back and forth.
  std::vector<std::vector<Frame>> commands{{grab("cola", "cabinet"), deliver_to_me("cola")},
                                           {find_person("robin", "counter"), talk("time")}};
  InterleaveOptions options;
  options.distance = metres;
  auto schedule = interleave(commands, map, "living room", options);
  EXPECT_TRUE(schedule.interleaved) << schedule.why;
  EXPECT_EQ(describe_order(schedule, commands), "1.1 grab, 2.1 find_person, 2.2 talk, 1.2 deliver");
  EXPECT_NEAR(schedule.one_after_another_cost, 5 + 5 + 7 + 7, 1e-9);
  EXPECT_NEAR(schedule.estimated_cost, 5 + 2 + 7, 1e-9);
}

TEST(Interleave, MetresSayNoWhenTheDetourIsLonger) {
  FakeMap map;
  // The plate on the far desk, Jane on the sofa by the operator: talking to Jane on the way back
  // with the plate saves nothing over handing the plate over first.
  std::vector<std::vector<Frame>> commands{{grab("plate", "desk"), deliver_to_me("plate")},
                                           {find_person("jane", "sofa"), talk("time")}};
  InterleaveOptions options;
  options.distance = metres;
  auto schedule = interleave(commands, map, "living room", options);
  EXPECT_FALSE(schedule.interleaved) << describe_order(schedule, commands);
}

// Travel that is not the same both ways (one-way doors, a slope): from the sofa to the counter
// is short, from the counter back is long.
std::optional<double> one_way(const std::string& from, const std::string& to) {
  static const std::map<std::pair<std::string, std::string>, double> d{
      {{"me", "cabinet"}, 5}, {{"cabinet", "counter"}, 3}, {{"counter", "me"}, 4},
      {{"me", "counter"}, 1}, {{"counter", "cabinet"}, 1}, {{"cabinet", "me"}, 5}};
  if (from == to) return 0.0;
  auto found = d.find({from, to});
  if (found == d.end()) return std::nullopt;
  return found->second;
}

TEST(Interleave, PrefersAnInterleavedOrderThatStillSavesTravelOverAMereReordering) {
  FakeMap map;
  std::vector<std::vector<Frame>> commands{{grab("cola", "cabinet"), deliver_to_me("cola")},
                                           {find_person("robin", "counter"), talk("time")}};
  InterleaveOptions options;
  options.distance = one_way;
  auto schedule = interleave(commands, map, "living room", options);
  EXPECT_NEAR(schedule.one_after_another_cost, 5 + 5 + 1 + 4, 1e-9);
  EXPECT_TRUE(schedule.interleaved) << schedule.why;
  EXPECT_EQ(describe_order(schedule, commands), "1.1 grab, 2.1 find_person, 2.2 talk, 1.2 deliver");
  EXPECT_NEAR(schedule.estimated_cost, 5 + 3 + 4, 1e-9) << "more than Robin first (7), less than one by one (15)";
  options.prefer_interleaving = false;
  auto shortest = interleave(commands, map, "living room", options);
  EXPECT_FALSE(shortest.interleaved);
  EXPECT_EQ(describe_order(shortest, commands), "2.1 find_person, 2.2 talk, 1.1 grab, 1.2 deliver");
  EXPECT_NEAR(shortest.estimated_cost, 1 + 1 + 5, 1e-9);
}

}  // namespace
}  // namespace errand::planner::testing
