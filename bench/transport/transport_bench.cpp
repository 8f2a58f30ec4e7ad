// StartTask -> TaskStatus round trip: a planner endpoint sends a StartTask, a skill endpoint
// answers it with a TaskStatus, the planner receives it. Over DDS the skill side is another
// process (this program started again with --echo-skills) on loopback; in-process it is the same
// thread. Prints the median and the 99th percentile of the round trip in microseconds.
//
//   ./build/bench/transport/bench_transport
#include <benchmark/benchmark.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "errand/transport/dds/dds_transport.hpp"
#include "errand/transport/in_process.hpp"

extern char** environ;

namespace {

using namespace errand;
using Clock = std::chrono::steady_clock;

constexpr std::uint32_t bench_domain = 90;
constexpr const char* echo_flag = "--echo-skills";

transport::dds::DdsOptions bench_options(const char* ns) {
  transport::dds::DdsOptions options;
  options.domain = bench_domain;
  options.ros_namespace = ns;
  return options;
}

tasks::StartTask start_request(std::uint64_t id) {
  tasks::StartTask request;
  request.request_id = id;
  request.info.type = "navigate";
  request.info.location = "kitchen";
  request.info.parameters = {{"to", "kitchen"}};
  return request;
}

tasks::TaskStatus answer_to(const tasks::StartTask& request) {
  tasks::TaskStatus status;
  status.request_id = request.request_id;
  status.type = request.info.type;
  status.status = tasks::Status::SUCCESS;
  status.state = tasks::State::READY;
  status.info = "arrived";
  status.progress = 1.0;
  return status;
}

// The skill process: answers every StartTask at once, until SIGTERM.
volatile sig_atomic_t echo_running = 1;
int run_echo_skills() {
  std::signal(SIGTERM, [](int) { echo_running = 0; });
  transport::dds::DdsTransport transport(bench_options("bench"));
  auto skills = transport.skill_endpoint();
  skills->announce({"navigate"});
  while (echo_running) {
    for (const auto& request : skills->receive()) {
      if (const auto* start = std::get_if<tasks::StartTask>(&request)) skills->publish(answer_to(*start));
    }
    std::this_thread::yield();
  }
  return 0;
}

void report_percentiles(benchmark::State& state, std::vector<double>& microseconds) {
  if (microseconds.empty()) return;
  std::sort(microseconds.begin(), microseconds.end());
  auto at = [&](double fraction) {
    auto index = static_cast<std::size_t>(fraction * static_cast<double>(microseconds.size() - 1));
    return microseconds[index];
  };
  state.counters["median_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
}

void BM_InProcessRoundTrip(benchmark::State& state) {
  transport::InProcessTransport bus;
  auto planner = bus.planner_endpoint();
  auto skills = bus.skill_endpoint();
  skills->announce({"navigate"});
  std::vector<double> samples;
  std::uint64_t id = 0;
  for (auto _ : state) {
    auto begin = Clock::now();
    planner->send(start_request(++id));
    for (const auto& request : skills->receive()) skills->publish(answer_to(std::get<tasks::StartTask>(request)));
    auto statuses = planner->receive();
    samples.push_back(std::chrono::duration<double, std::micro>(Clock::now() - begin).count());
    if (statuses.size() != 1 || statuses[0].request_id != id) state.SkipWithError("no answer");
  }
  report_percentiles(state, samples);
}
BENCHMARK(BM_InProcessRoundTrip);

void BM_DdsRoundTripBetweenProcesses(benchmark::State& state) {
  char self[4096] = {};
  if (readlink("/proc/self/exe", self, sizeof self - 1) <= 0) {
    state.SkipWithError("cannot find this program to start the skill process");
    return;
  }
  char* arguments[] = {self, const_cast<char*>(echo_flag), nullptr};
  pid_t skill_process = 0;
  if (posix_spawn(&skill_process, self, nullptr, nullptr, arguments, environ) != 0) {
    state.SkipWithError("cannot start the skill process");
    return;
  }
  {
    transport::dds::DdsTransport transport(bench_options("bench"));
    auto planner = transport.planner_endpoint();
    auto deadline = Clock::now() + std::chrono::seconds(20);
    while (planner->served_types().empty() && Clock::now() < deadline) std::this_thread::yield();
    if (planner->served_types().empty()) {
      state.SkipWithError("the skill process did not show up");
    } else {
      std::vector<double> samples;
      std::uint64_t id = 0;
      for (auto _ : state) {
        auto begin = Clock::now();
        planner->send(start_request(++id));
        bool answered = false;
        auto limit = Clock::now() + std::chrono::seconds(5);
        while (!answered && Clock::now() < limit) {
          for (const auto& status : planner->receive()) answered = answered || status.request_id == id;
        }
        samples.push_back(std::chrono::duration<double, std::micro>(Clock::now() - begin).count());
        if (!answered) {
          state.SkipWithError("a StartTask got no answer within 5 s");
          break;
        }
      }
      report_percentiles(state, samples);
    }
  }
  kill(skill_process, SIGTERM);
  int status = 0;
  waitpid(skill_process, &status, 0);
}
BENCHMARK(BM_DdsRoundTripBetweenProcesses)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
  // Loopback only, unless the person running the benchmark chose a configuration.
  if (std::getenv("CYCLONEDDS_URI") == nullptr) {
    std::string uri = std::string("file://") + ERRAND_DDS_LOOPBACK_CONFIG;
    setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  }
  if (argc > 1 && std::strcmp(argv[1], echo_flag) == 0) return run_echo_skills();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
