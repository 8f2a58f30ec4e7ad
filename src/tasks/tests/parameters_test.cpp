// Declared parameters and the closed reason vocabulary: what a task type declares is what a
// request is checked against, and a wrong value is refused with bad_request and a sentence.

#include "errand/tasks/parameters.hpp"

#include <gtest/gtest.h>

#include "errand/tasks/registry.hpp"
#include "errand/tasks/skill_server.hpp"
#include "test_tasks.hpp"

namespace errand::tasks {
namespace {

using testing::start_request;

// Reads "times" (integer, default 2) and "speed" (number, required) at start.
class DeclaringTask : public Task {
 public:
  static ParameterList provided_parameters() {
    return {{"times", ParameterType::integer, "2", "how often"},
            {"speed", ParameterType::number, "", "metres per second", true},
            {"loud", ParameterType::boolean, "false", "speak up"}};
  }
  long times = 0;
  double speed = 0.0;
  bool loud = false;
  bool read_undeclared = false;

 protected:
  void on_start(const TaskInfo& info, double) override {
    if (info.text == "undeclared") (void)parameter<std::string>("colour");
    auto t = parameter<long>("times");
    if (!t) return fail(t.error());
    times = *t;
    speed = parameter<double>("speed").value_or(-1.0);
    loud = parameter<bool>("loud").value_or(false);
    succeed("done");
  }
  void on_update(double) override {}
};

TaskRegistry declaring_registry() {
  TaskRegistry registry;
  registry.add<DeclaringTask>("declaring");
  return registry;
}

TEST(Reason, EveryReasonHasItsOwnWireStringAndComesBack) {
  for (int code = 0; code <= static_cast<int>(Reason::internal_error); ++code) {
    const auto reason = static_cast<Reason>(code);
    EXPECT_EQ(parse_reason(to_string(reason)), reason) << code;
  }
  EXPECT_EQ(parse_reason("bad_request"), Reason::bad_request);
  EXPECT_EQ(parse_reason("a new string of my own"), std::nullopt);
  EXPECT_EQ(parse_reason("Timeout"), std::nullopt);
}

TEST(ParameterValues, TypedValuesAreReadAndWrongOnesRefusedWithASentence) {
  EXPECT_EQ(parse_integer("times", "3").value(), 3);
  EXPECT_EQ(parse_integer("times", "-4").value(), -4);
  for (const char* wrong : {"", "three", "3x", "3.5", " 3"}) {
    auto value = parse_integer("times", wrong);
    ASSERT_FALSE(value) << wrong;
    EXPECT_EQ(value.error().reason, Reason::bad_request);
    EXPECT_NE(value.error().info.find("'times' must be a whole number"), std::string::npos)
        << value.error().info;
  }
  EXPECT_DOUBLE_EQ(parse_number("x", "1.25").value(), 1.25);
  EXPECT_FALSE(parse_number("x", "nan"));
  EXPECT_FALSE(parse_number("x", "1.2.3"));
  EXPECT_TRUE(parse_boolean("b", "yes").value());
  EXPECT_FALSE(parse_boolean("b", "0").value());
  EXPECT_FALSE(parse_boolean("b", "maybe"));
}

TEST(CheckRequest, RefusesAMissingRequiredOrIllTypedParameterAndPassesAGoodOne) {
  const TaskDeclaration declaration{"declaring", DeclaringTask::provided_parameters()};
  TaskInfo info;
  info.type = "declaring";
  auto missing = check_request(declaration, info);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().reason, Reason::bad_request);
  EXPECT_NE(missing.error().info.find("needs parameter 'speed'"), std::string::npos) << missing.error().info;

  info.parameters = {{"speed", "0.5"}, {"times", "many"}};
  auto ill_typed = check_request(declaration, info);
  ASSERT_FALSE(ill_typed);
  EXPECT_NE(ill_typed.error().info.find("'times' must be a whole number, not 'many'"), std::string::npos);

  info.parameters = {{"speed", "0.5"}, {"timeout", "soon"}};
  EXPECT_FALSE(check_request(declaration, info)) << "the common parameters are checked too";

  info.parameters = {{"speed", "0.5"}, {"times", "4"}, {"hint", "anything"}};
  EXPECT_TRUE(check_request(declaration, info));
}

TEST(DeclaredParameters, ATaskReadsTypedValuesAndDefaults) {
  auto registry = declaring_registry();
  SkillServer server(registry);
  server.handle(start_request(1, "declaring", "", {{"speed", "0.5"}, {"loud", "true"}}), 0.0);
  auto* task = dynamic_cast<DeclaringTask*>(server.task("declaring"));
  ASSERT_NE(task, nullptr);
  EXPECT_EQ(task->outcome(), Status::SUCCESS);
  EXPECT_EQ(task->times, 2);
  EXPECT_DOUBLE_EQ(task->speed, 0.5);
  EXPECT_TRUE(task->loud);
}

TEST(DeclaredParameters, ARequestThatDoesNotFitIsRefusedBeforeTheTaskStarts) {
  auto registry = declaring_registry();
  SkillServer server(registry);
  server.handle(start_request(1, "declaring", "", {{"speed", "fast"}}), 0.0);
  auto* task = dynamic_cast<DeclaringTask*>(server.task("declaring"));
  EXPECT_EQ(task->outcome(), Status::ERROR);
  EXPECT_EQ(task->reason(), Reason::bad_request);
  EXPECT_NE(task->status().info.find("'speed' must be a number, not 'fast'"), std::string::npos);
  EXPECT_EQ(task->times, 0) << "on_start never ran";
}

TEST(DeclaredParameters, ReadingAnUndeclaredParameterIsMisuseNotARefusal) {
  auto registry = declaring_registry();
  SkillServer server(registry);
  EXPECT_THROW(server.handle(start_request(1, "declaring", "undeclared", {{"speed", "1"}}), 0.0), Misuse);
}

TEST(DeclaredParameters, TheServerAnnouncesTheDeclarations) {
  auto registry = declaring_registry();
  registry.add<testing::ScriptedTask>("scripted");
  SkillServer server(registry);
  auto served = server.served_tasks();
  ASSERT_EQ(served.size(), 2u);
  EXPECT_EQ(served[0].type, "declaring");
  ASSERT_NE(served[0].find("times"), nullptr);
  EXPECT_EQ(served[0].find("times")->type, ParameterType::integer);
  EXPECT_NE(served[0].find("timeout"), nullptr) << "every type has the common parameters";
  EXPECT_EQ(served[0].find("colour"), nullptr);
  EXPECT_EQ(find_declaration(served, "scripted"), &served[1]);
  EXPECT_EQ(find_declaration(served, "wave"), nullptr);
}

TEST(Registry, RefusesADeclarationThatContradictsItself) {
  TaskRegistry registry;
  auto factory = [] { return std::unique_ptr<Task>(new DeclaringTask()); };
  EXPECT_THROW(
      registry.add_factory(TaskDeclaration{"a", {{"n", ParameterType::integer, "two", "a count"}}}, factory),
      Misuse);
  EXPECT_THROW(registry.add_factory(
                   TaskDeclaration{
                       "b", {{"n", ParameterType::text, "", "one"}, {"n", ParameterType::text, "", "two"}}},
                   factory),
               Misuse);
  EXPECT_THROW(
      registry.add_factory(TaskDeclaration{"c", {{"timeout", ParameterType::number, "", "mine"}}}, factory),
      Misuse);
  EXPECT_NO_THROW(
      registry.add_factory(TaskDeclaration{"d", {{"n", ParameterType::integer, "2", "a count"}}}, factory));
}

}  // namespace
}  // namespace errand::tasks
