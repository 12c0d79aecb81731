// Clustering results: hand-built cases with their answers worked out, then
// properties over generated inputs, then determinism (the same on the shared
// real meshes is in test_scenes.cpp).
#include "test_util.hpp"

#include <algorithm>

using namespace test;

TEST(Clusters, Simple2x2)
{
  // Four unit boxes in a 2x2 layout, two near x = 0 and two near x = 10:
  //
  //   y=1  [2]        [3]
  //   y=0  [0]        [1]
  //        x=0        x=10
  //
  // At [2, 2] the only admissible cut is in the middle of some axis. Along x it
  // separates {0, 2} from {1, 3}: two 1x2 boxes, half area 1*(2+1)+2*1 = 5 each,
  // SAH 5*2 + 5*2 = 20. Along y it would pair {0, 1} and {2, 3}: 11x1x1 boxes,
  // half area 11*2+1 = 23 each, SAH 92. So the near boxes pair up.
  Items items;
  items.add(box({0, 0, 0}, {1, 1, 1}));
  items.add(box({10, 0, 0}, {11, 1, 1}));
  items.add(box({0, 1, 0}, {1, 2, 1}));
  items.add(box({10, 1, 0}, {11, 2, 1}));
  const nvcluster_Config    config = makeConfig(2, 2);
  nvcluster::ClusterStorage result = cluster(items, config);
  ASSERT_EQ(result.clusterItemRanges.size(), 2u);
  EXPECT_EQ(result.clusterItemRanges[0].offset, 0u);
  EXPECT_EQ(result.clusterItemRanges[0].count, 2u);
  EXPECT_EQ(result.clusterItemRanges[1].offset, 2u);
  // Within a cluster items ascend in x, then y: (0.5, 0.5) before (0.5, 1.5).
  EXPECT_EQ(result.items, (std::vector<uint32_t>{0, 2, 1, 3}));
}

TEST(Clusters, EmptyInput)
{
  ScopedContext            context;
  nvcluster_Config         config = makeConfig(1, 8);
  nvcluster_Input          input{};
  nvcluster_OutputClusters output{};
  EXPECT_EQ(nvclusterBuild(context.context, &config, &input, &output), NVCLUSTER_SUCCESS);
  EXPECT_EQ(output.clusterCount, 0u);
  EXPECT_EQ(output.itemCount, 0u);
  nvcluster::ClusterStorage storage;
  EXPECT_EQ(nvcluster::generateClusters(context.context, config, input, storage), NVCLUSTER_SUCCESS);
  EXPECT_TRUE(storage.clusterItemRanges.empty());
}

TEST(Clusters, SingleItemAndFewerThanMin)
{
  // 5 items at [10, 10] cannot fill a cluster: one undersized cluster of 5.
  Items                     items  = randomBoxes(5, 1, 1.0f);
  const nvcluster_Config    config = makeConfig(10, 10);
  nvcluster::ClusterStorage result = cluster(items, config);
  ASSERT_EQ(result.clusterItemRanges.size(), 1u);
  EXPECT_EQ(result.clusterItemRanges[0].count, 5u);
  expectValidClustering(items, config, result.clusterItemRanges, result.items);
}

TEST(Clusters, SegmentsOutOfOrderAndAnItemOutsideEverySegment)
{
  // 13 boxes along x; segments given out of order: {8, 5} first, then {0, 4},
  // then {4, 3}. Item 7 is in no segment and keeps its place. At [2, 3]:
  // segment {8, 5} (items 8..12) makes 2 + 3 or 3 + 2; {0, 4} makes 2 + 2;
  // {4, 3} one cluster of 3. clusterSegments follow the input order.
  Items items;
  for(int i = 0; i < 13; ++i)
    items.add(box({float(i), 0, 0}, {float(i) + 0.5f, 1, 1}));
  const nvcluster_Config             config = makeConfig(2, 3);
  std::vector<nvcluster_Range>       ranges{{8, 5}, {0, 4}, {4, 3}};
  nvcluster_Segments                 segments{ranges.data(), 3};
  ScopedContext                      context;
  nvcluster::SegmentedClusterStorage storage;
  ASSERT_EQ(nvcluster::generateSegmentedClusters(context.context, config, items.input(), segments, storage),
            NVCLUSTER_SUCCESS);
  ASSERT_EQ(storage.segmentClusterRanges.size(), 3u);
  EXPECT_EQ(storage.segmentClusterRanges[0].offset, 0u);
  EXPECT_EQ(storage.segmentClusterRanges[0].count, 2u);
  EXPECT_EQ(storage.segmentClusterRanges[1].offset, 2u);
  EXPECT_EQ(storage.segmentClusterRanges[1].count, 2u);
  EXPECT_EQ(storage.segmentClusterRanges[2].offset, 4u);
  EXPECT_EQ(storage.segmentClusterRanges[2].count, 1u);
  EXPECT_EQ(storage.clusterItemRanges[0].offset, 8u);  // segment {8, 5}'s clusters come first
  EXPECT_EQ(storage.clusterItemRanges[2].offset, 0u);
  EXPECT_EQ(storage.clusterItemRanges[4].offset, 4u);
  EXPECT_EQ(storage.items[7], 7u);
  // Boxes in a row are already sorted: every item stays where it was.
  for(uint32_t k = 0; k < 13; ++k)
    EXPECT_EQ(storage.items[k], k);
  expectValidClustering(items, config, storage.clusterItemRanges, storage.items, ranges, storage.segmentClusterRanges);
}

