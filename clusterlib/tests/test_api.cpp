// The C boundary: requirement bounds, every result code, bad input.
#include "test_util.hpp"

#include <cmath>
#include <cstring>
#include <limits>

using namespace test;

namespace {

uint32_t requirement(uint32_t n, uint32_t minSize, uint32_t maxSize, uint32_t preSplit = 0, uint32_t maxVertices = ~0u)
{
  ScopedContext    context;
  nvcluster_Config config   = makeConfig(minSize, maxSize, 0.1f, 0.1f, preSplit);
  config.maxClusterVertices = maxVertices;
  nvcluster_Counts counts{};
  EXPECT_EQ(nvclusterGetRequirements(context.context, &config, n, &counts), NVCLUSTER_SUCCESS);
  return counts.clusterCount;
}

// A small valid build whose input and config each test breaks in one way.
struct BuildCase
{
  Items                        items    = randomBoxes(40, 7, 2.0f);
  nvcluster_Config             config   = makeConfig(4, 8);
  nvcluster_Input              input    = items.input();
  std::vector<nvcluster_Range> ranges   = std::vector<nvcluster_Range>(40);
  std::vector<uint32_t>        itemsOut = std::vector<uint32_t>(40);
  nvcluster_OutputClusters     output{ranges.data(), itemsOut.data(), 40, 40};
  ScopedContext                context;

  BuildCase() { input = items.input(); }
  nvcluster_Result build() { return nvclusterBuild(context.context, &config, &input, &output); }
};

}  // namespace

TEST(Requirements, WorkedValues)
{
  EXPECT_EQ(requirement(90, 10, 10), 9u);
  EXPECT_EQ(requirement(91, 10, 10), 10u);
  EXPECT_EQ(requirement(90, 5, 10), 18u);
  EXPECT_EQ(requirement(91, 5, 10), 19u);
  EXPECT_EQ(requirement(90, 5, 10, 89), 20u);
  EXPECT_EQ(requirement(90, 5, 10, 10), 27u);
  EXPECT_EQ(requirement(90, 10, 10, 89), 11u);
  EXPECT_EQ(requirement(90, 10, 10, 5), 27u);
  EXPECT_EQ(requirement(90, 10, 10, 0, 64), 90u);
  EXPECT_EQ(requirement(90, 1, 128, 0, 3), 90u);
  EXPECT_EQ(requirement(0, 1, 128), 0u);
  EXPECT_EQ(requirement(5, 10, 10), 1u);  // min(n, ...): one undersized cluster
}

TEST(Requirements, Segmented)
{
  ScopedContext                context;
  nvcluster_Config             config = makeConfig(10, 10);
  std::vector<nvcluster_Range> ranges{{0, 90}, {100, 91}, {90, 5}};
  nvcluster_Segments           segments{ranges.data(), uint32_t(ranges.size())};
  nvcluster_Counts             counts{};
  ASSERT_EQ(nvclusterGetRequirementsSegmented(context.context, &config, 200, &segments, &counts), NVCLUSTER_SUCCESS);
  EXPECT_EQ(counts.clusterCount, 9u + 10u + 1u);
  EXPECT_EQ(nvclusterGetRequirementsSegmented(context.context, &config, 190, &segments, &counts),
            NVCLUSTER_ERROR_SEGMENT_AND_ITEM_COUNT_CONTRADICTION);
}

TEST(ResultCodes, ValuesAndStrings)
{
  EXPECT_EQ(int(NVCLUSTER_SUCCESS), 0);
  EXPECT_EQ(int(NVCLUSTER_ERROR_SEGMENT_COUNT_MISMATCH), 8);
  EXPECT_EQ(int(NVCLUSTER_ERROR_NULL_OUTPUT), 19);
  EXPECT_EQ(int(NVCLUSTER_ERROR_INTERNAL_MULTIPLE_UNDERFLOW), 20);
  EXPECT_EQ(int(NVCLUSTER_ERROR_NON_FINITE_INPUT), 21);
  EXPECT_STREQ(nvclusterResultString(NVCLUSTER_SUCCESS), "SUCCESS");
  EXPECT_STREQ(nvclusterResultString(NVCLUSTER_ERROR_NULL_INPUT), "NVCLUSTER_ERROR_NULL_INPUT");
  EXPECT_STREQ(nvclusterResultString(NVCLUSTER_ERROR_OUT_OF_MEMORY), "NVCLUSTER_ERROR_OUT_OF_MEMORY");
  EXPECT_EQ(int(NVCLUSTER_ERROR_OUT_OF_MEMORY), 30);
  EXPECT_EQ(int(NVCLUSTER_ERROR_INVALID_COST), 31);  // appended after the last code
  EXPECT_STREQ(nvclusterResultString(NVCLUSTER_ERROR_INVALID_COST), "NVCLUSTER_ERROR_INVALID_COST");
  // One past the last code is outside the C++ enum's range of values (0..31)
  // now: test_c_api.c, in C, checks its string.
  EXPECT_EQ(nvclusterVersion(), 2u);
}

