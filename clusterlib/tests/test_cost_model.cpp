// The cost model with numbers worked out by hand.
#include "../src/cost_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

TEST(CostModel, UnderfillTableWorkedByHand)
{
  // n = 10 at [2, 4]. A side of m items can be cut into [2, 4] pieces for every
  // m >= 2, so i = 2..8 keeps both sides cuttable (i = 1 and i = 9 leave one
  // item). u(m) = ceil(m / 4) * 4 - m: u(2..8) = 2, 1, 0, 3, 2, 1, 0, so
  //   i:         2  3  4  5  6  7  8
  //   u(i):      2  1  0  3  2  1  0
  //   u(10 - i): 0  1  2  3  0  1  2
  //   sum:       2  2  2  6  2  2  2
  // and position 0 (no split) is never admissible.
  std::vector<int32_t> table(10);
  fillUnderfillTable(table, 2, 4, false);
  EXPECT_EQ(table, (std::vector<int32_t>{-1, -1, 2, 2, 2, 6, 2, 2, 2, -1}));
  // Relaxed, one cuttable side is enough: i = 1 (right 9) and i = 9 (left 9).
  // u(1) + u(9) = 3 + 3 = 6.
  fillUnderfillTable(table, 2, 4, true);
  EXPECT_EQ(table, (std::vector<int32_t>{-1, 6, 2, 2, 2, 6, 2, 2, 2, 6}));
  // n = 25 at [10, 10]: only multiples of 10 are cuttable, and 25 is not, so
  // no split keeps both; relaxed admits i = 5, 10, 15, 20, each with
  // u(5) + u(20) = 5 + 0 or u(10) + u(15) = 0 + 5.
  table.resize(25);
  fillUnderfillTable(table, 10, 10, false);
  for(uint32_t i = 0; i < 25; ++i)
    EXPECT_EQ(table[i], kNotAdmissible) << i;
  fillUnderfillTable(table, 10, 10, true);
  for(uint32_t i = 0; i < 25; ++i)
    EXPECT_EQ(table[i], i > 0 && i % 5 == 0 ? 5 : kNotAdmissible) << i;
}

TEST(CostModel, UnderfillTableIsItsClosedForm)
{
  // The table is computed with steppers and a copied period; every entry must
  // equal the closed form, isAdmissibleSplit() ? u(i) + u(n - i) : not
  // admissible, on the edges and in the periodic middle alike.
  const std::vector<std::pair<uint32_t, uint32_t>> sizes{{1, 1},   {1, 3},    {1, 128}, {3, 4},     {5, 10},   {7, 9},
                                                         {10, 10}, {32, 128}, {64, 64}, {128, 128}, {100, 101}};
  std::vector<int32_t>                             table;
  for(const auto& [minSize, maxSize] : sizes)
    for(const uint32_t n : {2u, 3u, 17u, 100u, 255u, 256u, 257u, 1000u, 4097u, 10007u})
      for(const bool relaxed : {false, true})
      {
        table.assign(n, 12345);
        fillUnderfillTable(table, minSize, maxSize, relaxed);
        EXPECT_EQ(table[0], kNotAdmissible);
        for(uint32_t i = 1; i < n; ++i)
        {
          const int32_t expected = isAdmissibleSplit(i, n, minSize, maxSize, relaxed)
                                       ? int32_t(underfillItems(i, maxSize) + underfillItems(n - i, maxSize))
                                       : kNotAdmissible;
          ASSERT_EQ(table[i], expected) << "[" << minSize << ", " << maxSize << "] n " << n << " i " << i
                                        << (relaxed ? " relaxed" : "");
        }
      }
}

TEST(CostModel, RatioCut)
{
  // cut * (1 / i + 1 / (n - i)) * n^2 = cut * n^3 / (i * (n - i)).
  // cut 1 at the middle of 4: (1/2 + 1/2) * 16 = 16 = 64 / 4.
  EXPECT_FLOAT_EQ(ratioCutCost(1.0f, 2, 4), 16.0f);
  // cut 2 at i = 1 of 4: 2 * 64 / 3 = 128 / 3.
  EXPECT_FLOAT_EQ(ratioCutCost(2.0f, 1, 4), 128.0f / 3.0f);
  // cut 3 at i = 2 of 10: 3 * 1000 / 16 = 187.5.
  EXPECT_FLOAT_EQ(ratioCutCost(3.0f, 2, 10), 187.5f);
  // No weight across, no cost.
  EXPECT_EQ(ratioCutCost(0.0f, 3, 10), 0.0f);
  // The same cut costs least in the middle.
  for(uint32_t i = 1; i < 10; ++i)
    EXPECT_GE(ratioCutCost(1.0f, i, 10), ratioCutCost(1.0f, 5, 10)) << i;
}

