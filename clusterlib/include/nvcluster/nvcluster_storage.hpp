// clusterlib: header-only C++ helpers over the nvcluster C API.
// Each does the query -> allocate -> build -> shrink sequence with std::vector
// storage; no clustering logic lives here.
#pragma once

#include <nvcluster/nvcluster.h>

#include <vector>

namespace nvcluster {

// Clusters of one build: cluster c is items[clusterItemRanges[c].offset ...].
struct ClusterStorage
{
  std::vector<nvcluster_Range> clusterItemRanges;
  std::vector<uint32_t>        items;

  void shrink_to_fit()
  {
    clusterItemRanges.shrink_to_fit();
    items.shrink_to_fit();
  }
};

// Clusters of a segmented build: segment s owns clusterItemRanges
// [segmentClusterRanges[s].offset, ... + count).
struct SegmentedClusterStorage
{
  std::vector<nvcluster_Range> segmentClusterRanges;
  std::vector<nvcluster_Range> clusterItemRanges;
  std::vector<uint32_t>        items;

  void shrink_to_fit()
  {
    segmentClusterRanges.shrink_to_fit();
    clusterItemRanges.shrink_to_fit();
    items.shrink_to_fit();
  }
};

namespace detail {

// Sizes the storage to the GetRequirements bound and points the C output at it.
template <class Storage>
nvcluster_OutputClusters allocateOutput(Storage& storage, const nvcluster_Counts& required, uint32_t itemCount)
{
  storage.clusterItemRanges.resize(required.clusterCount);
  storage.items.resize(itemCount);
  return {storage.clusterItemRanges.data(), storage.items.data(), uint32_t(storage.clusterItemRanges.size()),
          uint32_t(storage.items.size())};
}

// After a build: keeps what it wrote and frees the rest of the bound.
template <class Storage>
nvcluster_Result keepWritten(nvcluster_Result result, const nvcluster_OutputClusters& output, Storage& storage)
{
  if(result != NVCLUSTER_SUCCESS)
    return result;
  storage.clusterItemRanges.resize(output.clusterCount);
  storage.items.resize(output.itemCount);
  storage.shrink_to_fit();
  return NVCLUSTER_SUCCESS;
}

}  // namespace detail

inline nvcluster_Result generateClusters(nvcluster_Context context, const nvcluster_Config& config,
                                         const nvcluster_Input& input, ClusterStorage& storage)
{
  nvcluster_Counts required{};
  nvcluster_Result result = nvclusterGetRequirements(context, &config, input.itemCount, &required);
  if(result != NVCLUSTER_SUCCESS)
    return result;
  nvcluster_OutputClusters output = detail::allocateOutput(storage, required, input.itemCount);
  return detail::keepWritten(nvclusterBuild(context, &config, &input, &output), output, storage);
}

inline nvcluster_Result generateSegmentedClusters(nvcluster_Context context, const nvcluster_Config& config,
                                                  const nvcluster_Input& input, const nvcluster_Segments& segments,
                                                  SegmentedClusterStorage& storage)
{
  nvcluster_Counts required{};
  nvcluster_Result result = nvclusterGetRequirementsSegmented(context, &config, input.itemCount, &segments, &required);
  if(result != NVCLUSTER_SUCCESS)
    return result;
  storage.segmentClusterRanges.resize(segments.segmentCount);
  nvcluster_OutputClusters output = detail::allocateOutput(storage, required, input.itemCount);
  result = nvclusterBuildSegmented(context, &config, &input, &segments, &output, storage.segmentClusterRanges.data());
  return detail::keepWritten(result, output, storage);
}

}  // namespace nvcluster
