#include <gtest/gtest.h>

#include "errand/world/geometry.hpp"

namespace errand::world {
namespace {

const Polygon square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
const Polygon l_shape{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};

TEST(WorldGeometry, AreaAndCentroidIgnoreVertexOrder) {
  Polygon clockwise(square.rbegin(), square.rend());
  EXPECT_DOUBLE_EQ(area(square), 4.0);
  EXPECT_DOUBLE_EQ(area(clockwise), 4.0);
  EXPECT_EQ(centroid(square), (Point2{1, 1}));
  EXPECT_EQ(centroid(clockwise), (Point2{1, 1}));
}

TEST(WorldGeometry, CoversIncludesTheBoundary) {
  EXPECT_TRUE(covers(square, {1, 1}));
  EXPECT_TRUE(covers(square, {0, 1}));
  EXPECT_TRUE(covers(square, {2, 2}));
  EXPECT_FALSE(covers(square, {2.0001, 1}));
  EXPECT_FALSE(covers(l_shape, {2, 2}));
  EXPECT_TRUE(covers(l_shape, {1, 2}));
}

TEST(WorldGeometry, InteriorPointOfANonConvexPolygonIsInside) {
  Polygon c_shape{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}};
  Point2 inside = interior_point(c_shape);
  EXPECT_TRUE(covers(c_shape, inside));
  EXPECT_GT(distance_to_boundary(c_shape, inside), 0.0);
  EXPECT_TRUE(covers(l_shape, interior_point(l_shape)));
}

TEST(WorldGeometry, SimplePolygonsAndSelfIntersections) {
  EXPECT_TRUE(is_simple(square));
  EXPECT_TRUE(is_simple(l_shape));
  EXPECT_FALSE(is_simple(Polygon{{0, 0}, {2, 2}, {2, 0}, {0, 2}}));  // a bow tie
  EXPECT_FALSE(is_simple(Polygon{{0, 0}, {1, 1}}));
  EXPECT_FALSE(is_simple(Polygon{{0, 0}, {1, 1}, {2, 2}}));           // no area
}

TEST(WorldGeometry, TouchingIsNotOverlapping) {
  Polygon right{{2, 0}, {4, 0}, {4, 2}, {2, 2}};
  Polygon corner{{2, 2}, {3, 2}, {3, 3}, {2, 3}};
  Polygon across{{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  Polygon inner{{0.5, 0.5}, {1, 0.5}, {1, 1}};
  EXPECT_FALSE(interiors_overlap(square, right));
  EXPECT_FALSE(interiors_overlap(square, corner));
  EXPECT_TRUE(interiors_overlap(square, across));
  EXPECT_TRUE(interiors_overlap(square, inner));  // containment overlaps too
}

TEST(WorldGeometry, Distances) {
  EXPECT_DOUBLE_EQ(distance_to_boundary(square, {1, 1}), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_area(square, {1, 1}), 0.0);
  EXPECT_DOUBLE_EQ(distance_to_area(square, {5, 2}), 3.0);
  EXPECT_DOUBLE_EQ(distance({0, 0}, {3, 4}), 5.0);
}

}  // namespace
}  // namespace errand::world
