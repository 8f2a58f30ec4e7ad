#include "errand/world/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "boost_geometry.hpp"

namespace errand::world {

double distance(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

namespace {

double signed_area(const Polygon& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice / 2.0;
}

double distance_to_segment(Point2 p, Point2 a, Point2 b) {
  double dx = b.x - a.x;
  double dy = b.y - a.y;
  double length_squared = dx * dx + dy * dy;
  if (length_squared == 0.0) return distance(p, a);
  double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length_squared, 0.0, 1.0);
  return distance(p, {a.x + t * dx, a.y + t * dy});
}

}  // namespace

double area(const Polygon& polygon) { return std::abs(signed_area(polygon)); }

Point2 centroid(const Polygon& polygon) {
  if (polygon.empty()) return {};
  double a = signed_area(polygon);
  if (std::abs(a) < 1e-12) {
    Point2 mean;
    for (const Point2& p : polygon) {
      mean.x += p.x;
      mean.y += p.y;
    }
    auto n = static_cast<double>(polygon.size());
    return {mean.x / n, mean.y / n};
  }
  // Shift to the first vertex so large coordinates do not cost precision.
  Point2 base = polygon.front();
  double cx = 0.0;
  double cy = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    Point2 p{polygon[i].x - base.x, polygon[i].y - base.y};
    Point2 q{polygon[(i + 1) % n].x - base.x, polygon[(i + 1) % n].y - base.y};
    double cross = p.x * q.y - q.x * p.y;
    cx += (p.x + q.x) * cross;
    cy += (p.y + q.y) * cross;
  }
  return {base.x + cx / (6.0 * a), base.y + cy / (6.0 * a)};
}

Box2 bounding_box(const Polygon& polygon) {
  if (polygon.empty()) return {};
  Box2 box{polygon.front(), polygon.front()};
  for (const Point2& p : polygon) {
    box.min.x = std::min(box.min.x, p.x);
    box.min.y = std::min(box.min.y, p.y);
    box.max.x = std::max(box.max.x, p.x);
    box.max.y = std::max(box.max.y, p.y);
  }
  return box;
}

bool covers(const Polygon& polygon, Point2 point) {
  if (polygon.size() < 3) return false;
  return boost::geometry::covered_by(detail::to_boost(point), detail::to_boost(polygon));
}

double distance_to_boundary(const Polygon& polygon, Point2 point) {
  if (polygon.empty()) return std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    best = std::min(best, distance_to_segment(point, polygon[i], polygon[(i + 1) % n]));
  }
  return best;
}

double distance_to_area(const Polygon& polygon, Point2 point) {
  if (covers(polygon, point)) return 0.0;
  return distance_to_boundary(polygon, point);
}

bool is_simple(const Polygon& polygon) {
  if (polygon.size() < 3 || area(polygon) <= 0.0) return false;
  for (const Point2& p : polygon) {
    if (!(std::abs(p.x) <= max_coordinate) || !(std::abs(p.y) <= max_coordinate)) return false;  // NaN too
  }
  return boost::geometry::is_valid(detail::to_boost(polygon));
}

bool interiors_overlap(const Polygon& a, const Polygon& b) {
  if (a.size() < 3 || b.size() < 3) return false;
  auto box_a = bounding_box(a);
  auto box_b = bounding_box(b);
  if (box_a.max.x <= box_b.min.x || box_b.max.x <= box_a.min.x || box_a.max.y <= box_b.min.y ||
      box_b.max.y <= box_a.min.y) {
    return false;
  }
  // DE-9IM: the interiors of a and b intersect.
  return boost::geometry::relate(detail::to_boost(a), detail::to_boost(b),
                                 boost::geometry::de9im::mask("T********"));
}

Point2 interior_point(const Polygon& polygon) {
  Point2 center = centroid(polygon);
  if (polygon.size() < 3) return center;
  auto boost_polygon = detail::to_boost(polygon);
  if (boost::geometry::within(detail::to_boost(center), boost_polygon)) return center;
  // Scan line through the centroid's height (or the box middle): the middle of the widest
  // stretch between two crossings lies inside.
  Box2 box = bounding_box(polygon);
  for (double y : {center.y, (box.min.y + box.max.y) / 2.0, box.min.y + (box.max.y - box.min.y) * 0.37}) {
    std::vector<double> crossings;
    for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
      Point2 a = polygon[i];
      Point2 b = polygon[(i + 1) % n];
      if ((a.y <= y) != (b.y <= y)) crossings.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(crossings.begin(), crossings.end());
    double best_width = 0.0;
    Point2 best = center;
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
      double width = crossings[i + 1] - crossings[i];
      if (width > best_width) {
        best_width = width;
        best = {(crossings[i] + crossings[i + 1]) / 2.0, y};
      }
    }
    if (best_width > 0.0 && boost::geometry::within(detail::to_boost(best), boost_polygon)) return best;
  }
  return center;
}

