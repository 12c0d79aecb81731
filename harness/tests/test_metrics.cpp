// The metrics against values worked out by hand: SAH cost, overlap ratio, SA
// ratio and the other cluster statistics, the automatic views' fit, and the
// hit comparison.
//
// A half area is sx * (sy + sz) + sy * sz: 3 for a unit cube, 1 for a unit
// square in the z = 0 plane, 2 for a 2 x 1 rectangle in it.
#include "cluster/cluster_metrics.hpp"
#include "cluster/cluster_stats.hpp"
#include "test_support.hpp"
#include "trace/hit_agreement.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace clusterlab;
using namespace clusterlab::test;

namespace {

nvcluster_AABB box(float x0, float y0, float z0, float x1, float y1, float z1)
{
  return nvcluster_AABB{{x0, y0, z0}, {x1, y1, z1}};
}

// Two unit squares side by side, touching at x = 0: quad A at x in [0, 1]
// (triangles 0, 1), quad B at x in [-1, 0] (triangles 2, 3). Every triangle
// box is its quad's square; the scene box is [-1, 1] x [0, 1], half area 2.
TriangleMesh touchingQuads()
{
  return twoQuads(0.0f, -1.0f);
}

ClusterMetrics metricsOf(const Clustering& clustering)
{
  const TriangleMesh mesh  = touchingQuads();
  const ClusterItems items = triangleItems(mesh);
  return clusterMetrics(mesh, items, clustering, 4, flatSahCost(items));
}

}  // namespace

TEST(Metrics, SahCostOfTwoCubes)
{
  // A = [0, 1]^3 and B = [-1, 0] x [0, 1]^2: half area 3 each; their box
  // [-1, 1] x [0, 1]^2 has half area 2 * 2 + 1 = 5.
  const std::vector<nvcluster_AABB> boxes{box(0, 0, 0, 1, 1, 1), box(-1, 0, 0, 0, 1, 1)};
  // Leaves of one: the root (5) plus each leaf's item times its area (3 + 3),
  // over the root's area 5: 11 / 5.
  EXPECT_DOUBLE_EQ(sahCost(boxes, 1, 5.0), 11.0 / 5.0);
  // Leaves of two: one leaf of 2 items of area 5: 10 / 5.
  EXPECT_DOUBLE_EQ(sahCost(boxes, 2, 5.0), 2.0);
  // In units of another area: the same sums over 10.
  EXPECT_DOUBLE_EQ(sahCost(boxes, 1, 10.0), 11.0 / 10.0);
  EXPECT_EQ(sahCost({}, 1, 5.0), 0.0);
  EXPECT_EQ(sahCost(boxes, 1, 0.0), 0.0);
}

TEST(Metrics, FlatSahCostIsOneLeafForFourTriangles)
{
  // Four triangles fit one leaf of 4: 4 items x area 2, over the root's 2.
  EXPECT_DOUBLE_EQ(flatSahCost(triangleItems(touchingQuads())), 4.0);
}

TEST(Metrics, ClusterStatsOfBoxes)
{
  // Clusters {0, 1} and {2}: boxes [0, 1]^3 (3) and [-1, 0] x [0, 1]^2 (3);
  // the root [-1, 1] x [0, 1]^2 (5). SA ratio (3 + 3) / 5; fill 3 items in 2
  // clusters of at most 2: 3 / 4.
  const std::vector<nvcluster_AABB>  boxes{box(0, 0, 0, 1, 1, 1), box(0, 0, 0, 0.5f, 0.5f, 0.5f),
                                          box(-1, 0, 0, 0, 1, 1)};
  const std::vector<nvcluster_Range> ranges{{0, 2}, {2, 1}};
  const std::vector<uint32_t>        items{0, 1, 2};
  const ClusterStats                 s = clusterStats(boxes, ranges, items, 2);
  EXPECT_EQ(s.clusterCount, 2u);
  EXPECT_DOUBLE_EQ(s.fill, 0.75);
  EXPECT_DOUBLE_EQ(s.saRatio, 6.0 / 5.0);
  EXPECT_DOUBLE_EQ(boxHalfArea(box(0, 0, 0, 2, 3, 4)), 2.0 * (3 + 4) + 3 * 4);
}

