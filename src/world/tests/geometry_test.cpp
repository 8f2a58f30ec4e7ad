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

namespace errand::world {
namespace {

TEST(WorldGeometryEdits, MergingRoomsThatShareAWallGivesOneRoom) {
  Polygon left{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  Polygon right{{2, 0}, {5, 0}, {5, 2}, {2, 2}};
  auto merged = merge_outlines(left, right);
  ASSERT_TRUE(merged);
  EXPECT_DOUBLE_EQ(area(*merged), 10.0);
  EXPECT_EQ(merged->size(), 4u) << "the corners along the old wall are gone";
  // Half a wall shared is still a shared wall: an L results.
  auto ell = merge_outlines(left, Polygon{{2, 1}, {4, 1}, {4, 3}, {2, 3}});
  ASSERT_TRUE(ell);
  EXPECT_DOUBLE_EQ(area(*ell), 8.0);
  EXPECT_TRUE(is_simple(*ell));
}

TEST(WorldGeometryEdits, RoomsApartOrTouchingAtACornerDoNotMerge) {
  Polygon a{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_FALSE(merge_outlines(a, Polygon{{3, 0}, {5, 0}, {5, 2}, {3, 2}}));
  EXPECT_FALSE(merge_outlines(a, Polygon{{2, 2}, {4, 2}, {4, 4}, {2, 4}}));
  EXPECT_FALSE(merge_outlines(a, Polygon{}));
}

TEST(WorldGeometryEdits, SplittingARoomGivesTwoPartsAndTheWallBetween) {
  Polygon room{{0, 0}, {6, 0}, {6, 3}, {0, 3}};
  auto split = split_outline(room, {2, 1}, {2, 2});  // a short stroke; the cut reaches across
  ASSERT_TRUE(split);
  EXPECT_DOUBLE_EQ(area(split->left) + area(split->right), 18.0);
  EXPECT_DOUBLE_EQ(area(split->left), 6.0) << "left of upwards is x < 2";
  ASSERT_EQ(split->passage.size(), 2u);
  EXPECT_DOUBLE_EQ(distance(split->passage[0], split->passage[1]), 3.0);
  EXPECT_DOUBLE_EQ(split->passage[0].x, 2.0);
  EXPECT_FALSE(interiors_overlap(split->left, split->right));
}

TEST(WorldGeometryEdits, ALineThatMissesOrCutsThreePartsIsRefused) {
  Polygon room{{0, 0}, {6, 0}, {6, 3}, {0, 3}};
  EXPECT_FALSE(split_outline(room, {7, 0}, {7, 1}));
  EXPECT_FALSE(split_outline(room, {1, 1}, {1, 1}));
  EXPECT_FALSE(split_outline(room, {0, 0}, {6, 0})) << "along a wall: one part would be a sliver";
  // A U: a horizontal cut through both arms leaves three parts.
  Polygon u{{0, 0}, {5, 0}, {5, 4}, {4, 4}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
  EXPECT_FALSE(split_outline(u, {0, 2}, {5, 2}));
  EXPECT_TRUE(split_outline(u, {2.5, 0}, {2.5, 1}));
}

}  // namespace
}  // namespace errand::world
