// A user of the installed package: clusters four boxes into two clusters.
#include <nvcluster/nvcluster.h>
#include <nvcluster/nvcluster_storage.hpp>

#include <cstdio>
#include <vector>

int main()
{
  std::vector<nvcluster_AABB>  boxes;
  std::vector<nvcluster_Vec3f> centroids;
  for(float x : {0.0f, 1.0f, 10.0f, 11.0f})
  {
    boxes.push_back(nvcluster_AABB{{x, 0, 0}, {x + 1, 1, 1}});
    centroids.push_back(nvcluster_Vec3f{x + 0.5f, 0.5f, 0.5f});
  }
  nvcluster_Input input{};
  input.itemBoundingBoxes = boxes.data();
  input.itemCentroids     = centroids.data();
  input.itemCount         = uint32_t(boxes.size());
  nvcluster_Config config{};
  config.minClusterSize = 2;
  config.maxClusterSize = 2;
  nvcluster_ContextCreateInfo info{};
  nvcluster_Context           context = nullptr;
  if(nvclusterCreateContext(&info, &context) != NVCLUSTER_SUCCESS)
    return 1;
  nvcluster::ClusterStorage storage;
  const nvcluster_Result    result = nvcluster::generateClusters(context, config, input, storage);
  nvclusterDestroyContext(context);
  std::printf("%s, %zu clusters\n", nvclusterResultString(result), storage.clusterItemRanges.size());
  return result == NVCLUSTER_SUCCESS && storage.clusterItemRanges.size() == 2 ? 0 : 1;
}
