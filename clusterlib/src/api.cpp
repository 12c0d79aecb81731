// The C boundary: every argument is validated here, once, and turned into a
// specific result code; the algorithm behind it trusts its spans.
#include <nvcluster/nvcluster.h>

#include "bisection.hpp"
#include "parallel.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <vector>

#if !defined(NVCLUSTER_BUILDER_COMPILING)
#error NVCLUSTER_BUILDER_COMPILING must be defined when building the library
#endif

struct nvcluster_Context_t
{
  uint32_t       version     = 0;
  nvcluster_Bool parallelize = NVCLUSTER_FALSE;
};

namespace {

bool hasVertexLimit(const nvcluster_Config& config)
{
  return config.maxClusterVertices != 0u && config.maxClusterVertices != ~0u;
}

bool hasConnections(const nvcluster_Input& input)
{
  return input.itemConnectionRanges || input.connectionTargetItems || input.connectionWeights ||
         input.connectionVertexBits;
}

bool validClusterSizes(const nvcluster_Config& config)
{
  return config.minClusterSize != 0 && config.maxClusterSize != 0 && config.minClusterSize <= config.maxClusterSize;
}

// The cluster-count bound of one segment of n items (see nvcluster.h).
uint64_t clusterBound(const nvcluster_Config& config, uint64_t n)
{
  if(hasVertexLimit(config))
    return n;
  const uint64_t minSize  = config.minClusterSize;
  const uint64_t preSplit = config.preSplitThreshold;
  const uint64_t extra    = preSplit == 0 ? 0 : (n + preSplit - 1) / preSplit;
  return std::min(n, (n + minSize - 1) / minSize + extra);
}

nvcluster_Result checkRequirementArgs(nvcluster_Context context, const nvcluster_Config* config, const void* output)
{
  if(context == nullptr)
    return NVCLUSTER_ERROR_NULL_CONTEXT;
  if(config == nullptr)
    return NVCLUSTER_ERROR_NULL_INPUT;
  if(output == nullptr)
    return NVCLUSTER_ERROR_NULL_OUTPUT;
  if(!validClusterSizes(*config))
    return NVCLUSTER_ERROR_INVALID_CONFIG_CLUSTER_SIZES;
  if(hasVertexLimit(*config) && config->maxClusterVertices < config->itemVertexCount)
    return NVCLUSTER_ERROR_MAX_VERTICES_LESS_THAN_ITEM_VERTICES;
  return NVCLUSTER_SUCCESS;
}

// Segments inside [0, itemCount) and pairwise disjoint.
nvcluster_Result checkSegments(const nvcluster_Segments& segments, uint32_t itemCount)
{
  if(segments.segmentCount > 0 && segments.segmentItemRanges == nullptr)
    return NVCLUSTER_ERROR_SEGMENT_COUNT_MISMATCH;
  std::vector<nvcluster_Range> sorted;
  sorted.reserve(segments.segmentCount);
  for(uint32_t s = 0; s < segments.segmentCount; ++s)
  {
    const nvcluster_Range r = segments.segmentItemRanges[s];
    if(uint64_t(r.offset) + uint64_t(r.count) > itemCount)
      return NVCLUSTER_ERROR_SEGMENT_AND_ITEM_COUNT_CONTRADICTION;
    if(r.count > 0)
      sorted.push_back(r);
  }
  std::sort(sorted.begin(), sorted.end(), [](nvcluster_Range a, nvcluster_Range b) { return a.offset < b.offset; });
  for(size_t k = 1; k < sorted.size(); ++k)
    if(sorted[k - 1].offset + sorted[k - 1].count > sorted[k].offset)
      return NVCLUSTER_ERROR_OVERLAPPING_SEGMENTS;
  return NVCLUSTER_SUCCESS;
}

bool finite3(const float* v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// Non-finite coordinates first, then inverted boxes; checked in parallel
// chunks, with the first failing chunk's code reported, so the answer does not
// depend on the thread count.
nvcluster_Result checkSpatialValues(bool parallel, const nvcluster_Input& input,
                                    std::span<const nvcluster_Range> segments)
{
  constexpr uint32_t kChunk = 65536;
  for(const nvcluster_Range& r : segments)
  {
    std::vector<nvcluster_Result> results(nvcluster::chunkCountOf(r.count, kChunk), NVCLUSTER_SUCCESS);
    nvcluster::forEachRange(parallel, r.count, kChunk, [&](nvcluster::ChunkRange chunk) {
      const uint32_t begin     = r.offset + uint32_t(chunk.begin);
      const uint32_t end       = r.offset + uint32_t(chunk.end);
      bool           nonFinite = false, inverted = false;
      for(uint32_t i = begin; i < end; ++i)
      {
        const nvcluster_AABB&  b = input.itemBoundingBoxes[i];
        const nvcluster_Vec3f& p = input.itemCentroids[i];
        const float            centroid[3]{p.x, p.y, p.z};
        nonFinite |= !finite3(b.bboxMin) || !finite3(b.bboxMax) || !finite3(centroid);
        inverted |= b.bboxMin[0] > b.bboxMax[0] || b.bboxMin[1] > b.bboxMax[1] || b.bboxMin[2] > b.bboxMax[2];
      }
      results[chunk.index] = nonFinite ? NVCLUSTER_ERROR_NON_FINITE_INPUT
                                       : (inverted ? NVCLUSTER_ERROR_INVERTED_BOUNDING_BOX : NVCLUSTER_SUCCESS);
    });
    const bool anyNonFinite =
        std::find(results.begin(), results.end(), NVCLUSTER_ERROR_NON_FINITE_INPUT) != results.end();
    if(anyNonFinite)
      return NVCLUSTER_ERROR_NON_FINITE_INPUT;
    for(nvcluster_Result result : results)
      if(result != NVCLUSTER_SUCCESS)
        return result;
  }
  return NVCLUSTER_SUCCESS;
}

// nv_cluster_builder's validation order, so the same bad call gets the same
// code, then clusterlib's own checks of the values (doc/algorithm.md, "The C
// boundary").
nvcluster_Result checkBuildInput(const nvcluster_Config& config, const nvcluster_Input& input,
                                 const nvcluster_OutputClusters& output)
{
  if(input.itemCount > 0 && input.itemBoundingBoxes == nullptr)
    return NVCLUSTER_ERROR_MISSING_SPATIAL_BOUNDING_BOXES;
  if(input.itemCount > 0 && input.itemCentroids == nullptr)
    return NVCLUSTER_ERROR_MISSING_SPATIAL_CENTROIDS;
  if(input.itemVertices)
  {
    if(hasConnections(input))
      return NVCLUSTER_ERROR_BOTH_CONNECTIONS_AND_VERTICES_PROVIDED;
    if(config.itemVertexCount == 0)
      return NVCLUSTER_ERROR_ITEM_VERTICES_WITHOUT_PER_ITEM_VERTEX_COUNT;
    if(input.vertexCount == 0)
      return NVCLUSTER_ERROR_ITEM_VERTICES_WITHOUT_VERTEX_COUNT;
  }
  else
  {
    if(hasConnections(input) && input.vertexCount != 0)
      return NVCLUSTER_ERROR_BOTH_CONNECTIONS_AND_VERTEX_COUNT_PROVIDED;
    if(input.connectionCount > 0 && input.connectionWeights == nullptr && input.connectionVertexBits == nullptr)
      return NVCLUSTER_ERROR_NO_CONNECTION_ATTRIBUTES;
    // User vertex bits work with a limit (difference 2 in doc/algorithm.md, "The
    // C boundary"): only a limit with no way to count vertices is refused.
    // Connection ranges of zero connections need no bits: every item stands
    // alone, as in a triangle soup, and nv_cluster_builder accepts it.
    const bool canCountVertices =
        input.connectionVertexBits != nullptr || (input.itemConnectionRanges != nullptr && input.connectionCount == 0);
    if(hasVertexLimit(config) && !canCountVertices)
      return NVCLUSTER_ERROR_MAX_CLUSTER_VERTICES_WITHOUT_CONNECTION_BITS;
  }
  if(!validClusterSizes(config))
    return NVCLUSTER_ERROR_INVALID_CONFIG_CLUSTER_SIZES;
  if(output.itemCount != input.itemCount)
    return NVCLUSTER_ERROR_INVALID_OUTPUT_ITEM_INDICES_SIZE;
  if(input.itemCount > 0 && output.items == nullptr)
    return NVCLUSTER_ERROR_NULL_OUTPUT;
  if(output.clusterCount > 0 && output.clusterItemRanges == nullptr)
    return NVCLUSTER_ERROR_NULL_OUTPUT;
  const bool usesConnections = input.connectionWeights != nullptr || (hasVertexLimit(config) && !input.itemVertices);
  if(usesConnections && input.itemConnectionRanges == nullptr)
    return NVCLUSTER_ERROR_SPATIAL_AND_CONNECTIONS_ITEM_COUNT_MISMATCH;
  if(hasVertexLimit(config) && config.maxClusterVertices < config.itemVertexCount)
    return NVCLUSTER_ERROR_MAX_VERTICES_LESS_THAN_ITEM_VERTICES;
  const bool usesVertices = hasVertexLimit(config) || input.itemVertices || input.connectionVertexBits;
  if(usesVertices && config.itemVertexCount > 8)
    return NVCLUSTER_ERROR_ITEM_VERTEX_COUNT_OVERFLOW;
  // Positions inside a node are signed 32-bit in the sweep; vertex indices of
  // all items must be addressable with 32 bits.
  if(input.itemCount > uint32_t(INT32_MAX))
    return NVCLUSTER_ERROR_INPUT_TOO_LARGE;
  if(input.itemVertices && uint64_t(input.itemCount) * config.itemVertexCount > 0xffffffffull)
    return NVCLUSTER_ERROR_INPUT_TOO_LARGE;
  // clusterlib's own: a NaN cost makes every split compare false, a negative
  // or infinite one rewards or forbids what the weights only trade off.
  for(float cost : {config.costUnderfill, config.costOverlap, config.costUnderfillVertices})
    if(!std::isfinite(cost) || cost < 0.0f)
      return NVCLUSTER_ERROR_INVALID_COST;
  return NVCLUSTER_SUCCESS;
}

// The values of the optional connectivity: every range inside connectionCount,
// every target an item, every weight finite and >= 0, every vertex index below
// vertexCount. Self-connections are tolerated and ignored.
nvcluster_Result checkConnectivityValues(const nvcluster_Config& config, const nvcluster_Input& input)
{
  if(input.itemConnectionRanges)
  {
    if(input.connectionCount > 0 && input.connectionTargetItems == nullptr)
      return NVCLUSTER_ERROR_SPATIAL_AND_CONNECTIONS_ITEM_COUNT_MISMATCH;
    for(uint32_t i = 0; i < input.itemCount; ++i)
    {
      const nvcluster_Range r = input.itemConnectionRanges[i];
      if(uint64_t(r.offset) + r.count > input.connectionCount)
        return NVCLUSTER_ERROR_CONNECTION_RANGE_OUT_OF_BOUNDS;
    }
    for(uint32_t c = 0; c < input.connectionCount; ++c)
      if(input.connectionTargetItems[c] >= input.itemCount)
        return NVCLUSTER_ERROR_CONNECTION_TARGET_OUT_OF_BOUNDS;
  }
  if(input.connectionWeights)
    for(uint32_t c = 0; c < input.connectionCount; ++c)
      if(!std::isfinite(input.connectionWeights[c]) || input.connectionWeights[c] < 0.0f)
        return NVCLUSTER_ERROR_INVALID_CONNECTION_WEIGHT;
  if(input.itemVertices)
  {
    const uint64_t count = uint64_t(input.itemCount) * config.itemVertexCount;
    for(uint64_t k = 0; k < count; ++k)
      if(input.itemVertices[k] >= input.vertexCount)
        return NVCLUSTER_ERROR_ITEM_VERTEX_OUT_OF_BOUNDS;
  }
  return NVCLUSTER_SUCCESS;
}

nvcluster_Result build(nvcluster_Context context, const nvcluster_Config& config, const nvcluster_Input& input,
                       std::span<const nvcluster_Range> segments, nvcluster_OutputClusters& output,
                       nvcluster_Range* clusterSegments)
{
  const bool parallel = context->parallelize != NVCLUSTER_FALSE;
  if(nvcluster_Result r = checkSpatialValues(parallel, input, segments); r != NVCLUSTER_SUCCESS)
    return r;
  if(nvcluster_Result r = checkConnectivityValues(config, input); r != NVCLUSTER_SUCCESS)
    return r;

  // A vertex limit that cannot bind (every cluster of maxClusterSize items
  // fits) makes the build purely spatial.
  const bool limitCannotBind =
      uint64_t(config.maxClusterSize) * uint64_t(config.itemVertexCount) <= uint64_t(config.maxClusterVertices);
  const bool vertexLimit = hasVertexLimit(config) && !limitCannotBind;

  nvcluster::BisectionConfig bisection;
  bisection.minClusterSize        = config.minClusterSize;
  bisection.maxClusterSize        = config.maxClusterSize;
  bisection.costUnderfill         = config.costUnderfill;
  bisection.costOverlap           = config.costOverlap;
  bisection.preSplitThreshold     = config.preSplitThreshold;
  bisection.maxClusterVertices    = vertexLimit ? config.maxClusterVertices : 0;
  bisection.costUnderfillVertices = config.costUnderfillVertices;
  bisection.itemVertexCount       = config.itemVertexCount;
  nvcluster::BisectionInput bisectionInput{
      {input.itemBoundingBoxes, input.itemCount}, {input.itemCentroids, input.itemCount}, {}};
  nvcluster::Clustering      clustering;
  nvcluster::MeshConnections meshConnections;
  try
  {
    if(input.itemVertices)
    {
      // Connections from shared vertices, only where a limit can bind.
      if(vertexLimit)
      {
        meshConnections = nvcluster::makeMeshConnections(
            parallel, {input.itemVertices, size_t(input.itemCount) * config.itemVertexCount}, input.itemCount,
            config.itemVertexCount, input.vertexCount);
        bisectionInput.connections = meshConnections.view();
      }
    }
    else if(input.itemConnectionRanges && (input.connectionWeights || vertexLimit))
    {
      nvcluster::Connections& c = bisectionInput.connections;
      c.ranges                  = {input.itemConnectionRanges, input.itemCount};
      c.targets                 = {input.connectionTargetItems, input.connectionCount};
      if(input.connectionWeights)
        c.weights = {input.connectionWeights, input.connectionCount};
      if(input.connectionVertexBits)
        c.vertexBits = {input.connectionVertexBits, input.connectionCount};
    }
    const nvcluster_Result r = nvcluster::buildClusters(parallel, bisection, bisectionInput, segments,
                                                        {output.items, input.itemCount}, clustering);
    if(r != NVCLUSTER_SUCCESS)
      return r;
  }
  catch(const std::bad_alloc&)
  {
    return NVCLUSTER_ERROR_OUT_OF_MEMORY;
  }
  if(clustering.clusterItemRanges.size() > output.clusterCount)
    return NVCLUSTER_ERROR_OUTPUT_CLUSTER_CAPACITY_TOO_SMALL;
  std::copy(clustering.clusterItemRanges.begin(), clustering.clusterItemRanges.end(), output.clusterItemRanges);
  if(clusterSegments)
    std::copy(clustering.segmentClusterRanges.begin(), clustering.segmentClusterRanges.end(), clusterSegments);
  output.clusterCount = uint32_t(clustering.clusterItemRanges.size());
  output.itemCount    = input.itemCount;
  return NVCLUSTER_SUCCESS;
}

}  // namespace

extern "C" {

uint32_t nvclusterVersion(void)
{
  return NVCLUSTER_VERSION;
}

const char* nvclusterResultString(nvcluster_Result result)
{
  switch(result)
  {
#define NVCLUSTER_NAME(code)                                                                                           \
  case code:                                                                                                           \
    return #code;
  case NVCLUSTER_SUCCESS:
    return "SUCCESS";
    NVCLUSTER_NAME(NVCLUSTER_ERROR_CONTEXT_VERSION_MISMATCH)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_INVALID_CONFIG_CLUSTER_SIZES)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_MISSING_SPATIAL_BOUNDING_BOXES)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_MISSING_SPATIAL_CENTROIDS)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_INVALID_OUTPUT_ITEM_INDICES_SIZE)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_SPATIAL_AND_CONNECTIONS_ITEM_COUNT_MISMATCH)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_SEGMENT_AND_ITEM_COUNT_CONTRADICTION)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_SEGMENT_COUNT_MISMATCH)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_MAX_CLUSTER_VERTICES_WITHOUT_CONNECTION_BITS)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_MAX_VERTICES_LESS_THAN_ITEM_VERTICES)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_NO_CONNECTION_ATTRIBUTES)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_ITEM_VERTEX_COUNT_OVERFLOW)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_BOTH_CONNECTIONS_AND_VERTICES_PROVIDED)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_BOTH_CONNECTIONS_AND_VERTEX_COUNT_PROVIDED)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_ITEM_VERTICES_WITHOUT_PER_ITEM_VERTEX_COUNT)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_ITEM_VERTICES_WITHOUT_VERTEX_COUNT)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_NULL_INPUT)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_NULL_CONTEXT)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_NULL_OUTPUT)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_INTERNAL_MULTIPLE_UNDERFLOW)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_NON_FINITE_INPUT)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_INVERTED_BOUNDING_BOX)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_OUTPUT_CLUSTER_CAPACITY_TOO_SMALL)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_OVERLAPPING_SEGMENTS)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_CONNECTION_RANGE_OUT_OF_BOUNDS)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_CONNECTION_TARGET_OUT_OF_BOUNDS)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_ITEM_VERTEX_OUT_OF_BOUNDS)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_INPUT_TOO_LARGE)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_INVALID_CONNECTION_WEIGHT)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_OUT_OF_MEMORY)
    NVCLUSTER_NAME(NVCLUSTER_ERROR_INVALID_COST)
