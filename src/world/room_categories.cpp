#include "errand/world/room_categories.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "errand/knowledge/knowledge_base.hpp"

namespace errand::world {

namespace {

struct Tally {
  double score = 0.0;
  std::vector<std::string> because;
};

// The room categories a location's category usually stands in (its usual places that name a
// descendant of `room`).
std::vector<std::string> usual_rooms(const knowledge::KnowledgeBase& knowledge, const std::string& category) {
  std::vector<std::string> rooms;
  auto id = knowledge.find(category);
  auto room = knowledge.find("room");
  if (!id || !room) return rooms;
  for (const std::string& place : knowledge.usual_places(*id)) {
    auto where = knowledge.find(place);
    if (!where || !knowledge.is_a(*where, *room) || *where == *room) continue;
    std::string name = knowledge.name(*where);
    if (std::find(rooms.begin(), rooms.end(), name) == rooms.end()) rooms.push_back(name);
  }
  return rooms;
}

// Only a room whose category is no kind of room yet ("room", as proposed) gets a suggestion: a
// person who said "laundry" knows better than a washing machine that also stands in bathrooms.
bool says_nothing(const std::string& category) { return category.empty() || category == "room"; }

}  // namespace

std::vector<RoomCategorySuggestion> suggest_room_categories(const World& world) {
  std::vector<RoomCategorySuggestion> suggestions;
  const auto& knowledge = world.knowledge();
  if (!knowledge) return suggestions;
  std::map<std::string, std::map<std::string, Tally>> votes;  // room id -> category -> tally
  for (const Location& location : world.semantic().locations) {
    const Room* room = world.room_of(location.id);
    if (room == nullptr) continue;
    std::vector<std::string> rooms = usual_rooms(*knowledge, location.category);
    for (const std::string& category : rooms) {
      Tally& tally = votes[room->id][category];
      tally.score += 1.0 / static_cast<double>(rooms.size());
      tally.because.push_back(location.id);
    }
  }
  for (auto& [room_id, tallies] : votes) {
    auto best = std::max_element(tallies.begin(), tallies.end(),
                                 [](const auto& a, const auto& b) { return a.second.score < b.second.score; });
    // Shares of 1/3 and 1/6 do not add up exactly: scores this close are a tie.
    bool tie = std::count_if(tallies.begin(), tallies.end(), [&](const auto& t) {
                 return std::abs(t.second.score - best->second.score) < 1e-9;
               }) > 1;
    const Room* room = world.room(room_id);
    if (tie || room == nullptr || !says_nothing(room->category)) continue;
    suggestions.push_back({room_id, best->first, best->second.score, best->second.because});
  }
  return suggestions;
}

}  // namespace errand::world
