#include "fuzz_api.hpp"

#include <nvcluster/nvcluster.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace nvcluster::fuzz {
namespace {

// Reads values from the fuzz bytes, then zeros once they run out.
struct Reader
{
  const uint8_t* data;
  size_t         size;
  size_t         at = 0;

  uint32_t u32()
  {
    uint32_t v = 0;
    for(int b = 0; b < 4; ++b)
      v |= uint32_t(at < size ? data[at++] : 0) << (8 * b);
    return v;
  }
  uint32_t below(uint32_t n) { return n == 0 ? 0 : u32() % n; }
  float    coordinate()
  {
    const uint32_t kind = below(64);
    if(kind == 0)
      return std::numeric_limits<float>::quiet_NaN();
    if(kind == 1)
      return std::numeric_limits<float>::infinity();
    if(kind == 2)
      return 3.0e38f;  // areas overflow to infinity
    if(kind < 8)
      return float(below(4));  // many equal values
    return float(int32_t(u32() % 2001) - 1000) * 0.01f;
  }
  // A cost weight: usually one of 0, 0.25 ... 1, sometimes NaN, negative or infinite.
  float cost()
  {
    const uint32_t kind = below(256);
    if(kind == 0)
      return std::numeric_limits<float>::quiet_NaN();
    if(kind == 1)
      return -0.25f;
    if(kind == 2)
      return std::numeric_limits<float>::infinity();
    return float(kind % 5) * 0.25f;
  }
};

void require(bool condition, const char* what)
{
  if(!condition)
  {
    std::fprintf(stderr, "fuzz: guarantee broken: %s\n", what);
    std::abort();
  }
}

}  // namespace

