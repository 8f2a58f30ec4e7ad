#pragma once
// A corpus line's expected frames changed in one slot (object, person, place, category, info),
// the text left as it was: the robot, acting on the text, does what the text says, so a referee
// that judges from `expected` must fail it. Used to test the referee and to measure how often it
// says "no" to a misunderstanding (docs/performance.md).

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/world/world.hpp"

namespace errand::referee {

struct Mutation {
  std::vector<language::Frame> frames;
  std::string slot;  // "object", "person", "place", "category", "info"
  std::string from;
  std::string to;
};

// One slot of one frame changed to another value the world knows; nullopt when the frames have
// no slot that can be changed.
[[nodiscard]] std::optional<Mutation> mutate_one_slot(const std::vector<language::Frame>& frames,
                                                      const world::World& world, std::mt19937_64& random);

}  // namespace errand::referee
