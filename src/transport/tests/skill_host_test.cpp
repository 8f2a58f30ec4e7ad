#include "errand/transport/skill_host.hpp"

#include <gtest/gtest.h>

#include "errand/tasks/registry.hpp"
#include "errand/transport/in_process.hpp"

namespace errand::transport {
namespace {

// Says its text in `text.size() / 10` seconds.
class TalkTask : public tasks::Task {
 protected:
  void on_start(const tasks::TaskInfo& info, double now) override {
    if (info.text.empty()) fail(tasks::Reason::bad_request, "nothing to say");
    done_at_ = now + static_cast<double>(info.text.size()) / 10.0;
  }
  void on_update(double now) override {
    if (now >= done_at_) {
      set_result("said", info().text);
      succeed("said it");
    }
  }

 private:
  double done_at_ = 0.0;
};

TEST(SkillHost, PlannerTalksToSkillsThroughTheTransport) {
  tasks::TaskRegistry registry;
  registry.add<TalkTask>("talk");
  tasks::SkillServer server(registry);
  InProcessTransport transport;
  auto planner = transport.planner_endpoint();
  auto skills = transport.skill_endpoint();
  SkillHost host(server, *skills);
  EXPECT_EQ(planner->served_types(), (std::vector<TaskType>{"talk"}));

  tasks::StartTask start;
  start.request_id = 5;
  start.info.type = "talk";
  start.info.text = "hello";
  planner->send(start);
  host.step(0.1);
  auto statuses = planner->receive();
  ASSERT_FALSE(statuses.empty());
  EXPECT_EQ(statuses.front().status, tasks::Status::RUNNING);
  for (double now = 0.2; now < 1.0; now += 0.1) host.step(now);
  statuses = planner->receive();
  ASSERT_FALSE(statuses.empty());
  EXPECT_EQ(statuses.back().request_id, 5u);
  EXPECT_EQ(statuses.back().status, tasks::Status::SUCCESS);
  EXPECT_EQ(tasks::parameter_or(statuses.back().results, "said"), "hello");

  start.request_id = 6;
  start.info.text = "";
  planner->send(start);
  host.step(1.0);
  statuses = planner->receive();
  ASSERT_FALSE(statuses.empty());
  EXPECT_EQ(statuses.back().reason, tasks::Reason::bad_request);

  start.info.type = "dance";
  planner->send(start);
  host.step(1.1);
  statuses = planner->receive();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].reason, tasks::Reason::unknown_task);
}

}  // namespace
}  // namespace errand::transport
