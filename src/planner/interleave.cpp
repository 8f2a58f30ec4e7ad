// Interleaving several commands into one schedule (see interleave.hpp).
#include "errand/planner/interleave.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>

#include "errand/planner/task_rules.hpp"

namespace errand::planner {
namespace {

using language::Frame;

bool uses_hand(const Frame& frame) { return rules_of(frame.task).hand != Hand::none; }
bool picks_up(const Frame& frame) { return rules_of(frame.task).hand == Hand::takes; }

// A run of one command's frames that stays together: the steps between two points where the
// robot may turn to another command. The only such point is right after a grab: the robot holds
// the object until a later step of the same command puts it down, and may do other things on
// the way. Everything else stays together (a find and its grab, a person found and what is done
// with them, a "go to" and what is done there).
struct Block {
  std::size_t command = 0;
  std::size_t first = 0, last = 0;  // frame indexes, inclusive
  bool picks_up = false;            // ends holding an object
  bool puts_down = false;           // starts with the object held by the block before
  bool needs_hand = false;
  // The report to the operator that ends a command ("tell me how many ..."), apart from the
  // observation: it may wait until the robot is back with the operator at the end.
  bool report_only = false;
  bool report_follows = false;  // an observation block whose report is the next block
  std::string entry_room, exit_room;  // empty: wherever the robot is
  std::string entry_place, exit_place;
};

class Rooms {
 public:
  Rooms(const MapView& map, std::string operator_room, PlaceDistance places)
      : map_(map), operator_room_(std::move(operator_room)), places_(std::move(places)) {}

  // The place a frame takes the robot to first ("me" for the operator), or "" when it stays:
  // a guide starts where the person is taken from, a follow where the person is.
  static std::string entry_place_of(const Frame& frame) {
    for (const auto* place : {&frame.from, &frame.at, &frame.on}) {
      if (!place->empty()) return *place;
    }
    if (frame.person && !frame.person->at.empty()) return frame.person->at;
    return exit_place_of(frame);
  }

  // Where a frame leaves the robot: where it takes someone or something, or the operator for a
  // frame that ends telling them what it saw ("tell me how many ..."), unless `reporting` is
  // false (the report is a block of its own).
  static std::string exit_place_of(const Frame& frame, bool reporting = true) {
    if (reporting && tells_the_operator(frame)) return "me";
    for (const auto* place : {&frame.to, &frame.on, &frame.at, &frame.from}) {
      if (!place->empty()) return *place;
    }
    if (frame.to_person) {
      if (frame.to_person->me) return "me";
      if (!frame.to_person->at.empty()) return frame.to_person->at;
    }
    if (frame.person && !frame.person->at.empty()) return frame.person->at;
    return {};
  }

  // Frames whose planning ends with a report to the operator (TaskRules::tells_the_operator).
  static bool tells_the_operator(const Frame& frame) {
    const auto& rules = rules_of(frame.task);
    return rules.tells_the_operator != nullptr && rules.tells_the_operator(frame);
  }

  // The room a place is in ("me": the operator's), or "" when it is not known.
  std::string room_of_place(const std::string& place) const {
    if (place.empty()) return {};
    if (place == "me") return operator_room_;
    auto info = map_.place(place);
    return info ? info->room : std::string{};
  }

  // Travel between the places of two blocks' ends: the distance function's when it knows,
  // else room ranks.
  double between(const std::string& from_place, const std::string& from_room, const std::string& to_place,
                 const std::string& to_room) const {
    if (places_ && !from_place.empty() && !to_place.empty()) {
      if (auto d = places_(from_place, to_place)) return *d;
    }
    return distance(from_room, to_room);
  }

  // Travel between rooms: the rank of `to` among the rooms nearest `from` (0 for the same room).
  double distance(const std::string& from, const std::string& to) const {
    if (from.empty() || to.empty() || from == to) return 0.0;
    auto& ranks = ranks_[from];
    if (ranks.empty()) {
      auto nearest = map_.rooms_nearest_first(from);
      for (std::size_t i = 0; i < nearest.size(); ++i) ranks.emplace(nearest[i], static_cast<double>(i));
    }
    auto found = ranks.find(to);
    return found == ranks.end() ? static_cast<double>(ranks.size() + 1) : found->second;
  }

  const std::string& operator_room() const { return operator_room_; }