TEST(Metrics, SeparatedClustersOverlapNothing)
{
  // One cluster per quad: boxes of half area 1 each that only touch (their
  // intersection is the segment x = 0, area 0).
  const ClusterMetrics m = metricsOf({"test", {{0, 2}, {2, 2}}, {0, 1, 2, 3}});
  EXPECT_EQ(m.basic.clusterCount, 2u);
  EXPECT_DOUBLE_EQ(m.basic.fill, 0.5);     // 4 triangles in 2 clusters of at most 4
  EXPECT_DOUBLE_EQ(m.basic.saRatio, 1.0);  // (1 + 1) / 2
  EXPECT_DOUBLE_EQ(m.overlapRatio, 0.0);
  EXPECT_EQ(m.sizeHistogram, (std::vector<uint32_t>{0, 0, 2}));
  EXPECT_DOUBLE_EQ(m.meanUniqueVertices, 4.0);  // a quad's 4 corners
  EXPECT_EQ(m.maxUniqueVertices, 4u);
  // Two-level SAH, in units of the scene's area 2: the top tree over the two
  // cluster boxes costs (2 + 1 + 1) / 2 = 2, less its leaves' own areas
  // (1 + 1) / 2 = 1, plus each cluster's tree (one leaf of 2 x area 1, so
  // 2 / 2 = 1 each): 2 - 1 + 2 = 3, over flat's 4.
  EXPECT_DOUBLE_EQ(m.sahCostRatio, 3.0 / 4.0);
}

TEST(Metrics, InterleavedClustersOverlapEverywhere)
{
  // Each cluster one triangle of each quad: both boxes are the whole scene
  // box [-1, 1] x [0, 1] (half area 2), so they overlap by all of it.
  const ClusterMetrics m = metricsOf({"test", {{0, 2}, {2, 2}}, {0, 2, 1, 3}});
  EXPECT_DOUBLE_EQ(m.basic.saRatio, 2.0);       // (2 + 2) / 2
  EXPECT_DOUBLE_EQ(m.overlapRatio, 1.0);        // 2 / 2
  EXPECT_DOUBLE_EQ(m.meanUniqueVertices, 6.0);  // 3 corners of each quad, none shared
  EXPECT_EQ(m.maxUniqueVertices, 6u);
  // Top tree: root 2 plus two leaves of area 2 (equal centroids: split in
  // the middle), (2 + 2 + 2) / 2 = 3, less its leaves (2 + 2) / 2 = 2, plus
  // two cluster trees of one leaf of 2 x area 2 (4 / 2 = 2 each):
  // 3 - 2 + 4 = 5, over flat's 4.
  EXPECT_DOUBLE_EQ(m.sahCostRatio, 5.0 / 4.0);
}

TEST(Metrics, OverlapCountsEachPairOnce)
{
  // Triangles 0 and 1 alone (both the square [0, 1]^2, half area 1) and quad
  // B: the pair (0, 1) overlaps by 1, the pairs with B only touch. 1 / 2.
  const ClusterMetrics m = metricsOf({"test", {{0, 1}, {1, 1}, {2, 2}}, {0, 1, 2, 3}});
  EXPECT_DOUBLE_EQ(m.overlapRatio, 0.5);
  EXPECT_DOUBLE_EQ(m.basic.saRatio, 1.5);  // (1 + 1 + 1) / 2
  EXPECT_EQ(m.sizeHistogram, (std::vector<uint32_t>{0, 2, 1}));
  EXPECT_DOUBLE_EQ(m.meanUniqueVertices, (3.0 + 3.0 + 4.0) / 3.0);
}

TEST(Metrics, FarApartClustersKeepTheirOwnBoxes)
{
  // Quads 100 apart: the scene box [0, 101] x [0, 1] has half area 101, each
  // cluster's square 1 (a box starts empty, not at the origin).
  const TriangleMesh   mesh  = twoQuads(0.0f, 100.0f);
  const ClusterItems   items = triangleItems(mesh);
  const double         flat  = flatSahCost(items);  // one leaf: 4 x 101 / 101
  const ClusterMetrics m     = clusterMetrics(mesh, items, {"test", {{0, 2}, {2, 2}}, {0, 1, 2, 3}}, 4, flat);
  EXPECT_DOUBLE_EQ(flat, 4.0);
  EXPECT_DOUBLE_EQ(m.basic.saRatio, 2.0 / 101.0);
  EXPECT_DOUBLE_EQ(m.overlapRatio, 0.0);
  // Top tree (101 + 1 + 1) / 101, less its leaves 2 / 101, plus the cluster
  // trees 2 x (2 x 1) / 101: 105 / 101, over flat's 4.
  EXPECT_DOUBLE_EQ(m.sahCostRatio, 105.0 / 404.0);
}

