#pragma once
// Which kind of room a room is, judged from the furniture placed in it: a proposed `room_1` with
// a refrigerator, a sink and a dishwasher is most likely a kitchen. The knowledge base says where
// each piece of furniture usually stands (`usual_places`, docs/knowledge-format.md); each piece
// in a room votes for the room categories it names, its vote shared among them, so a sink that
// stands in kitchens and bathrooms says less than a refrigerator.

#include <string>
#include <vector>

#include "errand/world/world.hpp"

namespace errand::world {

struct RoomCategorySuggestion {
  std::string room;                   // the room's id
  std::string category;               // the knowledge-base room category suggested
  double score = 0.0;                 // the votes for it (one per piece that names it alone)
  std::vector<std::string> because{}; // the ids of the locations that voted for it
};

// One suggestion per room whose category says nothing yet (`room`, as the segmentation proposes
// them, or none) and whose furniture names a room category; rooms in id order. A room a person
// gave a category keeps it. A tie suggests nothing: the furniture does not tell them apart.
[[nodiscard]] std::vector<RoomCategorySuggestion> suggest_room_categories(const World& world);

}  // namespace errand::world
