#include <gtest/gtest.h>

#include "errand/world/room_categories.hpp"
#include "test_support.hpp"

namespace errand::world {
namespace {

// One proposed room of 6 x 4 m with the furniture given (category, x of its 0.6 m square).
World furnished(const std::string& room_category, std::vector<std::pair<std::string, double>> furniture) {
  SemanticMap map;
  map.rooms.push_back({.id = "room_1", .name = "room 1", .category = room_category,
                       .outline = {{0, 0}, {6, 0}, {6, 4}, {0, 4}}, .proposed = true});
  for (std::size_t i = 0; i < furniture.size(); ++i) {
    auto [category, x] = furniture[i];
    map.locations.push_back({.id = category + "_" + std::to_string(i), .name = category, .category = category,
                             .footprint = {{x, 1}, {x + 0.6, 1}, {x + 0.6, 1.6}, {x, 1.6}}});
  }
  return World(std::move(map), {}, testing::test_knowledge());
}

TEST(RoomCategories, KitchenFurnitureSuggestsAKitchen) {
  auto suggestions = suggest_room_categories(furnished("room", {{"refrigerator", 0.5}, {"sink", 2}, {"dishwasher", 4}}));
  ASSERT_EQ(suggestions.size(), 1u);
  EXPECT_EQ(suggestions[0].room, "room_1");
  EXPECT_EQ(suggestions[0].category, "kitchen");
  EXPECT_DOUBLE_EQ(suggestions[0].score, 2.5) << "the sink's vote is shared with bathrooms";
  EXPECT_EQ(suggestions[0].because.size(), 3u);
}

TEST(RoomCategories, NoSuggestionWhenTheRoomIsAlreadyThatOrTheFurnitureCannotTell) {
  EXPECT_TRUE(suggest_room_categories(furnished("kitchen", {{"refrigerator", 0.5}})).empty());
  EXPECT_TRUE(suggest_room_categories(furnished("bedroom", {{"refrigerator", 0.5}})).empty())
      << "a person who said bedroom knows better than a fridge in it";
  EXPECT_TRUE(suggest_room_categories(furnished("room", {{"refrigerator", 0.5}, {"sofa", 3}})).empty()) << "a tie";
  EXPECT_TRUE(suggest_room_categories(furnished("room", {})).empty());
  // A sofa is living-room furniture: the suggestion follows the furniture, not a default.
  auto living = suggest_room_categories(furnished("room", {{"sofa", 1}}));
  ASSERT_EQ(living.size(), 1u);
  EXPECT_EQ(living[0].category, "living_room");
}

}  // namespace
}  // namespace errand::world
