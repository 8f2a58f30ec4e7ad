// errand as separate processes over DDS, through the real executable: a planner, skill servers
// and commands on loopback (config/cyclonedds-loopback.xml), each test on a domain of its own.
// Every wait is bounded by the processes' own timeouts (--timeout, --wait) or by a limit after
// which the test fails; nothing measures time.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "errand/voice/audio.hpp"
#include "run_errand.hpp"

namespace {

using errand::testing::run_errand;

void use_loopback_dds() {
  std::string uri = std::string("file://") + ERRAND_SOURCE_DIR + "/config/cyclonedds-loopback.xml";
  ::setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  ::unsetenv("ROS_DOMAIN_ID");
}

// A small home of three rooms in a row, written once per test program: the planner's map and the
// simulated robot's ground truth.
const char* const home_semantic = R"(version: 1
name: dds test home
rooms:
  - id: kitchen
    category: kitchen
    outline: [[0, 0], [4, 0], [4, 3], [0, 3]]
  - id: living_room
    name: living room
    category: living_room
    outline: [[4, 0], [8, 0], [8, 3], [4, 3]]
  - id: bedroom
    category: bedroom
    outline: [[8, 0], [12, 0], [12, 3], [8, 3]]
doors:
  - id: kitchen_door
    rooms: [kitchen, living_room]
    passage: [[4, 1], [4, 2]]
  - id: bedroom_door
    rooms: [living_room, bedroom]
    passage: [[8, 1], [8, 2]]
locations:
  - id: counter
    category: counter
    room: kitchen
    footprint: [[0.2, 0.2], [2, 0.2], [2, 0.8], [0.2, 0.8]]
    placeable: true
    volumes: [on]
  - id: sofa
    category: sofa
    room: living_room
    footprint: [[5, 2.2], [7, 2.2], [7, 2.8], [5, 2.8]]
    placeable: true
    volumes: [on]
  - id: bed
    category: bed
    room: bedroom
    footprint: [[10, 2], [11.8, 2], [11.8, 2.8], [10, 2.8]]
    placeable: true
    volumes: [on]
objects:
  - id: cup_1
    name: cup
    category: mug
    size: [0.08, 0.08, 0.1]
    weight: 0.25
    on: counter
people:
  - id: ann
    name: Ann
    pose: sitting
    position: [6, 1.5]
    at: sofa
)";

