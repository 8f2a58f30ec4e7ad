#pragma once
// Plane geometry of errand's semantic map: points, poses and simple polygons in the map frame
// (metres, x to the right, y up, yaw counter-clockwise in radians, as in ROS and Nav2).

#include <optional>
#include <vector>

namespace errand::world {

// How far from the map's origin a coordinate may be, in metres: a building fits many times over,
// and Boost.Geometry's robust arithmetic (which rescales coordinates to 64-bit integers) cannot
// take the likes of 1e71. Readers of points refuse what lies beyond.
inline constexpr double max_coordinate = 1e6;

struct Point2 {
  double x = 0.0;
  double y = 0.0;

  friend bool operator==(const Point2&, const Point2&) = default;
};

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  [[nodiscard]] Point2 position() const { return {x, y}; }
  friend bool operator==(const Pose2D&, const Pose2D&) = default;
};

// A simple polygon: its vertices in order (clockwise or counter-clockwise), without repeating
// the first vertex at the end. Any shape, convex or not, as long as its edges do not cross.
using Polygon = std::vector<Point2>;

struct Box2 {
  Point2 min{};
  Point2 max{};
};

[[nodiscard]] double distance(Point2 a, Point2 b);

// Area enclosed (always positive, whatever the vertex order).
[[nodiscard]] double area(const Polygon& polygon);

// The centre of mass of the enclosed area; the mean of the vertices for degenerate polygons.
[[nodiscard]] Point2 centroid(const Polygon& polygon);

[[nodiscard]] Box2 bounding_box(const Polygon& polygon);

// True when the point is inside the polygon or on its boundary (edges and vertices included).
[[nodiscard]] bool covers(const Polygon& polygon, Point2 point);

// Distance from the point to the polygon's boundary; 0 when it lies on the boundary.
[[nodiscard]] double distance_to_boundary(const Polygon& polygon, Point2 point);

// 0 when the polygon covers the point, else the distance to its boundary.
[[nodiscard]] double distance_to_area(const Polygon& polygon, Point2 point);

// True when no two edges cross or touch other than adjacent edges at their shared vertex, and
// the polygon has at least 3 distinct vertices and a non-zero area.
[[nodiscard]] bool is_simple(const Polygon& polygon);

// True when the interiors of the two polygons share some area (touching along a wall or at a
// corner is not overlapping).
[[nodiscard]] bool interiors_overlap(const Polygon& a, const Polygon& b);

// A point inside the polygon: its centroid when that lies inside, else a point found on a
// horizontal scan line through it (non-convex rooms, L shapes).
[[nodiscard]] Point2 interior_point(const Polygon& polygon);

// What the studio does to proposed rooms (docs/your-own-home.md).
//
// The one polygon covering both, when they share a stretch of wall (corners only or a gap do not
// make one room); empty otherwise. Collinear corners along the old shared wall are dropped.
[[nodiscard]] std::optional<Polygon> merge_outlines(const Polygon& a, const Polygon& b);

// A room cut in two by the straight line through `from` and `to` (extended across the room).
struct OutlineSplit {
  Polygon left;                 // the part left of the line, looking from `from` to `to`
  Polygon right;
  std::vector<Point2> passage;  // the cut inside the room: the wall the two parts now share
};
// Empty when the line misses the room or would cut it into more than two parts (a line across
// an L-shaped room's two arms).
[[nodiscard]] std::optional<OutlineSplit> split_outline(const Polygon& outline, Point2 from, Point2 to);

}  // namespace errand::world
