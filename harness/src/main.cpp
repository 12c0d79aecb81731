// clusterlab: for now, a small example of the library. It clusters a built-in
// generated mesh (a wavy terrain height field) and prints what it made. The
// full harness (Embree structures, rays, images) replaces it.
#include "cluster_stats.hpp"
#include "mesh.hpp"

#include <nvcluster/nvcluster.h>
#include <nvcluster/nvcluster_storage.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Options
{
  uint32_t triangles = 1'000'000;
  uint32_t minSize   = 32;
  uint32_t maxSize   = 128;
  float    underfill = 0.1f;
  float    overlap   = 0.1f;
  bool     parallel  = true;
};

void printUsage()
{
  std::printf(
      "usage: clusterlab [options]\n"
      "Clusters a built-in terrain mesh with clusterlib and prints the clusters' statistics.\n"
      "  --triangles N   triangles in the terrain (default 1000000)\n"
      "  --min-size N    minClusterSize (default 32)\n"
      "  --max-size N    maxClusterSize (default 128)\n"
      "  --underfill F   costUnderfill (default 0.1)\n"
      "  --overlap F     costOverlap (default 0.1)\n"
      "  --sequential    run on the calling thread only\n"
      "  --help          this text\n");
}

bool parseOptions(int argc, char** argv, Options& options)
{
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg   = argv[i];
    const bool        hasValue = i + 1 < argc;
    char*             end   = nullptr;
    auto number = [&](double lo, double hi, double& out) {
      if(!hasValue)
        return false;
      out = std::strtod(argv[++i], &end);
      return end != argv[i] && *end == '\0' && out >= lo && out <= hi;
    };
    double value = 0;
    if(arg == "--help" || arg == "-h")
    {
      printUsage();
      std::exit(0);
    }
    else if(arg == "--sequential")
      options.parallel = false;
    else if(arg == "--triangles" && number(2, 1e9, value))
      options.triangles = uint32_t(value);
    else if(arg == "--min-size" && number(1, 1e9, value))
      options.minSize = uint32_t(value);
    else if(arg == "--max-size" && number(1, 1e9, value))
      options.maxSize = uint32_t(value);
    else if(arg == "--underfill" && number(0, 1e6, value))
      options.underfill = float(value);
    else if(arg == "--overlap" && number(0, 1e6, value))
      options.overlap = float(value);
    else
    {
      std::fprintf(stderr, "clusterlab: bad option or value: %s (see --help)\n", arg.c_str());
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv)
{
  Options options;
  if(!parseOptions(argc, argv, options))
    return 2;

  const clusterlab::ClusterItems items = clusterlab::triangleItems(clusterlab::makeTerrain(options.triangles));
  const std::vector<nvcluster_AABB>& boxes = items.boxes;

  nvcluster_ContextCreateInfo info{};
  info.parallelize          = options.parallel ? NVCLUSTER_TRUE : NVCLUSTER_FALSE;
  nvcluster_Context context = nullptr;
  if(nvcluster_Result r = nvclusterCreateContext(&info, &context); r != NVCLUSTER_SUCCESS)
  {
    std::fprintf(stderr, "clusterlab: %s\n", nvclusterResultString(r));
    return 1;
  }
  nvcluster_Config config{};
  config.minClusterSize = options.minSize;
  config.maxClusterSize = options.maxSize;
  config.costUnderfill  = options.underfill;
  config.costOverlap    = options.overlap;
  const nvcluster_Input input = items.input();

  nvcluster::ClusterStorage clusters;
  const auto                start  = std::chrono::steady_clock::now();
  const nvcluster_Result    result = nvcluster::generateClusters(context, config, input, clusters);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nvclusterDestroyContext(context);
  if(result != NVCLUSTER_SUCCESS)
  {
    std::fprintf(stderr, "clusterlab: clustering failed: %s\n", nvclusterResultString(result));
    return 1;
  }

  const clusterlab::ClusterStats stats =
      clusterlab::clusterStats(boxes, clusters.clusterItemRanges, clusters.items, config.maxClusterSize);
  uint32_t smallest = ~0u, largest = 0;
  for(const nvcluster_Range& r : clusters.clusterItemRanges)
  {
    smallest = std::min(smallest, r.count);
    largest  = std::max(largest, r.count);
  }
  const size_t clusterCount = clusters.clusterItemRanges.size();
  std::printf("clusterlab example: built-in terrain, %u triangles, config [%u,%u] underfill %.3g overlap %.3g, %s\n",
              input.itemCount, config.minClusterSize, config.maxClusterSize, double(config.costUnderfill),
              double(config.costOverlap), options.parallel ? "parallel" : "sequential");
  std::printf("  clusters      %zu (sizes %u to %u)\n", clusterCount, clusterCount ? smallest : 0, largest);
  std::printf("  fill          %.4f\n", stats.fill);
  std::printf("  SA ratio      %.4f (sum of cluster box areas / root box area)\n", stats.saRatio);
  std::printf("  time          %.3f s (%.2f M triangles/s)\n", seconds, double(input.itemCount) / seconds * 1e-6);
  return 0;
}