#undef NVCLUSTER_NAME
  }
  return "<invalid nvcluster_Result>";
}

nvcluster_Result nvclusterCreateContext(const nvcluster_ContextCreateInfo* info, nvcluster_Context* context)
{
  if(info == nullptr)
    return NVCLUSTER_ERROR_NULL_INPUT;
  if(context == nullptr)
    return NVCLUSTER_ERROR_NULL_CONTEXT;
  if(info->version != NVCLUSTER_VERSION)
    return NVCLUSTER_ERROR_CONTEXT_VERSION_MISMATCH;
  nvcluster_Context created = new(std::nothrow) nvcluster_Context_t{info->version, info->parallelize};
  if(created == nullptr)
    return NVCLUSTER_ERROR_OUT_OF_MEMORY;
  *context = created;
  return NVCLUSTER_SUCCESS;
}

nvcluster_Result nvclusterDestroyContext(nvcluster_Context context)
{
  if(context == nullptr)
    return NVCLUSTER_ERROR_NULL_CONTEXT;
  delete context;
  return NVCLUSTER_SUCCESS;
}

nvcluster_Result nvclusterGetRequirements(nvcluster_Context context, const nvcluster_Config* config, uint32_t itemCount,
                                          nvcluster_Counts* outputRequiredCounts)
{
  if(nvcluster_Result r = checkRequirementArgs(context, config, outputRequiredCounts); r != NVCLUSTER_SUCCESS)
    return r;
  outputRequiredCounts->clusterCount = uint32_t(clusterBound(*config, itemCount));
  return NVCLUSTER_SUCCESS;
}