 private:
  const MapView& map_;
  std::string operator_room_;
  PlaceDistance places_;
  mutable std::map<std::string, std::map<std::string, double>> ranks_;
};

// "Bring me two cups" is planned as rounds (build_plan expands the frames), and the plan then
// tells every report at once (PlanContext::reports_at_end counts the frames as given): the
// schedule must not count on a report waiting.
bool makes_rounds(const std::vector<std::vector<Frame>>& commands) {
  // As rounds_for_quantities (plan.hpp): only a grab of two or more is repeated.
  for (const auto& frames : commands)
    for (const auto& frame : frames)
      if (picks_up(frame) && frame.quantity >= 2) return true;
  return false;
}

std::vector<std::vector<Block>> split(const std::vector<std::vector<Frame>>& commands, const Rooms& rooms) {
  std::vector<std::vector<Block>> blocks(commands.size());
  for (std::size_t c = 0; c < commands.size(); ++c) {
    const auto& frames = commands[c];
    std::size_t start = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      bool end_here = i + 1 == frames.size() || picks_up(frames[i]);
      if (!end_here) continue;
      Block block;
      block.command = c;
      block.first = start;
      block.last = i;
      block.picks_up = picks_up(frames[i]);
      block.puts_down = !blocks[c].empty() && blocks[c].back().picks_up;
      for (std::size_t f = start; f <= i; ++f) {
        block.needs_hand = block.needs_hand || uses_hand(frames[f]);
        if (block.entry_room.empty()) {
          auto entry = Rooms::entry_place_of(frames[f]);
          if (auto room = rooms.room_of_place(entry); !room.empty()) {
            block.entry_room = room;
            block.entry_place = entry;
          }
        }
        auto exit = Rooms::exit_place_of(frames[f]);
        if (auto room = rooms.room_of_place(exit); !room.empty()) {
          block.exit_room = room;
          block.exit_place = exit;
        }
      }
      const bool ends_command = i + 1 == frames.size();
      if (ends_command && Rooms::tells_the_operator(frames[i]) && commands.size() > 1 && !makes_rounds(commands)) {
        // The observation ends where it looked; its report is a block of its own.
        auto looked = Rooms::exit_place_of(frames[i], false);
        if (auto room = rooms.room_of_place(looked); !room.empty()) {
          block.exit_room = room;
          block.exit_place = looked;
        }
        block.report_follows = true;
        blocks[c].push_back(block);
        Block report;
        report.command = c;
        report.first = report.last = i;
        report.report_only = true;
        report.entry_place = report.exit_place = "me";
        report.entry_room = report.exit_room = rooms.operator_room();
        blocks[c].push_back(report);
      } else {
        blocks[c].push_back(block);
      }
      start = i + 1;
    }
  }
  return blocks;
}

struct Search {
  const std::vector<std::vector<Block>>& blocks;
  const Rooms& rooms;
  std::vector<std::size_t> next;  // per command: its next block
  std::vector<const Block*> current, best;
  double best_cost = std::numeric_limits<double>::infinity();
  std::size_t total = 0;
  bool best_mixed = false;
  // The shortest order that interleaves, which may travel a little more than the best one.
  std::vector<const Block*> best_interleaved;
  double best_interleaved_cost = std::numeric_limits<double>::infinity();
  double bound = std::numeric_limits<double>::infinity();  // no order worth having costs more

  // Some command's blocks are apart: the order interleaves, not only reorders, the commands.
  static bool mixed(const std::vector<const Block*>& order) {
    std::vector<bool> done;
    for (std::size_t i = 0; i < order.size(); ++i) {
      auto c = order[i]->command;
      if (done.size() <= c) done.resize(c + 1, false);
      if (done[c]) return true;
      if (i + 1 < order.size() && order[i + 1]->command != c) done[c] = true;
    }
    return false;
  }

  // True when every command other than `except` has only its report (or nothing) left.
  bool only_reports_left(std::size_t except) const {
    for (std::size_t c = 0; c < blocks.size(); ++c) {
      if (c == except || next[c] == blocks[c].size()) continue;
      if (!blocks[c][next[c]].report_only) return false;
    }
    return true;
  }

  // Tries every order that keeps each command's blocks in order and never picks up a second
  // object (or puts one down for another command) while one is held.
  void run(double cost, const std::string& room, const std::string& place,
           std::optional<std::size_t> holding) {
    if (cost > std::max(best_cost, std::min(best_interleaved_cost, bound))) return;
    if (current.size() == total) {
      // Of orders that travel as little, one that interleaves is preferred: it is what the
      // test rewards, at no cost in time.
      double finished = cost + rooms.between(place, room, "me", rooms.operator_room());
      bool is_mixed = mixed(current);
      if (finished < best_cost || (finished == best_cost && is_mixed && !best_mixed)) {
        best_cost = finished;
        best = current;
        best_mixed = is_mixed;
      }
      if (is_mixed && finished < best_interleaved_cost) {
        best_interleaved_cost = finished;
        best_interleaved = current;
      }
      return;
    }
    for (std::size_t c = 0; c < blocks.size(); ++c) {
      if (next[c] == blocks[c].size()) continue;
      const Block& block = blocks[c][next[c]];
      if (block.report_only && !only_reports_left(c)) {
        // A report waits only until the end: told at once, or when the robot is back anyway.
        if (current.empty() || current.back()->command != c) continue;
      }
      if (holding && *holding != c && block.needs_hand) continue;
      if (holding && *holding == c && !block.puts_down) continue;
      std::optional<std::size_t> after = holding;
      if (block.puts_down) after.reset();
      if (block.picks_up) after = c;
      double step = rooms.between(place, room, block.entry_place, block.entry_room) +
                    rooms.between(block.entry_place, block.entry_room, block.exit_place, block.exit_room);
      bool moves = !block.exit_room.empty();
      ++next[c];
      current.push_back(&block);
      run(cost + step, moves ? block.exit_room : room, moves ? block.exit_place : place, after);
      current.pop_back();
      --next[c];
    }
  }
};

double cost_of(const std::vector<const Block*>& order, const Rooms& rooms) {
  double cost = 0;
  std::string room = rooms.operator_room(), place = "me";
  for (const auto* block : order) {
    cost += rooms.between(place, room, block->entry_place, block->entry_room) +
            rooms.between(block->entry_place, block->entry_room, block->exit_place, block->exit_room);
    if (!block->exit_room.empty()) {
      room = block->exit_room;
      place = block->exit_place;
    }
  }
  return cost + rooms.between(place, room, "me", rooms.operator_room());
}

}  // namespace