bool fuzzOne(const uint8_t* data, size_t size)
{
  Reader in{data, size};

  nvcluster_Config config{};
  config.minClusterSize = in.below(16) == 0 ? 0 : 1 + in.below(9);
  config.maxClusterSize = in.below(8) == 0 ? ~0u : config.minClusterSize + in.below(20) - (in.below(16) == 0 ? 3 : 0);
  config.maxClusterVertices    = in.below(4) == 0 ? in.below(40) : ~0u;
  config.costUnderfill         = in.cost();
  config.costOverlap           = in.cost();
  config.costUnderfillVertices = in.below(4) == 0 ? in.cost() : 0.0f;
  const bool invalidCost       = !std::isfinite(config.costUnderfill) || config.costUnderfill < 0.0f ||
                           !std::isfinite(config.costOverlap) || config.costOverlap < 0.0f ||
                           !std::isfinite(config.costUnderfillVertices) || config.costUnderfillVertices < 0.0f;
  config.itemVertexCount   = in.below(8) == 0 ? in.below(10) : 3;
  config.preSplitThreshold = in.below(3) == 0 ? in.below(200) : 0;

  const uint32_t               itemCount = in.below(600);
  std::vector<nvcluster_AABB>  boxes(itemCount);
  std::vector<nvcluster_Vec3f> centroids(itemCount);
  const bool                   hostile = in.below(8) == 0;
  for(uint32_t i = 0; i < itemCount; ++i)
  {
    for(int k = 0; k < 3; ++k)
    {
      float a             = hostile ? in.coordinate() : float(in.below(1000)) * 0.1f;
      float b             = hostile ? in.coordinate() : a + float(in.below(30)) * 0.1f;
      boxes[i].bboxMin[k] = a;
      boxes[i].bboxMax[k] = b;
    }
    centroids[i] = {(boxes[i].bboxMin[0] + boxes[i].bboxMax[0]) * 0.5f,
                    (boxes[i].bboxMin[1] + boxes[i].bboxMax[1]) * 0.5f,
                    (boxes[i].bboxMin[2] + boxes[i].bboxMax[2]) * 0.5f};
  }

  nvcluster_Input input{};
  input.itemBoundingBoxes = in.below(32) == 0 ? nullptr : boxes.data();
  input.itemCentroids     = in.below(32) == 0 ? nullptr : centroids.data();
  input.itemCount         = itemCount;

  // Optional connectivity, possibly out of range.
  std::vector<nvcluster_Range>      ranges;
  std::vector<uint32_t>             targets;
  std::vector<float>                weights;
  std::vector<nvcluster_VertexBits> bits;
  std::vector<uint32_t>             vertices;
  const uint32_t                    connectivity = in.below(8);
  if(connectivity == 1)
  {
    const uint32_t connectionCount = in.below(2 * itemCount + 1);
    targets.resize(connectionCount);
    weights.resize(connectionCount);
    bits.resize(connectionCount);
    for(uint32_t c = 0; c < connectionCount; ++c)
    {
      targets[c] = in.below(itemCount + 2);
      weights[c] = float(in.below(4)) - (in.below(20) == 0 ? 5.0f : 0.0f);
      bits[c]    = nvcluster_VertexBits(in.below(256));
    }
    ranges.resize(itemCount);
    for(nvcluster_Range& r : ranges)
      r = {in.below(connectionCount + 2), in.below(4)};
    input.itemConnectionRanges  = ranges.data();
    input.connectionTargetItems = targets.data();
    input.connectionWeights     = in.below(2) ? weights.data() : nullptr;
    input.connectionVertexBits  = in.below(2) ? bits.data() : nullptr;
    input.connectionCount       = connectionCount;
  }
  else if(connectivity == 2 && config.itemVertexCount <= 8)
  {
    vertices.resize(size_t(itemCount) * config.itemVertexCount);
    const uint32_t vertexCount = in.below(3 * itemCount + 2);
    for(uint32_t& v : vertices)
      v = in.below(vertexCount + 1);
    input.itemVertices = vertices.data();
    input.vertexCount  = vertexCount;
  }

  nvcluster_ContextCreateInfo info{};
  info.parallelize          = in.below(2) ? NVCLUSTER_TRUE : NVCLUSTER_FALSE;
  nvcluster_Context context = nullptr;
  require(nvclusterCreateContext(&info, &context) == NVCLUSTER_SUCCESS, "context creation");

  // Segments: usually disjoint and in range (in any order), sometimes not.
  const uint32_t               segmentCount = in.below(5);
  std::vector<nvcluster_Range> segmentRanges(segmentCount);
  const bool                   wildSegments = in.below(4) == 0;
  uint32_t                     cursor       = 0;
  for(nvcluster_Range& r : segmentRanges)
  {
    if(wildSegments)
      r = {in.below(itemCount + 2), in.below(itemCount + 2)};
    else
    {
      r.offset = cursor + in.below(8);
      r.count  = r.offset <= itemCount ? in.below(itemCount - r.offset + 1) : 0;
      r.offset = std::min(r.offset, itemCount);
      cursor   = r.offset + r.count;
    }
  }
  if(segmentCount > 1 && in.below(2))
    std::swap(segmentRanges.front(), segmentRanges.back());
  const nvcluster_Segments segments{segmentRanges.data(), segmentCount};
  const bool               segmented = in.below(2) != 0;

  nvcluster_Counts       required{};
  const nvcluster_Result requirement =
      segmented ? nvclusterGetRequirementsSegmented(context, &config, itemCount, &segments, &required)
                : nvclusterGetRequirements(context, &config, itemCount, &required);
  // Capacity: the bound, or less; a guard zone after it must stay untouched.
  const bool                   shortOutput = in.below(4) == 0;
  const uint32_t               capacity    = requirement != NVCLUSTER_SUCCESS ? in.below(64)
                                             : shortOutput ? required.clusterCount - in.below(required.clusterCount / 2 + 1)
                                                           : required.clusterCount;
  constexpr uint32_t           kGuard      = 8;
  const nvcluster_Range        canary{0xdeadbeefu, 0xfeedfaceu};
  std::vector<nvcluster_Range> clusterRanges(capacity + kGuard, canary);
  std::vector<uint32_t>        items(itemCount + kGuard, 0xabababab);
  std::vector<nvcluster_Range> clusterSegments(segmentCount + kGuard, canary);
  nvcluster_OutputClusters     output{clusterRanges.data(), items.data(), capacity, itemCount};

  const nvcluster_Result result =
      segmented ? nvclusterBuildSegmented(context, &config, &input, &segments, &output, clusterSegments.data())
                : nvclusterBuild(context, &config, &input, &output);
  require(std::strlen(nvclusterResultString(result)) > 0, "result string");
  require(!invalidCost || result != NVCLUSTER_SUCCESS, "a build with a NaN, negative or infinite cost succeeded");
  for(uint32_t g = 0; g < kGuard; ++g)
  {
    require(std::memcmp(&clusterRanges[capacity + g], &canary, sizeof(canary)) == 0, "write past the cluster capacity");
    require(items[itemCount + g] == 0xabababab, "write past the items");
    require(std::memcmp(&clusterSegments[segmentCount + g], &canary, sizeof(canary)) == 0, "write past the segments");
  }
  if(result == NVCLUSTER_SUCCESS)
  {
    require(requirement == NVCLUSTER_SUCCESS, "a build succeeded where its requirements did not");
    require(output.clusterCount <= required.clusterCount, "more clusters than the bound");
    std::vector<uint8_t> seen(itemCount, 0);
    for(uint32_t k = 0; k < itemCount; ++k)
    {
      require(items[k] < itemCount && !seen[items[k]], "items are a permutation");
      seen[items[k]] = 1;
    }
    uint64_t total = 0;
    for(uint32_t c = 0; c < output.clusterCount; ++c)
    {
      const nvcluster_Range r = clusterRanges[c];
      require(r.count > 0 && uint64_t(r.offset) + r.count <= itemCount, "cluster range inside the items");
      require(r.count <= config.maxClusterSize, "cluster size within the maximum");
      total += r.count;
    }
    require(total <= itemCount, "clusters do not share items");
  }
  require(nvclusterDestroyContext(context) == NVCLUSTER_SUCCESS, "context destruction");
  return result == NVCLUSTER_SUCCESS;
}

}  // namespace nvcluster::fuzz
