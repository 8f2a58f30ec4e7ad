#pragma once
// Conversions between errand's geometry types and Boost.Geometry's (private to errand_world).

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include "errand/world/geometry.hpp"

namespace errand::world::detail {

using BoostPoint = boost::geometry::model::d2::point_xy<double>;
using BoostPolygon = boost::geometry::model::polygon<BoostPoint>;  // clockwise, closed
using BoostBox = boost::geometry::model::box<BoostPoint>;

inline BoostPoint to_boost(Point2 point) { return {point.x, point.y}; }

// Closed and clockwise, whatever order the vertices came in.
inline BoostPolygon to_boost(const Polygon& polygon) {
  BoostPolygon result;
  auto& ring = result.outer();
  ring.reserve(polygon.size() + 1);
  for (const Point2& p : polygon) ring.push_back(to_boost(p));
  if (!polygon.empty()) ring.push_back(to_boost(polygon.front()));
  boost::geometry::correct(result);
  return result;
}

inline BoostBox to_boost(const Box2& box) { return {to_boost(box.min), to_boost(box.max)}; }

}  // namespace errand::world::detail
