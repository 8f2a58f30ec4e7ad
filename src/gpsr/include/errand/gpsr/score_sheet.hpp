#pragma once
// The RoboCup@Home 2026 GPSR score sheet (RuleBook, tasks/GPSR.tex and scoresheets/GPSR.tex, as
// of June 2026): what a test of three commands scores, item by item, and why points were lost.
// Pure logic: what happened goes in (understood, rephrasings, plan shown, share solved, how the
// commands were given, the times of the interleaved and the one-by-one schedules), the sheet
// comes out. `errand eval gpsr` fills it from the simulated test (docs/gpsr-test.md).

#include <string>
#include <vector>

namespace errand::gpsr {

// The points of the sheet. Defaults are the 2026 rulebook's; a team may score an older or a local
// variant by changing them.
struct ScoreRules {
  int understand = 80;               // understanding the spoken command
  int rephrasing_penalty = 30;       // per rephrasing the robot asked for
  int custom_operator_penalty = 20;  // the command came from the team's own operator
  int plan = 100;                    // showing a plan for the command
  int solve = 250;                   // solving it; a share of it for part of the command
  int interleave_bonus = 200;        // all three at once, meaningfully interleaved
  int bypass_penalty = 50;           // per command given as text instead of speech
  int max_rephrasings = 3;           // a command is reworded at most this often
  int commands = 3;                  // commands per test
  double time_limit = 420.0;         // seconds (7 minutes)
};

// How the robot asked for its commands.
enum class Delivery { consecutive, one_by_one };
[[nodiscard]] const char* to_string(Delivery delivery);

struct CommandOutcome {
  bool understood = false;       // the robot acted on what the command means
  int rephrasings = 0;           // rephrasings the robot asked for before it understood
  bool custom_operator = false;  // given by the team's own operator
  bool bypassed_speech = false;  // typed in instead of spoken
  bool plan_shown = false;       // the robot repeated the command and showed its plan
  double share_solved = 0.0;     // 0..1: the share of the command's frames the referee found done
  std::string why_not_understood;
  std::string why_not_solved;  // the referee's first failure, when share_solved < 1
};

struct TestOutcome {
  Delivery delivery = Delivery::consecutive;
  std::vector<CommandOutcome> commands;
  bool interleaved = false;       // the robot ran one schedule mixing the commands' steps
  double interleaved_time = 0.0;  // simulated seconds of that schedule
  double one_by_one_time = 0.0;   // simulated seconds of the same commands one after another
};

struct ScoreItem {
  std::string item;  // "understand", "plan", "solve", "bypass", "interleave"
  int command = 0;   // 1-based; 0 for an item of the whole test
  int points = 0;    // what was scored (negative for a penalty)
  int possible = 0;  // the most the item can give (0 for a penalty)
  std::string why;   // why points were lost or a penalty applied; "" when none
};

struct ScoreSheet {
  std::vector<ScoreItem> items;
  int total = 0;
  int max_possible = 0;  // 3 x (understand + plan + solve) + interleave bonus: 1490 in 2026
};

// Scores a test. Throws std::invalid_argument for an outcome the sheet cannot score: more
// commands than the sheet has, a negative or too large number of rephrasings, a share outside
// 0..1.
[[nodiscard]] ScoreSheet score_test(const TestOutcome& outcome, const ScoreRules& rules = {});

// The most a test can score with these rules.
[[nodiscard]] int max_possible(const ScoreRules& rules = {});

}  // namespace errand::gpsr