TEST(ResultCodes, Success)
{
  BuildCase c;
  EXPECT_EQ(c.build(), NVCLUSTER_SUCCESS);
}

TEST(ResultCodes, ContextVersionMismatch)
{
  nvcluster_ContextCreateInfo info{};
  info.version              = 1;
  nvcluster_Context context = nullptr;
  EXPECT_EQ(nvclusterCreateContext(&info, &context), NVCLUSTER_ERROR_CONTEXT_VERSION_MISMATCH);
  EXPECT_EQ(context, nullptr);
}

TEST(ResultCodes, InvalidConfigClusterSizes)
{
  for(auto [minSize, maxSize] : {std::pair{0u, 8u}, {4u, 0u}, {9u, 8u}})
  {
    BuildCase c;
    c.config = makeConfig(minSize, maxSize);
    EXPECT_EQ(c.build(), NVCLUSTER_ERROR_INVALID_CONFIG_CLUSTER_SIZES);
    nvcluster_Counts counts{};
    EXPECT_EQ(nvclusterGetRequirements(c.context.context, &c.config, 10, &counts),
              NVCLUSTER_ERROR_INVALID_CONFIG_CLUSTER_SIZES);
  }
}

TEST(ResultCodes, MissingSpatialBoundingBoxes)
{
  BuildCase c;
  c.input.itemBoundingBoxes = nullptr;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_MISSING_SPATIAL_BOUNDING_BOXES);
}

TEST(ResultCodes, MissingSpatialCentroids)
{
  BuildCase c;
  c.input.itemCentroids = nullptr;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_MISSING_SPATIAL_CENTROIDS);
}

TEST(ResultCodes, InvalidOutputItemIndicesSize)
{
  BuildCase c;
  c.output.itemCount = 39;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_INVALID_OUTPUT_ITEM_INDICES_SIZE);
}

TEST(ResultCodes, SpatialAndConnectionsItemCountMismatch)
{
  BuildCase             c;
  std::vector<float>    weights(4, 1.0f);
  std::vector<uint32_t> targets(4, 0);
  c.input.connectionWeights     = weights.data();
  c.input.connectionTargetItems = targets.data();
  c.input.connectionCount       = 4;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_SPATIAL_AND_CONNECTIONS_ITEM_COUNT_MISMATCH);
}

TEST(ResultCodes, SegmentAndItemCountContradiction)
{
  BuildCase          c;
  nvcluster_Range    range{30, 11};
  nvcluster_Segments segments{&range, 1};
  nvcluster_Range    clusterSegment{};
  EXPECT_EQ(nvclusterBuildSegmented(c.context.context, &c.config, &c.input, &segments, &c.output, &clusterSegment),
            NVCLUSTER_ERROR_SEGMENT_AND_ITEM_COUNT_CONTRADICTION);
  // offset + count overflowing 32 bits is a contradiction too, not a wrap.
  range = nvcluster_Range{0xfffffff0u, 0x20u};
  EXPECT_EQ(nvclusterBuildSegmented(c.context.context, &c.config, &c.input, &segments, &c.output, &clusterSegment),
            NVCLUSTER_ERROR_SEGMENT_AND_ITEM_COUNT_CONTRADICTION);
}

TEST(ResultCodes, SegmentCountMismatch)
{
  BuildCase          c;
  nvcluster_Segments segments{nullptr, 2};
  nvcluster_Range    clusterSegments[2];
  EXPECT_EQ(nvclusterBuildSegmented(c.context.context, &c.config, &c.input, &segments, &c.output, clusterSegments),
            NVCLUSTER_ERROR_SEGMENT_COUNT_MISMATCH);
}