namespace {

Polygon from_boost(const detail::BoostPolygon& polygon) {
  Polygon result;
  const auto& ring = polygon.outer();
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) result.push_back({ring[i].x(), ring[i].y()});
  return result;
}

// Drops corners that lie on the straight line through their neighbours (what a union leaves
// where two walls met) and repeated corners, in one pass (a stack of the corners kept), then
// once more round the seam where the ring closes.
bool straight(const Point2& before, const Point2& here, const Point2& after) {
  if (here == before || here == after) return true;
  double cross = (here.x - before.x) * (after.y - before.y) - (here.y - before.y) * (after.x - before.x);
  return std::abs(cross) / std::max(distance(before, after), 1e-9) < 1e-9;
}

Polygon without_straight_corners(const Polygon& polygon) {
  Polygon kept;
  kept.reserve(polygon.size());
  for (const Point2& corner : polygon) {
    while (kept.size() >= 2 && straight(kept[kept.size() - 2], kept.back(), corner)) kept.pop_back();
    kept.push_back(corner);
  }
  bool changed = true;
  while (changed && kept.size() > 3) {
    changed = false;
    if (straight(kept[kept.size() - 2], kept.back(), kept.front())) {
      kept.pop_back();
      changed = true;
    } else if (straight(kept.back(), kept.front(), kept[1])) {
      kept.erase(kept.begin());
      changed = true;
    }
  }
  return kept;
}

}  // namespace

std::optional<Polygon> merge_outlines(const Polygon& a, const Polygon& b) {
  if (a.size() < 3 || b.size() < 3) return std::nullopt;
  auto boost_a = detail::to_boost(a);
  auto boost_b = detail::to_boost(b);
  // A shared stretch of wall: the boundaries meet along a line (DE-9IM boundary/boundary of
  // dimension 1), or the interiors overlap.
  bool share_wall = boost::geometry::relate(boost_a, boost_b, boost::geometry::de9im::mask("****1****")) ||
                    interiors_overlap(a, b);
  if (!share_wall) return std::nullopt;
  std::vector<detail::BoostPolygon> merged;
  boost::geometry::union_(boost_a, boost_b, merged);
  if (merged.size() != 1 || !merged.front().inners().empty()) return std::nullopt;
  Polygon outline = without_straight_corners(from_boost(merged.front()));
  if (outline.size() < 3 || area(outline) < 1e-6) return std::nullopt;
  return outline;
}

std::optional<OutlineSplit> split_outline(const Polygon& outline, Point2 from, Point2 to) {
  if (outline.size() < 3 || distance(from, to) < 1e-9) return std::nullopt;
  Box2 box = bounding_box(outline);
  // Half-planes as large rectangles on each side of the line, reaching past the room.
  double reach = 2.0 * (distance(box.min, box.max) + distance(from, box.min) + distance(to, box.min)) + 1.0;
  double dx = (to.x - from.x) / distance(from, to);
  double dy = (to.y - from.y) / distance(from, to);
  Point2 start{from.x - dx * reach, from.y - dy * reach};
  Point2 end{from.x + dx * reach, from.y + dy * reach};
  Point2 left_offset{-dy * reach, dx * reach};
  auto half = [&](double side) {
    return Polygon{start, end, {end.x + side * left_offset.x, end.y + side * left_offset.y},
                   {start.x + side * left_offset.x, start.y + side * left_offset.y}};
  };
  auto room = detail::to_boost(outline);
  auto part = [&](double side) -> std::optional<Polygon> {
    std::vector<detail::BoostPolygon> pieces;
    boost::geometry::intersection(room, detail::to_boost(half(side)), pieces);
    std::erase_if(pieces, [](const detail::BoostPolygon& piece) { return boost::geometry::area(piece) < 1e-9; });
    if (pieces.size() != 1) return std::nullopt;
    Polygon piece = without_straight_corners(from_boost(pieces.front()));
    // A sliver (the line along a wall) is no room.
    if (piece.size() < 3 || area(piece) < 1e-6) return std::nullopt;
    return piece;
  };
  auto left = part(1.0);
  auto right = part(-1.0);
  if (!left || !right) return std::nullopt;
  // The cut is where the two parts meet: the line clipped to the room.
  using BoostLine = boost::geometry::model::linestring<detail::BoostPoint>;
  BoostLine line{detail::to_boost(start), detail::to_boost(end)};
  std::vector<BoostLine> inside;
  boost::geometry::intersection(line, room, inside);
  if (inside.size() != 1 || inside.front().size() < 2) return std::nullopt;
  OutlineSplit split{*left, *right, {}};
  split.passage = {{inside.front().front().x(), inside.front().front().y()},
                   {inside.front().back().x(), inside.front().back().y()}};
  return split;
}

}  // namespace errand::world
