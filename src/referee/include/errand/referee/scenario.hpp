#pragma once
// A referee's set-up of one command: starting from the home as the robot's map has it, it
// makes what the command names true in the ground truth (the cup is on the table it was said
// to be on, Jane stands in the kitchen), writes down one check per frame, makes sure no check
// holds before the robot moves, and then scrambles the rest of the home so that the map is
// stale (see scramble.hpp). The robot acts on its own understanding; the scenario follows the
// frames the command was meant to have.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/language/frame.hpp"
#include "errand/referee/checks.hpp"
#include "errand/sim/config.hpp"
#include "errand/world/world.hpp"

namespace errand::referee {

struct ScrambleOptions {
  double move_share = 0.5;         // of the objects the command does not name, moved elsewhere
  double usual_place_share = 0.8;  // of those moved, to where the knowledge base says they usually are
  double gone_share = 0.08;        // of the objects the map lists, gone from the home
  int unlisted_objects = 3;        // objects the map does not list, put somewhere
  double people_move_share = 0.7;  // of the people the command does not name, moved
  double named_move_share = 0.3;   // of the objects a command names without a place, moved
};

struct RefereeOptions {
  std::uint64_t seed = 1;
  bool scramble = true;
  ScrambleOptions scrambling{};
  double reach = 1.2;    // the robot's reach (SimConfig::reach)
  sim::SimConfig sim{};  // the robot's clock, team facts and answer set: what a true answer is
};

struct Scenario {
  world::World truth;                  // the ground truth the simulator starts from
  world::Pose2D start_pose;            // where the robot starts (the operator stands before it)
  std::vector<std::string> heard;      // what the robot hears when it listens, in order
  std::vector<Check> checks;           // in frame order
  std::vector<std::string> unchecked;  // frames no check could be made for, and why
  bool trivial = false;                // a check held before the robot moved and could not be undone
  std::string trivial_because;
  std::string problem;                     // not empty: the scenario could not be set up (and why)
  std::vector<std::string> named_objects;  // ids the command is about (left alone by the scramble)
  std::vector<std::string> named_people;
  std::vector<std::string> closed_places;     // places whose contents a check counts or compares
  std::vector<std::string> described_places;  // places where the command describes a person
};

// Sets up one command's scenario from its frames on a copy of `map`.
[[nodiscard]] Scenario set_up_scenario(const world::World& map, const std::vector<language::Frame>& frames,
                                       const RefereeOptions& options);

}  // namespace errand::referee