TEST(Hits, CompareHitsCountsAgreementAndTies)
{
  PrimaryFrame reference, other;
  auto         hit = [](float t, uint32_t triangle) {
    Hit h;
    h.t        = t;
    h.triangle = triangle;
    return h;
  };
  const Hit miss;
  reference.hits = {miss, hit(10, 1), hit(10, 2), hit(10, 3), hit(10, 4), hit(10, 5)};
  other.hits     = {
          miss,              // both miss: agree
          hit(10.0005f, 1),  // 5e-5 relative: within 1e-4, agree
          hit(10, 7),        // the same distance on another triangle: agree, a tie
          miss,              // one misses: disagree
          hit(10.01f, 4),    // 1e-3 relative: disagree
          hit(10, 5),        // the same hit: agree
  };
  const Agreement a = compareHits(reference, other);
  EXPECT_EQ(a.rays, 6u);
  EXPECT_EQ(a.agreeing, 4u);
  EXPECT_EQ(a.ties, 1u);
  EXPECT_DOUBLE_EQ(a.fraction(), 4.0 / 6.0);
  // Only the pixels both frames have are compared; none is full agreement.
  other.hits.resize(2);
  EXPECT_EQ(compareHits(reference, other).rays, 2u);
  EXPECT_DOUBLE_EQ(Agreement{}.fraction(), 1.0);
}

TEST(Hits, HitMissDisagreementsOnAnEdgeAreCracks)
{
  PrimaryFrame reference, other;
  Hit          hit;
  hit.t        = 10;
  hit.triangle = 4;
  const Hit miss;
  Hit       behind;
  behind.t        = 20;
  behind.triangle = 9;
  reference.hits  = {hit, miss, hit, hit, behind, hit};
  other.hits      = {miss, hit, hit, hit, hit, behind};
  // Pixel 0: flat hits triangle 4 on its edge, the other misses: a crack.
  // Pixel 1: the other hits off every edge, flat misses: a disagreement.
  // Pixels 4 and 5: one structure passes triangle 4's edge to triangle 9
  // behind: cracks, judged on the nearer hit (4), whichever side has it.
  const EdgeTest  onEdge = [](uint32_t pixel, uint32_t triangle) { return pixel != 1 && triangle == 4; };
  const Agreement a      = compareHits(reference, other, onEdge);
  EXPECT_EQ(a.rays, 6u);
  EXPECT_EQ(a.agreeing, 2u);
  EXPECT_EQ(a.edgeCracks, 3u);
  EXPECT_FALSE(a.consistent());
  EXPECT_DOUBLE_EQ(a.fraction(), 2.0 / 6.0);
  // Without an edge test no disagreement is a crack.
  EXPECT_EQ(compareHits(reference, other).edgeCracks, 0u);
  other.hits[1] = miss;
  EXPECT_TRUE(compareHits(reference, other, onEdge).consistent());
}

TEST(Hits, DistanceFromATrianglesBoundary)
{
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  const double inside[3]{0.25, 0.25, 0};   // 0.25 from both legs, 0.354 from the long side
  const double nearLeg[3]{0.5, -1e-7, 0};  // just outside the leg on the x axis
  const double beyond[3]{2, 0, 0};         // past corner (1, 0, 0) along the leg's line
  const double above[3]{0.25, 0.25, 0.5};  // off the plane
  EXPECT_NEAR(distanceFromBoundary(mesh, 0, inside), 0.25, 1e-12);
  EXPECT_NEAR(distanceFromBoundary(mesh, 0, nearLeg), 1e-7, 1e-12);
  EXPECT_NEAR(distanceFromBoundary(mesh, 0, beyond), 1.0, 1e-12);
  EXPECT_NEAR(distanceFromBoundary(mesh, 0, above), std::sqrt(0.25 * 0.25 + 0.5 * 0.5), 1e-12);
}
