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
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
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

}  // namespace errand::world