TEST(ResultCodes, MaxClusterVerticesWithoutConnectionBits)
{
  BuildCase c;
  c.config.maxClusterVertices = 12;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_MAX_CLUSTER_VERTICES_WITHOUT_CONNECTION_BITS);
}

TEST(ResultCodes, MaxVerticesLessThanItemVertices)
{
  BuildCase c;
  c.config.maxClusterVertices = 2;
  nvcluster_Counts counts{};
  EXPECT_EQ(nvclusterGetRequirements(c.context.context, &c.config, 40, &counts),
            NVCLUSTER_ERROR_MAX_VERTICES_LESS_THAN_ITEM_VERTICES);
  std::vector<uint32_t> vertices(120);
  for(uint32_t k = 0; k < 120; ++k)
    vertices[k] = k;
  c.input.itemVertices = vertices.data();
  c.input.vertexCount  = 120;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_MAX_VERTICES_LESS_THAN_ITEM_VERTICES);
}

TEST(ResultCodes, NoConnectionAttributes)
{
  BuildCase                    c;
  std::vector<nvcluster_Range> ranges(40, nvcluster_Range{0, 0});
  std::vector<uint32_t>        targets(4, 0);
  c.input.itemConnectionRanges  = ranges.data();
  c.input.connectionTargetItems = targets.data();
  c.input.connectionCount       = 4;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_NO_CONNECTION_ATTRIBUTES);
}

TEST(ResultCodes, ItemVertexCountOverflow)
{
  BuildCase             c;
  std::vector<uint32_t> vertices(40 * 9, 0);
  c.input.itemVertices     = vertices.data();
  c.input.vertexCount      = 1;
  c.config.itemVertexCount = 9;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_ITEM_VERTEX_COUNT_OVERFLOW);
}

TEST(ResultCodes, BothConnectionsAndVerticesProvided)
{
  BuildCase                    c;
  std::vector<uint32_t>        vertices(120, 0);
  std::vector<nvcluster_Range> ranges(40);
  c.input.itemVertices         = vertices.data();
  c.input.vertexCount          = 1;
  c.input.itemConnectionRanges = ranges.data();
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_BOTH_CONNECTIONS_AND_VERTICES_PROVIDED);
}

TEST(ResultCodes, BothConnectionsAndVertexCountProvided)
{
  BuildCase                    c;
  std::vector<nvcluster_Range> ranges(40);
  c.input.itemConnectionRanges = ranges.data();
  c.input.vertexCount          = 10;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_BOTH_CONNECTIONS_AND_VERTEX_COUNT_PROVIDED);
}

TEST(ResultCodes, ItemVerticesWithoutPerItemVertexCount)
{
  BuildCase             c;
  std::vector<uint32_t> vertices(120, 0);
  c.input.itemVertices     = vertices.data();
  c.input.vertexCount      = 1;
  c.config.itemVertexCount = 0;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_ITEM_VERTICES_WITHOUT_PER_ITEM_VERTEX_COUNT);
}

TEST(ResultCodes, ItemVerticesWithoutVertexCount)
{
  BuildCase             c;
  std::vector<uint32_t> vertices(120, 0);
  c.input.itemVertices = vertices.data();
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_ITEM_VERTICES_WITHOUT_VERTEX_COUNT);
}

TEST(ResultCodes, NullInput)
{
  BuildCase c;
  EXPECT_EQ(nvclusterBuild(c.context.context, &c.config, nullptr, &c.output), NVCLUSTER_ERROR_NULL_INPUT);
  // A null config is refused, not dereferenced (the reference reads it).
  EXPECT_EQ(nvclusterBuild(c.context.context, nullptr, &c.input, &c.output), NVCLUSTER_ERROR_NULL_INPUT);
  nvcluster_Counts counts{};
  EXPECT_EQ(nvclusterGetRequirements(c.context.context, nullptr, 4, &counts), NVCLUSTER_ERROR_NULL_INPUT);
  nvcluster_Context context = nullptr;
  EXPECT_EQ(nvclusterCreateContext(nullptr, &context), NVCLUSTER_ERROR_NULL_INPUT);
}

