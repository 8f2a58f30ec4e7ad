// The 2026 GPSR score sheet (see score_sheet.hpp).
#include "errand/gpsr/score_sheet.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace errand::gpsr {
namespace {

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f s", s);
  return text;
}

void check(const TestOutcome& outcome, const ScoreRules& rules) {
  if (outcome.commands.size() > static_cast<std::size_t>(rules.commands))
    throw std::invalid_argument("a test has " + std::to_string(rules.commands) + " commands, not " +
                                std::to_string(outcome.commands.size()));
  for (std::size_t i = 0; i < outcome.commands.size(); ++i) {
    const auto& command = outcome.commands[i];
    auto which = "command " + std::to_string(i + 1) + ": ";
    if (command.rephrasings < 0 || command.rephrasings > rules.max_rephrasings)
      throw std::invalid_argument(which + std::to_string(command.rephrasings) + " rephrasings (0 to " +
                                  std::to_string(rules.max_rephrasings) + ")");
    if (!(command.share_solved >= 0.0 && command.share_solved <= 1.0))
      throw std::invalid_argument(which + "the share solved must be between 0 and 1");
  }
}

ScoreItem understanding(const CommandOutcome& command, int number, const ScoreRules& rules) {
  ScoreItem item{"understand", number, 0, rules.understand, ""};
  if (!command.understood) {
    item.why = command.why_not_understood.empty() ? "not understood"
                                                  : "not understood: " + command.why_not_understood;
    if (command.rephrasings > 0)
      item.why += " (after " + std::to_string(command.rephrasings) + " rephrasings)";
    return item;
  }
  int penalty = command.rephrasings * rules.rephrasing_penalty +
                (command.custom_operator ? rules.custom_operator_penalty : 0);
  item.points = std::max(0, rules.understand - penalty);
  if (command.rephrasings > 0)
    item.why = std::to_string(command.rephrasings) +
               (command.rephrasings == 1 ? " rephrasing" : " rephrasings") + " asked for (-" +
               std::to_string(command.rephrasings * rules.rephrasing_penalty) + ")";
  if (command.custom_operator)
    item.why += (item.why.empty() ? "" : "; ") + std::string("custom operator (-") +
                std::to_string(rules.custom_operator_penalty) + ")";
  return item;
}

ScoreItem plan(const CommandOutcome& command, int number, const ScoreRules& rules) {
  ScoreItem item{"plan", number, 0, rules.plan, ""};
  if (!command.understood) {
    item.why = "no plan for what the command means";
  } else if (!command.plan_shown) {
    item.why = "no plan shown";
  } else {
    item.points = rules.plan;
  }
  return item;
}

ScoreItem solving(const CommandOutcome& command, int number, const ScoreRules& rules) {
  ScoreItem item{"solve", number, 0, rules.solve, ""};
  item.points = static_cast<int>(std::lround(rules.solve * command.share_solved));
  if (command.share_solved < 1.0) {
    char share[64];
    std::snprintf(share, sizeof share, "%.0f%% of the command done", 100.0 * command.share_solved);
    item.why = share;
    if (!command.why_not_solved.empty()) item.why += ": " + command.why_not_solved;
  }
  return item;
}

ScoreItem interleaving(const TestOutcome& outcome, const ScoreRules& rules) {
  ScoreItem item{"interleave", 0, 0, rules.interleave_bonus, ""};
  bool all_done = outcome.commands.size() == static_cast<std::size_t>(rules.commands);
  for (const auto& command : outcome.commands) all_done = all_done && command.share_solved >= 1.0;
  if (outcome.delivery != Delivery::consecutive) {
    item.why = "the commands were given one by one";
  } else if (!outcome.interleaved) {
    item.why = "the commands were carried out one after another, not interleaved";
  } else if (!(outcome.interleaved_time < outcome.one_by_one_time)) {
    item.why = "interleaving saved no time (" + seconds(outcome.interleaved_time) + " against " +
               seconds(outcome.one_by_one_time) + " one by one)";
  } else if (!all_done) {
    item.why = "not every command was completed";
  } else {
    item.points = rules.interleave_bonus;
  }
  return item;
}

}  // namespace

const char* to_string(Delivery delivery) {
  return delivery == Delivery::consecutive ? "consecutive" : "one_by_one";
}

int max_possible(const ScoreRules& rules) {
  return rules.commands * (rules.understand + rules.plan + rules.solve) + rules.interleave_bonus;
}

ScoreSheet score_test(const TestOutcome& outcome, const ScoreRules& rules) {
  check(outcome, rules);
  ScoreSheet sheet;
  sheet.max_possible = max_possible(rules);
  for (std::size_t i = 0; i < outcome.commands.size(); ++i) {
    const auto& command = outcome.commands[i];
    int number = static_cast<int>(i) + 1;
    sheet.items.push_back(understanding(command, number, rules));
    sheet.items.push_back(plan(command, number, rules));
    sheet.items.push_back(solving(command, number, rules));
    if (command.bypassed_speech)
      sheet.items.push_back({"bypass", number, -rules.bypass_penalty, 0, "speech recognition bypassed"});
  }
  // A command that never came scores nothing on any of its items.
  for (int missing = static_cast<int>(outcome.commands.size()) + 1; missing <= rules.commands; ++missing)
    for (const char* name : {"understand", "plan", "solve"})
      sheet.items.push_back({name, missing, 0,
                             std::string(name) == "understand" ? rules.understand
                             : std::string(name) == "plan"     ? rules.plan
                                                               : rules.solve,
                             "no command"});
  sheet.items.push_back(interleaving(outcome, rules));
  for (const auto& item : sheet.items) sheet.total += item.points;
  return sheet;
}

}  // namespace errand::gpsr
