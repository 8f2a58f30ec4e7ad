#pragma once
// The planner's MapView over errand's world model and knowledge base: the robot's map as it
// believes it to be (which may differ from the simulator's ground truth).

#include <memory>

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/planner/interleave.hpp"
#include "errand/planner/map_view.hpp"
#include "errand/world/world.hpp"

namespace errand::planner {

class WorldMapView final : public MapView {
 public:
  // The world must outlive the view; the knowledge base is the world's own when null.
  explicit WorldMapView(const world::World& world, std::shared_ptr<const knowledge::KnowledgeBase> knowledge = nullptr);

  [[nodiscard]] std::optional<PlaceInfo> place(std::string_view name) const override;
  [[nodiscard]] std::optional<std::string> room_at(double x, double y) const override;
  [[nodiscard]] std::vector<std::string> rooms_nearest_first(std::string_view from_room) const override;
  [[nodiscard]] bool is_object(std::string_view name) const override;
  [[nodiscard]] bool is_category(std::string_view name) const override;
  [[nodiscard]] std::string category_of(std::string_view object) const override;
  [[nodiscard]] bool category_is_a(std::string_view category, std::string_view ancestor) const override;
  [[nodiscard]] std::vector<ObjectCandidate> object_candidates(std::string_view object_or_category,
                                                               std::string_view near) const override;
  [[nodiscard]] std::vector<std::string> usual_places(std::string_view object_or_category) const override;
  [[nodiscard]] std::vector<std::string> surfaces_in(std::string_view room) const override;
  [[nodiscard]] std::optional<std::string> person_place(std::string_view name) const override;
  [[nodiscard]] std::vector<DoorInfo> doors() const override;

 private:
  [[nodiscard]] std::string room_name_of_id(const std::string& room_id) const;
  [[nodiscard]] const world::Object* first_object_named(std::string_view name) const;
  // True when the location (by id) is the place `near` names or stands in the room it names.
  [[nodiscard]] bool location_is_near(const std::string& location_id, const std::optional<PlaceInfo>& near) const;

  const world::World& world_;
  std::shared_ptr<const knowledge::KnowledgeBase> knowledge_;
};

// Straight-line metres between two places of `map` (rooms, locations, doors, things and people
// by name or id), "me" being the operator at `operator_at`: what the interleaving of several
// commands prices travel with (InterleaveOptions::distance). The map must outlive it.
[[nodiscard]] PlaceDistance straight_line_distances(const world::World& map, world::Point2 operator_at);

}  // namespace errand::planner