TEST(ResultCodes, NullContext)
{
  BuildCase c;
  EXPECT_EQ(nvclusterBuild(nullptr, &c.config, &c.input, &c.output), NVCLUSTER_ERROR_NULL_CONTEXT);
  EXPECT_EQ(nvclusterDestroyContext(nullptr), NVCLUSTER_ERROR_NULL_CONTEXT);
  nvcluster_ContextCreateInfo info{};
  EXPECT_EQ(nvclusterCreateContext(&info, nullptr), NVCLUSTER_ERROR_NULL_CONTEXT);
}

TEST(ResultCodes, NullOutput)
{
  BuildCase c;
  EXPECT_EQ(nvclusterBuild(c.context.context, &c.config, &c.input, nullptr), NVCLUSTER_ERROR_NULL_OUTPUT);
  nvcluster_Range    range{0, 40};
  nvcluster_Segments segments{&range, 1};
  EXPECT_EQ(nvclusterBuildSegmented(c.context.context, &c.config, &c.input, &segments, &c.output, nullptr),
            NVCLUSTER_ERROR_NULL_OUTPUT);
  c.output.items = nullptr;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_NULL_OUTPUT);
}

TEST(ResultCodes, InternalMultipleUnderflowIsNotReturnedWhereTheReferenceFails)
{
  // The reference allows one undersized cluster per call and so fails here:
  // three odd-sized segments at [10, 10] each need one undersized cluster.
  Items                              items  = randomBoxes(95, 3, 1.0f);
  nvcluster_Config                   config = makeConfig(10, 10);
  std::vector<nvcluster_Range>       ranges{{0, 31}, {31, 32}, {63, 32}};
  nvcluster_Segments                 segments{ranges.data(), 3};
  ScopedContext                      context;
  nvcluster::SegmentedClusterStorage storage;
  EXPECT_EQ(nvcluster::generateSegmentedClusters(context.context, config, items.input(), segments, storage),
            NVCLUSTER_SUCCESS);
  expectValidClustering(items, config, storage.clusterItemRanges, storage.items, ranges, storage.segmentClusterRanges);

  // min == max with pre-splitting on a large input (the reference's median
  // leaves can each need an undersized cluster).
  Items                     big      = randomBoxes(100003, 4, 0.5f);
  nvcluster_Config          preSplit = makeConfig(64, 64, 0.1f, 0.1f, 10000);
  nvcluster::ClusterStorage s;
  EXPECT_EQ(nvcluster::generateClusters(context.context, preSplit, big.input(), s), NVCLUSTER_SUCCESS);
  expectValidClustering(big, preSplit, s.clusterItemRanges, s.items);
}

TEST(ResultCodes, NonFiniteInput)
{
  for(float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                   -std::numeric_limits<float>::infinity()})
  {
    {
      BuildCase c;
      c.items.boxes[17].bboxMax[1] = bad;
      EXPECT_EQ(c.build(), NVCLUSTER_ERROR_NON_FINITE_INPUT);
    }
    {
      BuildCase c;
      c.items.centroids[39].z = bad;
      EXPECT_EQ(c.build(), NVCLUSTER_ERROR_NON_FINITE_INPUT);
    }
  }
}

TEST(ResultCodes, InvertedBoundingBox)
{
  BuildCase c;
  c.items.boxes[3].bboxMin[2] = c.items.boxes[3].bboxMax[2] + 1.0f;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_INVERTED_BOUNDING_BOX);
}

TEST(ResultCodes, OutputClusterCapacityTooSmallWritesNothingPastTheBuffer)
{
  BuildCase c;
  // 40 items at [4, 8] need at least 5 clusters. Offer 3, with canaries after.
  const nvcluster_Range        canary{0xdeadbeefu, 0xcafef00du};
  std::vector<nvcluster_Range> ranges(8, canary);
  c.output.clusterItemRanges = ranges.data();
  c.output.clusterCount      = 3;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_OUTPUT_CLUSTER_CAPACITY_TOO_SMALL);
  for(const nvcluster_Range& r : ranges)
  {
    EXPECT_EQ(r.offset, canary.offset);
    EXPECT_EQ(r.count, canary.count);
  }
}

TEST(ResultCodes, OverlappingSegments)
{
  BuildCase                    c;
  std::vector<nvcluster_Range> ranges{{20, 10}, {0, 21}};
  nvcluster_Segments           segments{ranges.data(), 2};
  nvcluster_Range              clusterSegments[2];
  EXPECT_EQ(nvclusterBuildSegmented(c.context.context, &c.config, &c.input, &segments, &c.output, clusterSegments),
            NVCLUSTER_ERROR_OVERLAPPING_SEGMENTS);
}

