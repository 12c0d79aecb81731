// The exact traversal cost (trace/reference_bvh.hpp, traversal_cost.hpp,
// cost_model.hpp) on boxes small enough to work out by hand.
#include "base/thread_limit.hpp"
#include "measure/stages.hpp"
#include "test_support.hpp"
#include "trace/embree_device.hpp"
#include "trace/traversal_cost.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace clusterlab;

namespace {

// A unit-thick box from x0 to x1 (y and z from 0 to 1).
nvcluster_AABB slab(float x0, float x1)
{
  return {{x0, 0.0f, 0.0f}, {x1, 1.0f, 1.0f}};
}

// A ray along +x through the middle of the slabs, from x = -1, ending on
// `triangle` at distance `t` (kNoBox: a miss, to a far end).
RayCount alongX(float t, uint32_t triangle)
{
  const float origin[3]{-1.0f, 0.5f, 0.5f}, direction[3]{1.0f, 0.0f, 0.0f};
  return rayCount(origin, direction, 0.0f, t, triangle, 20.0f);
}

// A ray along +y at x, from y = -1, that hits nothing.
RayCount alongY(float x)
{
  const float origin[3]{x, -1.0f, 0.5f}, direction[3]{0.0f, 1.0f, 0.0f};
  return rayCount(origin, direction, 0.0f, 100.0f, kNoBox, 20.0f);
}

}  // namespace

TEST(ReferenceBvh, ThreeTrianglesOneLeafEach)
{
  // Centroids 0.5, 2.5, 10.5: extent 10, 16 bins of 0.625, so the triangles
  // fall in bins 0, 3 and 15. Splitting after bin 0 costs
  // A(0..1) * 1 + A(2..11) * 2 = 3 + 19 * 2 = 41; after bins 3 to 14
  // A(0..3) * 2 + A(10..11) * 1 = 7 * 2 + 3 = 17, the first of which wins:
  //
  //         root [0,11]
  //        /          \      .
  //    [0,3]          T2 [10,11]
  //    /    \         .
  //   T0    T1
  const std::vector<nvcluster_AABB> boxes{slab(0, 1), slab(2, 3), slab(10, 11)};
  const ReferenceBvh                bvh = buildReferenceBvh(boxes, 1);
  ASSERT_EQ(bvh.nodes.size(), 5u);
  const ReferenceBvh::Node& root = bvh.nodes[bvh.roots[0]];
  ASSERT_NE(root.left, ReferenceBvh::kLeaf);
  EXPECT_EQ(bvh.nodes[root.left].end - bvh.nodes[root.left].begin, 2u);  // T0, T1
  EXPECT_EQ(bvh.items[bvh.nodes[root.left + 1].begin], 2u);              // T2 alone

  // A miss along the row enters every node and tests every triangle.
  TraversalCounts c = flatRayCost(bvh, alongX(100.0f, kNoBox));
  EXPECT_EQ(c.nodes, 5u);
  EXPECT_EQ(c.triangles, 3u);
  // A hit on T0's front face (x = 0, t = 1): the segment stops short of
  // every box, but the path to the hit is entered: root, [0,3], T0.
  c = flatRayCost(bvh, alongX(1.0f, 0));
  EXPECT_EQ(c.nodes, 3u);
  EXPECT_EQ(c.triangles, 1u);
  // Across the row at x = 10.5: the root and T2's leaf only.
  c = flatRayCost(bvh, alongY(10.5f));
  EXPECT_EQ(c.nodes, 2u);
  EXPECT_EQ(c.triangles, 1u);
  // Beside everything: nothing entered.
  c = flatRayCost(bvh, alongY(20.0f));
  EXPECT_EQ(c.nodes, 0u);
  EXPECT_EQ(c.triangles, 0u);

  // With the reference leaf of 4 triangles the three share the root leaf.
  const ReferenceBvh one = flatReferenceBvh(boxes);
  ASSERT_EQ(one.nodes.size(), 1u);
  c = flatRayCost(one, alongY(10.5f));
  EXPECT_EQ(c.nodes, 1u);
  EXPECT_EQ(c.triangles, 3u);
}

