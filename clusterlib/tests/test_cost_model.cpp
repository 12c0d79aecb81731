// The cost model with numbers worked out by hand.
#include "../src/cost_model.hpp"

#include <gtest/gtest.h>

using namespace nvcluster;

TEST(CostModel, HalfArea)
{
  // 1 x 2 x 3: 1 * (2 + 3) + 2 * 3 = 11 (half of the surface area 22).
  EXPECT_FLOAT_EQ(halfArea(Aabb{{0, 0, 0}, {1, 2, 3}}), 11.0f);
  // A flat 2 x 3 face: 2 * (3 + 0) + 3 * 0 = 6.
  EXPECT_FLOAT_EQ(halfArea(Aabb{{0, 0, 0}, {2, 3, 0}}), 6.0f);
}

TEST(CostModel, UniteIsTheBoundingBox)
{
  const Aabb u = unite(Aabb{{0, 1, 2}, {1, 2, 3}}, Aabb{{-1, 1.5f, 2.5f}, {0.5f, 4, 2.6f}});
  EXPECT_EQ(u.lo[0], -1.0f);
  EXPECT_EQ(u.lo[1], 1.0f);
  EXPECT_EQ(u.lo[2], 2.0f);
  EXPECT_EQ(u.hi[0], 1.0f);
  EXPECT_EQ(u.hi[1], 4.0f);
  EXPECT_EQ(u.hi[2], 3.0f);
  const Aabb e = unite(kEmptyAabb, Aabb{{1, 2, 3}, {4, 5, 6}});
  EXPECT_EQ(e.lo[0], 1.0f);
  EXPECT_EQ(e.hi[2], 6.0f);
}

TEST(CostModel, OverlapOfIntersectingBoxes)
{
  // [0,2]^3 and [1,3]^3 meet in [1,2]^3: half area 1 * 2 + 1 = 3.
  EXPECT_FLOAT_EQ(halfArea(overlapBox(Aabb{{0, 0, 0}, {2, 2, 2}}, Aabb{{1, 1, 1}, {3, 3, 3}})), 3.0f);
}

TEST(CostModel, SeparatedBoxesStillPayForTheirProjection)
{
  // Disjoint along x only: the intersection is flat in x, 0 x 2 x 2, whose half
  // area is 0 * 4 + 2 * 2 = 4, the face area of the projections (the
  // reference's quirk, kept for comparable results).
  EXPECT_FLOAT_EQ(halfArea(overlapBox(Aabb{{0, 0, 0}, {1, 2, 2}}, Aabb{{5, 0, 0}, {6, 2, 2}})), 4.0f);
  // Disjoint along two axes: both sizes 0, half area 0.
  EXPECT_FLOAT_EQ(halfArea(overlapBox(Aabb{{0, 0, 0}, {1, 1, 2}}, Aabb{{5, 5, 0}, {6, 6, 2}})), 0.0f);
}

TEST(CostModel, Underfill)
{
  EXPECT_EQ(underfillItems(128, 128), 0u);
  EXPECT_EQ(underfillItems(129, 128), 127u);  // 2 clusters of 128, one item in the second
  EXPECT_EQ(underfillItems(200, 128), 56u);
  EXPECT_EQ(underfillItems(1, 1), 0u);
}

TEST(CostModel, CutIntoClusters)
{
  // [10, 10]: only multiples of 10.
  EXPECT_TRUE(canCutIntoClusters(20, 10, 10));
  EXPECT_FALSE(canCutIntoClusters(25, 10, 10));
  // [5, 10]: 5..10 one piece; 11..20 two; 21 = 3 pieces of 7. 4 and 1 cannot.
  EXPECT_TRUE(canCutIntoClusters(11, 5, 10));
  EXPECT_TRUE(canCutIntoClusters(21, 5, 10));
  EXPECT_FALSE(canCutIntoClusters(4, 5, 10));
  // [32, 128]: 33 fits one cluster; 31 does not.
  EXPECT_TRUE(canCutIntoClusters(33, 32, 128));
  EXPECT_FALSE(canCutIntoClusters(31, 32, 128));
  // [4, 5]: 11 = floor(11/4) = 2 pieces absorbing 3 extra, at most 1 each: no.
  EXPECT_FALSE(canCutIntoClusters(11, 4, 5));
  EXPECT_TRUE(canCutIntoClusters(12, 4, 5));
}

TEST(CostModel, AdmissibleSplit)
{
  // n = 20 at [10, 10]: only i = 10 keeps both sides cuttable.
  for(uint32_t i = 1; i < 20; ++i)
    EXPECT_EQ(isAdmissibleSplit(i, 20, 10, 10, false), i == 10) << i;
  // n = 25 at [10, 10] cannot be cut; relaxed admits i = 10 and 20 (left) and
  // 5 and 15 (right).
  for(uint32_t i = 1; i < 25; ++i)
    EXPECT_EQ(isAdmissibleSplit(i, 25, 10, 10, true), i % 5 == 0) << i;
}

TEST(CostModel, SplitCost)
{
  // n = 4 unit cubes in a row, x in [0,1], [1,2], [2,3], [3,4], cut at i = 2:
  // L = [0,2]x[0,1]^2: half area 2*(1+1)+1 = 5; R the same. SAH = 5*2 + 5*2 = 20.
  // The node [0,4]x[0,1]^2 has half area 4*2+1 = 9; underfill (given) 3 items
  // at 0.5: 9 * 3 * 0.5 = 13.5. Overlap: touching at x = 2 gives a flat 0x1x1
  // box, half area 1, times n = 4 at 0.25: 1. Total 34.5.
  const Aabb l{{0, 0, 0}, {2, 1, 1}}, r{{2, 0, 0}, {4, 1, 1}};
  EXPECT_FLOAT_EQ(splitCost(2, 4, l, r, 9.0f, 3, 0.5f, 0.25f), 34.5f);
  EXPECT_FLOAT_EQ(splitCost(2, 4, l, r, 9.0f, 3, 0.0f, 0.0f), 20.0f);
}
