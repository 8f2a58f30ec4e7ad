// Cost of the task contract itself: one task run through the state machine (StartTask ->
// status -> cleanup -> READY), directly on a skill server and as a round trip through the
// in-process transport, and a CheckTaskStatus answered by every served task.

#include <benchmark/benchmark.h>

#include "errand/tasks/registry.hpp"
#include "errand/tasks/skill_server.hpp"
#include "errand/transport/in_process.hpp"
#include "errand/transport/skill_host.hpp"

namespace {

using namespace errand;

// Succeeds on its first update, like a skill whose work is already done.
class InstantTask : public tasks::Task {
 protected:
  void on_start(const tasks::TaskInfo&, double) override {}
  void on_update(double) override {
    set_result("answer", "42");
    succeed("done");
  }
};

tasks::TaskRegistry registry_of(int types) {
  tasks::TaskRegistry registry;
  for (int i = 0; i < types; ++i) registry.add<InstantTask>("task_" + std::to_string(i));
  return registry;
}

tasks::StartTask start_request(std::uint64_t id) {
  tasks::StartTask start;
  start.request_id = id;
  start.info.type = "task_0";
  start.info.location = "kitchen";
  start.info.object = "cup";
  start.info.parameters = {{"to", "me"}};
  return start;
}

void BM_StateMachineRun(benchmark::State& state) {
  auto registry = registry_of(18);
  tasks::SkillServer server(registry);
  std::uint64_t id = 0;
  double now = 0.0;
  for (auto _ : state) {
    server.handle(start_request(++id), now);
    now += 0.1;
    server.update(now);
    auto statuses = server.take_statuses();
    if (statuses.back().state != tasks::State::READY) state.SkipWithError("the run did not end READY");
    benchmark::DoNotOptimize(statuses);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StateMachineRun);

void BM_TransportRoundTrip(benchmark::State& state) {
  auto registry = registry_of(18);
  tasks::SkillServer server(registry);
  transport::InProcessTransport bus;
  auto planner = bus.planner_endpoint();
  auto skills = bus.skill_endpoint();
  transport::SkillHost host(server, *skills);
  std::uint64_t id = 0;
  double now = 0.0;
  for (auto _ : state) {
    planner->send(start_request(++id));
    now += 0.1;
    host.step(now);
    auto statuses = planner->receive();
    if (statuses.empty() || statuses.back().status != tasks::Status::SUCCESS) state.SkipWithError("no success");
    benchmark::DoNotOptimize(statuses);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TransportRoundTrip);

void BM_CheckStatusOfEveryTask(benchmark::State& state) {
  auto registry = registry_of(static_cast<int>(state.range(0)));
  tasks::SkillServer server(registry);
  for (auto _ : state) {
    server.handle(tasks::CheckTaskStatus{});
    auto statuses = server.take_statuses();
    benchmark::DoNotOptimize(statuses);
  }
}
BENCHMARK(BM_CheckStatusOfEveryTask)->Arg(18)->Arg(100);

}  // namespace

BENCHMARK_MAIN();