std::filesystem::path make_home() {
  namespace fs = std::filesystem;
  fs::path folder = fs::temp_directory_path() / ("errand_dds_home_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  errand::testing::remove_at_exit(folder);
  auto write = [&](const char* name, const std::string& text) {
    std::ofstream out(folder / name, std::ios::binary);
    out << text;
  };
  write("semantic.yaml", home_semantic);
  write("knowledge.yaml", "version: 1\ncategories:\n  - name: mug\n    parents: [grippable_object]\n");
  write("map.yaml",
        "image: map.pgm\nmode: trinary\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  // 12 m x 3 m, free inside, walls on the border.
  const int width = 120, height = 30;
  std::string pgm = "P2\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  for (int row = 0; row < height; ++row) {
    for (int column = 0; column < width; ++column) {
      bool wall = row == 0 || row == height - 1 || column == 0 || column == width - 1;
      pgm += wall ? "0 " : "254 ";
    }
    pgm += "\n";
  }
  write("map.pgm", pgm);
  return folder;
}

const std::filesystem::path& world_dir() {
  static const std::filesystem::path folder = make_home();
  return folder;
}

// An errand process in the background (fork/exec), its output in a log file. The destructor ends
// it (SIGTERM, then SIGKILL) so no test leaves a process behind.
class BackgroundErrand {
 public:
  explicit BackgroundErrand(const std::vector<std::string>& args) {
    static int counter = 0;
    log_ = std::filesystem::temp_directory_path() /
           ("errand_dds_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".log");
    std::vector<std::string> argv_strings{ERRAND_EXECUTABLE};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      int null_in = ::open("/dev/null", O_RDONLY);
      if (fd >= 0) {
        ::dup2(fd, STDOUT_FILENO);
        ::dup2(fd, STDERR_FILENO);
      }
      if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
      std::vector<char*> argv;
      for (auto& arg : argv_strings) argv.push_back(arg.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~BackgroundErrand() {
    stop();
    std::error_code ignored;
    std::filesystem::remove(log_, ignored);
  }
  BackgroundErrand(const BackgroundErrand&) = delete;
  BackgroundErrand& operator=(const BackgroundErrand&) = delete;

  [[nodiscard]] std::string output() const {
    std::ifstream in(log_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  // Waits until the output holds `text`; false when the process ended first or the limit passed.
  bool wait_for_output(const std::string& text, std::chrono::seconds limit = std::chrono::seconds(60)) {
    auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      if (output().find(text) != std::string::npos) return true;
      if (exited()) return output().find(text) != std::string::npos;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  void kill_now() { signal(SIGKILL); }
  void freeze() { signal(SIGSTOP); }
  void resume() { signal(SIGCONT); }

  // The exit code once it has ended by itself (its own --timeout bounds it); -1 if killed.
  int wait() {
    if (pid_ > 0 && !exited_) {
      int status = 0;
      if (::waitpid(pid_, &status, 0) == pid_) record(status);
    }
    return exit_code_;
  }

  // SIGTERM, a grace period, then SIGKILL.
  int stop() {
    if (pid_ <= 0 || exited()) return exit_code_;
    ::kill(pid_, SIGCONT);
    ::kill(pid_, SIGTERM);
    for (int i = 0; i < 500 && !exited(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!exited()) {
      ::kill(pid_, SIGKILL);
      return wait();
    }
    return exit_code_;
  }

 private:
  void signal(int number) {
    if (pid_ > 0 && !exited()) ::kill(pid_, number);
  }
  bool exited() {
    if (pid_ <= 0 || exited_) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) record(status);
    return exited_;
  }
  void record(int status) {
    exited_ = true;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  pid_t pid_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
  std::filesystem::path log_;
};

// The namespace carries this test program's pid: two test runs at once (two build folders, or
// ctest -j) never share a robot even on the same domain.
std::string unique(const std::string& ns) { return ns + "_" + std::to_string(::getpid()); }

std::vector<std::string> dds_args(std::vector<std::string> head, int domain, const std::string& ns) {
  head.insert(head.end(), {"--transport", "dds", "--domain", std::to_string(domain), "--ns", unique(ns)});
  return head;
}

std::vector<std::string> skill_server_args(int domain, const std::string& ns, const std::string& speed,
                                           const std::string& tasks = "") {
  auto args = dds_args({"skill-server"}, domain, ns);
  args.insert(args.end(), {"--sim", "--speed", speed, "--world", world_dir().string()});
  if (!tasks.empty()) args.insert(args.end(), {"--tasks", tasks});
  return args;
}

std::vector<std::string> planner_args(int domain, const std::string& ns) {
  auto args = dds_args({"planner"}, domain, ns);
  args.insert(args.end(), {"--world", world_dir().string()});
  return args;
}

std::vector<std::string> command_args(int domain, const std::string& ns, const std::string& text,
                                      const std::string& timeout = "120") {
  auto args = dds_args({"command"}, domain, ns);
  args.insert(args.end(), {"--timeout", timeout, text});
  return args;
}

class DdsProcesses : public ::testing::Test {
 protected:
  void SetUp() override {
    use_loopback_dds();
    auto check = run_errand({"world", "check", world_dir().string()});
    ASSERT_EQ(check.exit_code, 0) << "the test home is not a valid world:\n" << check.out << check.err;
  }
};

TEST_F(DdsProcesses, ACommandIsCarriedOutBySkillsInAnotherProcess) {
  BackgroundErrand skills(skill_server_args(61, "robot1", "20"));
  BackgroundErrand planner(planner_args(61, "robot1"));
  ASSERT_TRUE(skills.wait_for_output("serving")) << skills.output();
  ASSERT_TRUE(planner.wait_for_output("listening")) << planner.output();
  auto result = run_errand(command_args(61, "robot1", "go to the bedroom and say hello"));
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err << "\n--- planner:\n" << planner.output();
  EXPECT_NE(result.out.find("navigate"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("step done"), std::string::npos) << result.out;
  EXPECT_NE(planner.output().find("go to the bedroom and say hello"), std::string::npos);
  EXPECT_NE(skills.output().find("hello"), std::string::npos) << "the robot in the other process spoke";
}

// Everyday requests (version 2 of the frames) across processes: a condition with what it guards,
// and a where-question the robot answers by going to look.
TEST_F(DdsProcesses, EverydayRequestsAreCarriedOutBySkillsInAnotherProcess) {
  BackgroundErrand skills(skill_server_args(67, "robot1", "20"));
  BackgroundErrand planner(planner_args(67, "robot1"));
  ASSERT_TRUE(skills.wait_for_output("serving")) << skills.output();
  ASSERT_TRUE(planner.wait_for_output("listening")) << planner.output();
  auto bring = run_errand(command_args(67, "robot1", "if you find a cup on the counter, bring it to Ann"));
  EXPECT_EQ(bring.exit_code, 0) << bring.out << bring.err << "\n--- planner:\n" << planner.output();
  EXPECT_NE(bring.out.find("I did everything you asked"), std::string::npos) << bring.out;
  auto where = run_errand(command_args(67, "robot1", "where is Ann?"));
  EXPECT_EQ(where.exit_code, 0) << where.out << where.err << "\n--- planner:\n" << planner.output();
  EXPECT_NE(where.out.find("tell_info"), std::string::npos) << where.out;
  EXPECT_NE(skills.output().find("living room"), std::string::npos) << "the robot said where it found her\n" << skills.output();
  auto look = run_errand(command_args(67, "robot1", "don't go to the bedroom. wait 3 seconds, then tell me what is on the counter"));
  EXPECT_EQ(look.exit_code, 0) << look.out << look.err << "\n--- planner:\n" << planner.output();
  EXPECT_NE(look.out.find("wait"), std::string::npos) << look.out;
  EXPECT_EQ(look.out.find("go to the bedroom"), std::string::npos) << "said not to be done\n" << look.out;
  // The cup went to Ann with the first command: the robot looks twice and finds the counter empty.
  EXPECT_NE(skills.output().find("I see nothing on the counter"), std::string::npos) << skills.output();
}

// Several commands at once (`errand command A B`), as the GPSR test gives them: the planner in
// the other process schedules them as one run, says in which order, and carries out both.
TEST_F(DdsProcesses, SeveralCommandsAtOnceAreScheduledAsOneRun) {
  BackgroundErrand skills(skill_server_args(71, "robot1", "20"));
  BackgroundErrand planner(planner_args(71, "robot1"));
  ASSERT_TRUE(skills.wait_for_output("serving")) << skills.output();
  ASSERT_TRUE(planner.wait_for_output("listening")) << planner.output();
  auto args = command_args(71, "robot1", "tell me how many cups are on the counter");
  args.push_back("go to the bedroom and say hello");
  auto result = run_errand(args);
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err << "\n--- planner:\n" << planner.output();
  EXPECT_NE(planner.output().find("2 commands at once"), std::string::npos) << planner.output();
  EXPECT_NE(result.out.find("1.1 count"), std::string::npos) << "the order is said\n" << result.out;
  EXPECT_NE(result.out.find("I did everything you asked"), std::string::npos) << result.out;
  // The count is told when the robot is back with the operator, after the other command's hello.
  // The skill server's last lines may reach its output after the command has ended: wait for them.
  ASSERT_TRUE(skills.wait_for_output("robot: There is 1 object on the counter")) << skills.output();
  const auto said = skills.output();
  const auto hello = said.find("robot: hello");
  const auto count = said.find("robot: There is 1 object on the counter");
  ASSERT_NE(hello, std::string::npos) << said;
  ASSERT_NE(count, std::string::npos) << said;
  EXPECT_LT(hello, count) << said;
  EXPECT_NE(result.out.find("told at the end"), std::string::npos) << result.out;
  // A line not understood turns the whole request down, naming the line.
  auto refused = command_args(71, "robot1", "go to the bedroom");
  refused.push_back("cook dinner");
  auto turned_down = run_errand(refused);
  EXPECT_NE(turned_down.exit_code, 0);
  EXPECT_NE((turned_down.out + turned_down.err).find("cook dinner"), std::string::npos) << turned_down.out << turned_down.err;
}

// The simulated robot in its own process speaks as in `errand run`: --speak-to writes its lines.
TEST_F(DdsProcesses, TheSkillServerSpeaksItsLinesToAWavFile) {
  auto wav = std::filesystem::temp_directory_path() / ("errand_skill_server_said_" + std::to_string(::getpid()) + ".wav");
  auto args = skill_server_args(69, "robot1", "20");
  args.insert(args.end(), {"--speak-to", wav.string()});
  BackgroundErrand skills(args);
  BackgroundErrand planner(planner_args(69, "robot1"));
  ASSERT_TRUE(skills.wait_for_output("serving")) << skills.output();
  ASSERT_TRUE(planner.wait_for_output("listening")) << planner.output();
  auto result = run_errand(command_args(69, "robot1", "say hello"));
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  ASSERT_TRUE(skills.wait_for_output("hello")) << skills.output();
  auto said = errand::voice::read_wav(wav);
  EXPECT_GT(said.seconds(), 0.3) << "the WAV holds the spoken line";
  std::filesystem::remove(wav);
}

TEST_F(DdsProcesses, ACommandNeedingATaskTypeNobodyServesIsRefused) {
  BackgroundErrand skills(skill_server_args(62, "robot1", "20", "navigate,talk"));
  BackgroundErrand planner(planner_args(62, "robot1"));
  ASSERT_TRUE(skills.wait_for_output("serving navigate, talk")) << skills.output();
  ASSERT_TRUE(planner.wait_for_output("listening")) << planner.output();
  auto result = run_errand(command_args(62, "robot1", "take the cup from the counter and bring it to me"));
  EXPECT_EQ(result.exit_code, 1) << result.out << result.err;
  EXPECT_NE(result.out.find("grab"), std::string::npos) << result.out;
}

TEST_F(DdsProcesses, AKilledSkillServerEndsTheCommandWithAReportAndARestartedOneServesTheNext) {
  auto skills = std::make_unique<BackgroundErrand>(skill_server_args(63, "robot1", "1"));
  BackgroundErrand planner(planner_args(63, "robot1"));
  ASSERT_TRUE(skills->wait_for_output("serving")) << skills->output();
  ASSERT_TRUE(planner.wait_for_output("listening")) << planner.output();
  BackgroundErrand command(command_args(63, "robot1", "go to the bedroom", "120"));
  // Killed while the robot drives (real-time speed: the drive takes several seconds).
  ASSERT_TRUE(command.wait_for_output("step started")) << command.output();
  skills->kill_now();
  EXPECT_EQ(command.wait(), 1) << command.output();
  EXPECT_NE(command.output().find("skill server"), std::string::npos) << command.output();

  skills = std::make_unique<BackgroundErrand>(skill_server_args(63, "robot1", "20"));
  ASSERT_TRUE(skills->wait_for_output("serving")) << skills->output();
  auto next = run_errand(command_args(63, "robot1", "go to the bedroom"));
  EXPECT_EQ(next.exit_code, 0) << next.out << next.err << "\n--- planner:\n" << planner.output();
}

TEST_F(DdsProcesses, AFrozenSkillServerIsNoticedByItsLease) {
  BackgroundErrand skills(skill_server_args(64, "robot1", "1"));
  BackgroundErrand planner(planner_args(64, "robot1"));
  ASSERT_TRUE(skills.wait_for_output("serving")) << skills.output();
  ASSERT_TRUE(planner.wait_for_output("listening")) << planner.output();
  BackgroundErrand command(command_args(64, "robot1", "go to the bedroom", "120"));
  ASSERT_TRUE(command.wait_for_output("step started")) << command.output();
  skills.freeze();
  EXPECT_EQ(command.wait(), 1) << command.output();
  EXPECT_NE(command.output().find("skill server"), std::string::npos) << command.output();
  skills.resume();
}

TEST_F(DdsProcesses, ARestartedPlannerStopsWhatItsPreviousRunLeftAndSaysSo) {
  BackgroundErrand skills(skill_server_args(65, "robot1", "1"));
  auto planner = std::make_unique<BackgroundErrand>(planner_args(65, "robot1"));
  ASSERT_TRUE(skills.wait_for_output("serving")) << skills.output();
  ASSERT_TRUE(planner->wait_for_output("listening")) << planner->output();
  BackgroundErrand command(command_args(65, "robot1", "go to the bedroom", "120"));
  ASSERT_TRUE(command.wait_for_output("step started")) << command.output();
  planner->kill_now();
  EXPECT_EQ(command.wait(), 1) << command.output();
  EXPECT_NE(command.output().find("planner"), std::string::npos) << command.output();

  planner = std::make_unique<BackgroundErrand>(planner_args(65, "robot1"));
  EXPECT_TRUE(planner->wait_for_output("left running")) << planner->output();
}

TEST_F(DdsProcesses, TwoRobotsTakeTheirOwnCommandsAtOnce) {
  BackgroundErrand skills1(skill_server_args(66, "robot1", "20"));
  BackgroundErrand skills2(skill_server_args(66, "robot2", "20"));
  BackgroundErrand planner1(planner_args(66, "robot1"));
  BackgroundErrand planner2(planner_args(66, "robot2"));
  for (auto* process : {&skills1, &skills2}) ASSERT_TRUE(process->wait_for_output("serving")) << process->output();
  for (auto* process : {&planner1, &planner2}) ASSERT_TRUE(process->wait_for_output("listening")) << process->output();
  BackgroundErrand command1(command_args(66, "robot1", "go to the bedroom"));
  BackgroundErrand command2(command_args(66, "robot2", "go to the living room"));
  EXPECT_EQ(command1.wait(), 0) << command1.output();
  EXPECT_EQ(command2.wait(), 0) << command2.output();
  EXPECT_NE(planner1.output().find("go to the bedroom"), std::string::npos);
  EXPECT_EQ(planner1.output().find("go to the living room"), std::string::npos) << "robot2's command reached robot1";
  EXPECT_NE(planner2.output().find("go to the living room"), std::string::npos);
  EXPECT_EQ(planner2.output().find("go to the bedroom"), std::string::npos) << "robot1's command reached robot2";
}

TEST(DdsCommandLine, ACommandWithoutAPlannerEndsWithExit1) {
  use_loopback_dds();
  auto result = run_errand({"command", "--transport", "dds", "--domain", "67", "--ns", unique("nobody"), "--wait", "1",
                            "go to the kitchen"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("no errand planner answers on namespace '" + unique("nobody") + "'"), std::string::npos) << result.err;
}

TEST(DdsCommandLine, BadNamespacesAndTransportsAreUsageErrors) {
  use_loopback_dds();
  auto bad_namespace = run_errand({"command", "--transport", "dds", "--domain", "68", "--ns", "robot 1", "hello"});
  EXPECT_EQ(bad_namespace.exit_code, 2);
  EXPECT_NE(bad_namespace.err.find("'robot 1'"), std::string::npos) << bad_namespace.err;
  auto bad_transport = run_errand({"command", "--transport", "carrier-pigeon", "--ns", "robot1", "hello"});
  EXPECT_EQ(bad_transport.exit_code, 2);
  auto no_sim = run_errand({"skill-server", "--transport", "dds", "--domain", "68", "--ns", "robot1"});
  EXPECT_EQ(no_sim.exit_code, 2);
  EXPECT_NE(no_sim.err.find("docs/skill-server.md"), std::string::npos) << no_sim.err;
}

}  // namespace