TEST(Clusters, EmptySegment)
{
  Items                              items  = randomBoxes(20, 2, 1.0f);
  const nvcluster_Config             config = makeConfig(2, 4);
  std::vector<nvcluster_Range>       ranges{{0, 10}, {10, 0}, {10, 10}};
  nvcluster_Segments                 segments{ranges.data(), 3};
  ScopedContext                      context;
  nvcluster::SegmentedClusterStorage storage;
  ASSERT_EQ(nvcluster::generateSegmentedClusters(context.context, config, items.input(), segments, storage),
            NVCLUSTER_SUCCESS);
  EXPECT_EQ(storage.segmentClusterRanges[1].count, 0u);
  expectValidClustering(items, config, storage.clusterItemRanges, storage.items, ranges, storage.segmentClusterRanges);
}

TEST(Clusters, OverlapCostSeparatesInterleavedGroups)
{
  // Two groups along x: four thin tall boxes at x = 0..4 and four at x = 100..104.
  // At [4, 4] the only admissible cut is 4 | 4, along x it separates the groups.
  Items items;
  for(int i = 0; i < 4; ++i)
    items.add(box({float(i), 0, 0}, {float(i) + 1, 10, 1}));
  for(int i = 0; i < 4; ++i)
    items.add(box({100.0f + float(i), 0, 0}, {101.0f + float(i), 10, 1}));
  nvcluster::ClusterStorage result = cluster(items, makeConfig(4, 4));
  ASSERT_EQ(result.clusterItemRanges.size(), 2u);
  EXPECT_EQ(result.items, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 6, 7}));
}

namespace {

struct PropertyCase
{
  std::string name;
  Items       items;
};

std::vector<PropertyCase> generatedCases()
{
  std::vector<PropertyCase> cases;
  cases.push_back({"random boxes", randomBoxes(5000, 11, 3.0f)});
  cases.push_back({"random large boxes", randomBoxes(3001, 12, 60.0f)});
  cases.push_back({"equal centroids", duplicateCentroids(4000, 37, 13)});
  cases.push_back({"all centroids equal", duplicateCentroids(777, 1, 14)});
  cases.push_back({"zero-size boxes", zeroSizeBoxes(3000, 15)});
  cases.push_back({"icosphere", icosphere(4).items()});
  cases.push_back({"grid", gridMesh(40, 37).items()});
  return cases;
}

std::vector<nvcluster_Config> propertyConfigs()
{
  return {makeConfig(1, 1),
          makeConfig(1, 128),
          makeConfig(32, 128),
          makeConfig(128, 128, 0, 0),
          makeConfig(10, 10),
          makeConfig(5, 10, 0.5f, 0.5f),
          makeConfig(7, 9, 1.0f, 0.0f),
          makeConfig(32, 128, 0.1f, 0.1f, 1000),
          makeConfig(64, 64, 0.1f, 0.1f, 300),
          makeConfig(1, 3, 0.0f, 1.0f)};
}

}  // namespace

TEST(Properties, GeneratedInputs)
{
  for(const PropertyCase& c : generatedCases())
    for(const nvcluster_Config& config : propertyConfigs())
    {
      SCOPED_TRACE(c.name + " [" + std::to_string(config.minClusterSize) + "," + std::to_string(config.maxClusterSize) +
                   "] presplit " + std::to_string(config.preSplitThreshold));
      nvcluster::ClusterStorage result = cluster(c.items, config);
      expectValidClustering(c.items, config, result.clusterItemRanges, result.items);
    }
}

TEST(Determinism, GeneratedInputs)
{
  // Large enough for the parallel paths (nodes of 32K+ items) to run.
  expectDeterministic(duplicateCentroids(200000, 5000, 21), makeConfig(32, 128));
  expectDeterministic(randomBoxes(150000, 22, 1.0f), makeConfig(1, 64, 0.5f, 0.5f));
  expectDeterministic(gridMesh(300, 300).items(), makeConfig(128, 128, 0.0f, 0.0f, 20000));
}