TEST(TraversalCost, TwoClustersInARow)
{
  // Cluster 0 holds T0 [0,1] and T1 [2,3] (box [0,3]), cluster 1 holds T2
  // [10,11] and T3 [12,13] (box [10,13]). The top level: a root over both and
  // one leaf per cluster; each bottom level: one leaf of its 2 triangles.
  const std::vector<nvcluster_AABB>  triangles{slab(0, 1), slab(2, 3), slab(10, 11), slab(12, 13)};
  const std::vector<nvcluster_AABB>  clusters{slab(0, 3), slab(10, 13)};
  const std::vector<nvcluster_Range> ranges{{0, 2}, {2, 2}};
  const std::vector<uint32_t>        items{0, 1, 2, 3};
  const TwoLevelReference            two  = twoLevelReference(triangles, clusters, ranges, items);
  const ReferenceBvh                 flat = flatReferenceBvh(triangles);  // one leaf of 4

  // Through both clusters, hitting nothing: 3 top-level boxes (root, two
  // instance leaves), 2 instances, 2 bottom-level leaves, 4 triangles.
  // With no per-ray base, node 1, instance 30, triangle 10:
  // cost = 1 * (3 + 2) + 30 * 2 + 10 * 4 = 105; flat: 1 node + 10 * 4 triangles = 41.
  const CostWeights w{0.0, 1.0, 30.0, 10.0};
  const RayCount    through = alongX(100.0f, kNoBox);
  TraversalCounts   c       = twoLevelRayCost(two, through);
  EXPECT_EQ(c.topNodes, 3u);
  EXPECT_EQ(c.instances, 2u);
  EXPECT_EQ(c.nodes, 2u);
  EXPECT_EQ(c.triangles, 4u);
  EXPECT_DOUBLE_EQ(modelledCost(c, w), 105.0);
  const TraversalCounts f = flatRayCost(flat, through);
  EXPECT_DOUBLE_EQ(modelledCost(f, w), 41.0);
  EXPECT_DOUBLE_EQ(costRatio(c, f, w), 105.0 / 41.0);
  // A per-ray base of 60 (one ray) is paid by both: (60 + 105) / (60 + 41).
  // It pulls the ratio toward 1, as the time's is on scenes of short rays.
  const CostWeights based{60.0, 1.0, 30.0, 10.0};
  EXPECT_DOUBLE_EQ(modelledCost(f, based), 101.0);
  EXPECT_DOUBLE_EQ(costRatio(c, f, based), 165.0 / 101.0);

  // A hit on T1 (x = 2, t = 3) ends the ray in the first cluster: the second
  // is never entered. Root + cluster 0's leaf, 1 instance, its leaf, 2
  // triangles: cost = (2 + 1) + 30 + 10 * 2 = 53.
  c = twoLevelRayCost(two, alongX(3.0f, 1));
  EXPECT_EQ(c.topNodes, 2u);
  EXPECT_EQ(c.instances, 1u);
  EXPECT_EQ(c.nodes, 1u);
  EXPECT_EQ(c.triangles, 2u);
  EXPECT_DOUBLE_EQ(modelledCost(c, w), 53.0);

  // Across cluster 0 at x = 1.5, between its triangles: the cluster is
  // entered and both its triangles tested, though the ray hits neither.
  c = twoLevelRayCost(two, alongY(1.5f));
  EXPECT_EQ(c.topNodes, 2u);
  EXPECT_EQ(c.instances, 1u);
  EXPECT_EQ(c.nodes, 1u);
  EXPECT_EQ(c.triangles, 2u);

  // Other weights: nodes and triangles alike, an instance entry worth 10.
  const CostWeights heavy{0.0, 1.0, 10.0, 1.0};
  EXPECT_DOUBLE_EQ(modelledCost(twoLevelRayCost(two, through), heavy), 5.0 + 20.0 + 4.0);
}

TEST(TraversalCost, SameCountsWithOneAndTwoThreads)
{
  RunOptions o = test::smallRun("foliage", 12000, 40, 3);
  o.repeats    = 1;
  std::vector<TraversalCounts> seen;
  for(int threads : {1, 2})
  {
    o.trace.threads = threads;
    test::MeasuredScene measured(o);
    const MethodResult  r = measured.measure(o);
    seen.push_back(measured.flat.figures.primaryCost);
    seen.push_back(measured.flat.figures.aoCost);
    seen.push_back(r.clusters->primaryCost);
    seen.push_back(r.clusters->aoCost);
  }
  for(size_t k = 0; k < 4; ++k)
  {
    EXPECT_EQ(seen[k].topNodes, seen[k + 4].topNodes);
    EXPECT_EQ(seen[k].instances, seen[k + 4].instances);
    EXPECT_EQ(seen[k].nodes, seen[k + 4].nodes);
    EXPECT_EQ(seen[k].triangles, seen[k + 4].triangles);
    EXPECT_EQ(seen[k].rays, seen[k + 4].rays);
    EXPECT_GT(seen[k].nodes, 0u);
  }
}
