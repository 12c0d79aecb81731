#include "cluster/clusterlib_clustering.hpp"

#include "cluster/clusterlib_input.hpp"

#include <nvcluster/nvcluster_storage.hpp>

#include <string>

namespace clusterlab {

ClusterlibError::ClusterlibError(nvcluster_Result result)
    : std::runtime_error(std::string("clusterlib: ") + nvclusterResultString(result)), m_result(result)
{
}

nvcluster_Config nvclusterConfig(const ClusterSettings& s)
{
  nvcluster_Config config{};
  config.minClusterSize        = s.minSize;
  config.maxClusterSize        = s.maxSize;
  config.costUnderfill         = s.underfill;
  config.costOverlap           = s.overlap;
  config.preSplitThreshold     = s.presplit;
  config.maxClusterVertices    = s.maxVertices == 0 ? ~0u : s.maxVertices;
  config.costUnderfillVertices = s.underfillVertices;
  return config;
}

Clustering clusterlibBuild(const nvcluster_Input& input, const nvcluster_Config& config, bool parallel)
{
  nvcluster_ContextCreateInfo info{};
  info.parallelize          = parallel ? NVCLUSTER_TRUE : NVCLUSTER_FALSE;
  nvcluster_Context context = nullptr;
  if(nvcluster_Result r = nvclusterCreateContext(&info, &context); r != NVCLUSTER_SUCCESS)
    throw ClusterlibError(r);
  nvcluster::ClusterStorage storage;
  const nvcluster_Result    result = nvcluster::generateClusters(context, config, input, storage);
  nvclusterDestroyContext(context);
  if(result != NVCLUSTER_SUCCESS)
    throw ClusterlibError(result);
  return Clustering{"clusterlib", std::move(storage.clusterItemRanges), std::move(storage.items)};
}

Clustering clusterTriangles(const ClusterItems& items, std::span<const uint32_t> indices, uint32_t vertexCount,
                            const ClusterSettings& settings, bool parallel)
{
  const bool            vertexLimit = settings.maxVertices != 0;
  const ClusterlibInput input       = makeClusterlibInput(items, indices, vertexCount, settings.adjacency, vertexLimit);
  return clusterlibBuild(input.input, nvclusterConfig(settings), parallel);
}

}  // namespace clusterlab