TEST(ResultCodes, ConnectionRangeOutOfBounds)
{
  BuildCase                    c;
  std::vector<nvcluster_Range> ranges(40, nvcluster_Range{0, 0});
  std::vector<uint32_t>        targets(4, 1);
  std::vector<float>           weights(4, 1.0f);
  ranges[5]                     = nvcluster_Range{2, 3};  // 2 + 3 > 4
  c.input.itemConnectionRanges  = ranges.data();
  c.input.connectionTargetItems = targets.data();
  c.input.connectionWeights     = weights.data();
  c.input.connectionCount       = 4;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_CONNECTION_RANGE_OUT_OF_BOUNDS);
}

TEST(ResultCodes, ConnectionTargetOutOfBounds)
{
  BuildCase                    c;
  std::vector<nvcluster_Range> ranges(40, nvcluster_Range{0, 0});
  std::vector<uint32_t>        targets{1, 40};
  std::vector<float>           weights(2, 1.0f);
  ranges[0]                     = nvcluster_Range{0, 2};
  c.input.itemConnectionRanges  = ranges.data();
  c.input.connectionTargetItems = targets.data();
  c.input.connectionWeights     = weights.data();
  c.input.connectionCount       = 2;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_CONNECTION_TARGET_OUT_OF_BOUNDS);
}

TEST(ResultCodes, InvalidConnectionWeight)
{
  BuildCase                    c;
  std::vector<nvcluster_Range> ranges(40, nvcluster_Range{0, 0});
  std::vector<uint32_t>        targets{1, 0};
  std::vector<float>           weights{1.0f, -1.0f};
  ranges[0]                     = nvcluster_Range{0, 1};
  ranges[1]                     = nvcluster_Range{1, 1};
  c.input.itemConnectionRanges  = ranges.data();
  c.input.connectionTargetItems = targets.data();
  c.input.connectionWeights     = weights.data();
  c.input.connectionCount       = 2;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_INVALID_CONNECTION_WEIGHT);
  weights[1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_INVALID_CONNECTION_WEIGHT);
}

TEST(ResultCodes, InvalidCost)
{
  // Each of the three costs, NaN, negative or infinite, is refused: a cost is a
  // finite weight of at least 0.
  for(float nvcluster_Config::*cost :
      {&nvcluster_Config::costUnderfill, &nvcluster_Config::costOverlap, &nvcluster_Config::costUnderfillVertices})
  {
    for(float bad : {std::numeric_limits<float>::quiet_NaN(), -1.0f, -std::numeric_limits<float>::denorm_min(),
                     std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()})
    {
      BuildCase c;
      c.config.*cost = bad;
      EXPECT_EQ(c.build(), NVCLUSTER_ERROR_INVALID_COST) << bad;
    }
    // Zero and large finite values are costs like any other.
    for(float good : {0.0f, 1e30f})
    {
      BuildCase c;
      c.config.*cost = good;
      EXPECT_EQ(c.build(), NVCLUSTER_SUCCESS) << good;
    }
  }
}

TEST(ResultCodes, ItemVertexOutOfBounds)
{
  BuildCase             c;
  std::vector<uint32_t> vertices(120, 0);
  vertices[77]         = 5;
  c.input.itemVertices = vertices.data();
  c.input.vertexCount  = 5;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_ITEM_VERTEX_OUT_OF_BOUNDS);
}

TEST(ResultCodes, InputTooLarge)
{
  // 2^29 items of 8 vertices would index 2^32 vertices: refused before any
  // array is read (the arrays here are far smaller than the counts claim).
  BuildCase             c;
  std::vector<uint32_t> vertices(8, 0);
  c.input.itemVertices     = vertices.data();
  c.input.vertexCount      = 1;
  c.input.itemCount        = 1u << 29;
  c.output.itemCount       = 1u << 29;
  c.config.itemVertexCount = 8;
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_INPUT_TOO_LARGE);
}

TEST(BadInput, ErrorsLeaveTheOutputCountsUnchanged)
{
  BuildCase c;
  c.items.boxes[0].bboxMin[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(c.build(), NVCLUSTER_ERROR_NON_FINITE_INPUT);
  EXPECT_EQ(c.output.clusterCount, 40u);
  EXPECT_EQ(c.output.itemCount, 40u);
}
