#pragma once
// The look-up structures a World keeps beside its layers (private to errand_world): the R-tree
// of room bounding boxes, ids to entities, and normalized names to entities.

#include <boost/geometry/index/rtree.hpp>

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "boost_geometry.hpp"
#include "errand/world/world.hpp"

namespace errand::world {

struct World::Index {
  using RoomEntry = std::pair<detail::BoostBox, std::size_t>;  // bounding box, index in rooms
  boost::geometry::index::rtree<RoomEntry, boost::geometry::index::rstar<16>> room_tree;
  std::vector<detail::BoostPolygon> room_shapes;  // per room, converted once for covered_by
  std::vector<Point2> room_interior;      // per room, where position_of() puts it
  std::vector<Point2> location_interior;  // per location
  std::unordered_map<std::string, std::pair<EntityKind, std::size_t>> by_id;
  std::unordered_map<std::string, std::vector<EntityRef>> by_normalized_id;
  std::unordered_map<std::string, std::vector<EntityRef>> by_name;  // names and synonyms
};

}  // namespace errand::world