Schedule interleave(const std::vector<std::vector<Frame>>& commands, const MapView& map,
                    const std::string& operator_room, const InterleaveOptions& options) {
  Rooms rooms(map, operator_room, options.distance);
  auto blocks = split(commands, rooms);
  std::vector<const Block*> in_order;
  for (const auto& command : blocks)
    for (const auto& block : command) in_order.push_back(&block);

  Schedule schedule;
  schedule.one_after_another_cost = cost_of(in_order, rooms);
  std::vector<const Block*> chosen = in_order;
  schedule.estimated_cost = schedule.one_after_another_cost;
  if (commands.size() < 2) {
    schedule.why = "one command";
  } else if (in_order.size() > options.max_blocks) {
    schedule.why = "too many steps to search for an interleaved order";
  } else {
    Search search{blocks,
                  rooms,
                  std::vector<std::size_t>(blocks.size(), 0),
                  {},
                  {},
                  schedule.one_after_another_cost,
                  in_order.size(),
                  false,
                  {},
                  std::numeric_limits<double>::infinity(),
                  schedule.one_after_another_cost};
    search.run(0.0, operator_room, "me", std::nullopt);
    // An interleaved order that still travels less than the commands one after another is
    // taken over a mere reordering that travels a little less again: sharing the trips is what
    // the GPSR test rewards (the interleaving bonus), as long as it saves travel.
    if (options.prefer_interleaving && !search.best_interleaved.empty() &&
        search.best_interleaved_cost < schedule.one_after_another_cost) {
      search.best = search.best_interleaved;
      search.best_cost = search.best_interleaved_cost;
      search.best_mixed = true;
    }
    // Only a strictly shorter order is worth the change: ties keep the commands as given.
    if (!search.best.empty() && search.best_cost < schedule.one_after_another_cost) {
      chosen = search.best;
      schedule.estimated_cost = search.best_cost;
      schedule.interleaved = search.best_mixed;
      schedule.why =
          search.best_mixed ? "interleaved: saves travel on the map" : "reordered: saves travel on the map";
    } else {
      schedule.why = "no interleaved order saves travel";
    }
  }
  for (std::size_t b = 0; b < chosen.size(); ++b) {
    const Block* block = chosen[b];
    if (block->report_only) continue;  // its frame is in the order already, with the observation
    for (std::size_t f = block->first; f <= block->last; ++f) schedule.order.push_back({block->command, f});
    const bool told_at_once = b + 1 < chosen.size() && chosen[b + 1]->report_only && chosen[b + 1]->command == block->command;
    if (block->report_follows && !told_at_once) schedule.reports_at_end.push_back(schedule.order.size() - 1);
  }
  return schedule;
}

CommandsAtOnce schedule_commands(const std::vector<std::vector<Frame>>& commands, const MapView& map,
                                 const std::string& operator_room, const InterleaveOptions& options) {
  CommandsAtOnce at_once;
  at_once.schedule = interleave(commands, map, operator_room, options);
  at_once.frames = scheduled_frames(at_once.schedule, commands);
  at_once.reports_at_end = at_once.schedule.reports_at_end;
  at_once.order = describe_order(at_once.schedule, commands);
  return at_once;
}

std::vector<Frame> scheduled_frames(const Schedule& schedule,
                                    const std::vector<std::vector<Frame>>& commands) {
  std::vector<Frame> frames;
  frames.reserve(schedule.order.size());
  for (const auto& step : schedule.order) frames.push_back(commands.at(step.command).at(step.frame));
  return frames;
}

std::string describe_order(const Schedule& schedule, const std::vector<std::vector<Frame>>& commands) {
  std::string text;
  for (const auto& step : schedule.order) {
    if (!text.empty()) text += ", ";
    text += std::to_string(step.command + 1) + "." + std::to_string(step.frame + 1) + " " +
            commands.at(step.command).at(step.frame).task;
    const auto at = static_cast<std::size_t>(&step - schedule.order.data());
    if (std::find(schedule.reports_at_end.begin(), schedule.reports_at_end.end(), at) != schedule.reports_at_end.end())
      text += " (told at the end)";
  }
  return text;
}

}  // namespace errand::planner