TEST(CostModel, VertexClusterGuess)
{
  // t1 = a^2 - 2 a Vmax + V (Vmax - 1) + Vmax, and the guess is
  // (2 (a - 1) sqrt(t1) + 2 a^2 - 2 a (Vmax + 1) + V (Vmax - 1) + Vmax + 1) / (Vmax - 1)^2.
  // A 17 x 17 vertex grid (V = 289) cut along a row of a = 17 vertices:
  //   Vmax = 4:  t1 = 289 - 136 + 867 + 4 = 1024, sqrt 32;
  //              (2*16*32 + 578 - 170 + 867 + 5) / 9 = 2304 / 9 = 256 clusters.
  //   Vmax = 81: t1 = 289 - 2754 + 23120 + 81 = 20736, sqrt 144;
  //              (4608 + 578 - 2788 + 23120 + 82) / 6400 = 25600 / 6400 = 4.
  EXPECT_NEAR(guessVertexClusters(289.0f, 17.0f, 4.0f), 256.0f, 1e-3f);
  EXPECT_NEAR(guessVertexClusters(289.0f, 17.0f, 81.0f), 4.0f, 1e-4f);
  // Fewer vertices than one cluster holds: t1 = 1600 - 10240 + 1270 + 128 < 0,
  // one cluster.
  EXPECT_EQ(guessVertexClusters(10.0f, 40.0f, 128.0f), 1.0f);
  // The inverse, (2 (a - 1) sqrt(k) - 2 a + V + k + 1) / k: 64 clusters of the
  // same grid hold (2*16*8 - 34 + 289 + 65) / 64 = 576 / 64 = 9 vertices each.
  EXPECT_NEAR(verticesPerCluster(289.0f, 17.0f, 64.0f), 9.0f, 1e-4f);
}

TEST(CostModel, SideUnderfill)
{
  const VertexUnderfillConfig c{128, 64, 0.5f, 2.0f};
  // Item-limited: 200 items need 200 / 128 = 1.56 clusters, 10 vertices with
  // a = 40 need 1 (t1 < 0). So u(200) = 56 missing items at 0.5: 28.
  EXPECT_FLOAT_EQ(sideUnderfillCost(200, 10, 40.0f, c), 28.0f);
  // Vertex-limited: 100 items need 0.78 clusters by items; V = 289 and a = 17
  // at Vmax = 64 give t1 = 289 - 2176 + 18207 + 64 = 16384 (sqrt 128) and
  // (4096 + 578 - 2210 + 18207 + 65) / 3969 = 5.22 clusters, so k = 6. They
  // hold k * verticesPerCluster = 2*16*sqrt(6) - 34 + 289 + 7 = 340.38
  // vertices of 6 * 64 = 384: uint(384 - 340.38 + 0.5) = 44 missing, at 2: 88.
  EXPECT_FLOAT_EQ(sideUnderfillCost(100, 289, 17.0f, c), 88.0f);
  // The same side with costUnderfillVertices 0 costs nothing.
  EXPECT_EQ(sideUnderfillCost(100, 289, 17.0f, VertexUnderfillConfig{128, 64, 0.5f, 0.0f}), 0.0f);
}

TEST(CostModel, SideUnderfillBeyondA32BitCount)
{
  // Found by clusterlib_fuzz under UBSan (its reproducer is the seed
  // harness/fuzz/corpus/clusterlib/crash_vertex_underfill_2_32): a side of 3
  // vertices whose cuts average 1.7e9 vertices at a limit of 10 misses 2^37
  // vertices by the closed form, beyond a 32-bit count; converting that to
  // uint32_t was undefined (0 on x86). Whole vertices in float: 2^37 at 0.5.
  const VertexUnderfillConfig c{0xffffffffu, 10u, 0.75f, 0.5f};
  const float                 cost = sideUnderfillCost(1, 3, 1.71798694e9f, c);
  EXPECT_TRUE(std::isfinite(cost));
  EXPECT_FLOAT_EQ(cost, 68719476736.0f);
}