nvcluster_Result nvclusterGetRequirementsSegmented(nvcluster_Context context, const nvcluster_Config* config,
                                                   uint32_t itemCount, const nvcluster_Segments* segments,
                                                   nvcluster_Counts* outputRequiredCounts)
{
  if(nvcluster_Result r = checkRequirementArgs(context, config, outputRequiredCounts); r != NVCLUSTER_SUCCESS)
    return r;
  if(segments == nullptr)
    return NVCLUSTER_ERROR_NULL_INPUT;
  if(nvcluster_Result r = checkSegments(*segments, itemCount); r != NVCLUSTER_SUCCESS)
    return r;
  uint64_t total = 0;  // disjoint segments: at most itemCount
  for(uint32_t s = 0; s < segments->segmentCount; ++s)
    total += clusterBound(*config, segments->segmentItemRanges[s].count);
  outputRequiredCounts->clusterCount = uint32_t(total);
  return NVCLUSTER_SUCCESS;
}

nvcluster_Result nvclusterBuild(nvcluster_Context context, const nvcluster_Config* config, const nvcluster_Input* input,
                                nvcluster_OutputClusters* outputClusters)
{
  if(context == nullptr)
    return NVCLUSTER_ERROR_NULL_CONTEXT;
  if(config == nullptr || input == nullptr)
    return NVCLUSTER_ERROR_NULL_INPUT;
  if(outputClusters == nullptr)
    return NVCLUSTER_ERROR_NULL_OUTPUT;
  if(nvcluster_Result r = checkBuildInput(*config, *input, *outputClusters); r != NVCLUSTER_SUCCESS)
    return r;
  const nvcluster_Range whole{0, input->itemCount};
  return build(context, *config, *input, {&whole, input->itemCount > 0 ? 1u : 0u}, *outputClusters, nullptr);
}

nvcluster_Result nvclusterBuildSegmented(nvcluster_Context context, const nvcluster_Config* config,
                                         const nvcluster_Input* input, const nvcluster_Segments* segments,
                                         nvcluster_OutputClusters* outputClusters, nvcluster_Range* clusterSegments)
{
  if(context == nullptr)
    return NVCLUSTER_ERROR_NULL_CONTEXT;
  if(config == nullptr || input == nullptr || segments == nullptr)
    return NVCLUSTER_ERROR_NULL_INPUT;
  if(outputClusters == nullptr || (clusterSegments == nullptr && segments->segmentCount > 0))
    return NVCLUSTER_ERROR_NULL_OUTPUT;
  if(nvcluster_Result r = checkBuildInput(*config, *input, *outputClusters); r != NVCLUSTER_SUCCESS)
    return r;
  if(nvcluster_Result r = checkSegments(*segments, input->itemCount); r != NVCLUSTER_SUCCESS)
    return r;
  return build(context, *config, *input, {segments->segmentItemRanges, segments->segmentCount}, *outputClusters,
               clusterSegments);
}

}  // extern "C"
