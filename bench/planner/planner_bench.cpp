// Planner overhead per task transition, with a trivial in-process skill side that answers every
// StartTask at once: what is measured is the planner's own work (reading the status, runtime
// verification, starting the next step, events), not the skills'. Goal: at most 10 us.

#include <benchmark/benchmark.h>

#include "errand/planner/task_planner.hpp"
#include "fake_robot.hpp"

namespace {

using errand::language::Frame;
using errand::language::PersonRef;
using namespace errand::planner;

// Answers every request in the same call: StartTask with SUCCESS, CheckTaskStatus with READY.
class InstantSkills final : public errand::transport::PlannerEndpoint {
 public:
  void send(const errand::tasks::TaskRequest& request) override {
    if (const auto* start = std::get_if<errand::tasks::StartTask>(&request)) {
      errand::tasks::TaskStatus status;
      status.request_id = start->request_id;
      status.type = start->info.type;
      status.status = errand::tasks::Status::SUCCESS;
      status.state = errand::tasks::State::READY;
      if (start->info.type == "grab") holding_ = start->info.object.empty() ? "thing" : start->info.object;
      if (start->info.type == "deliver" || start->info.type == "place") holding_.clear();
      status.holding = holding_;
      status.robot_pose.x = 100.0;  // outside every room: no navigation is skipped
      outbox_.push_back(std::move(status));
    } else if (std::holds_alternative<errand::tasks::CheckTaskStatus>(request)) {
      errand::tasks::TaskStatus status;
      status.type = "navigate";
      status.robot_pose.x = 100.0;
      outbox_.push_back(std::move(status));
    }
  }
  std::vector<errand::tasks::TaskStatus> receive() override {
    std::vector<errand::tasks::TaskStatus> out;
    out.swap(outbox_);
    return out;
  }
  std::vector<errand::tasks::TaskType> served_types() const override { return types_; }

 private:
  std::vector<errand::tasks::TaskStatus> outbox_;
  std::vector<errand::tasks::TaskType> types_{"navigate", "grab", "deliver", "find_person", "talk", "place"};
  std::string holding_;
};

std::vector<Frame> long_command(int repeats) {
  std::vector<Frame> frames;
  for (int i = 0; i < repeats; ++i) {
    frames.push_back(Frame{.task = "grab", .object = "plate", .from = i % 2 ? "tv stand" : "counter"});
    frames.push_back(Frame{.task = "deliver", .object = "plate", .to_person = PersonRef{.me = true}});
    frames.push_back(Frame{.task = "talk", .text = "here you are"});
  }
  return frames;
}

// Time per step transition: the whole command divided by the number of steps it ran.
void BM_TaskTransition(benchmark::State& state) {
  errand::planner::testing::FakeMap map;
  InstantSkills skills;
  auto frames = long_command(static_cast<int>(state.range(0)));
  std::size_t steps = 0;
  for (auto _ : state) {
    TaskPlanner planner(skills, map);
    planner.keep_events(false);
    planner.start(frames, PlanContext{}, 0.0);
    double now = 0.0;
    while (!planner.finished()) planner.step(now += 0.1);
    steps += planner.report().steps.size();
    benchmark::DoNotOptimize(planner.report().carried_out);
  }
  state.counters["steps"] = static_cast<double>(steps) / static_cast<double>(state.iterations());
  state.counters["per_transition"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TaskTransition)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);

// Verifying and completing frames into a plan.
void BM_BuildPlan(benchmark::State& state) {
  errand::planner::testing::FakeMap map;
  auto frames = long_command(10);
  PlanContext context;
  context.operator_place = "living room";
  for (auto _ : state) benchmark::DoNotOptimize(build_plan(frames, map, context));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(frames.size()));
}
BENCHMARK(BM_BuildPlan)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
