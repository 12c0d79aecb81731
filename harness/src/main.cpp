// clusterlab: for now, a small example of the library. It clusters a built-in
// generated mesh (a wavy terrain height field) and prints what it made. The
// full harness (Embree structures, rays, images) replaces it.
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

// A grid of quads over a height field, two triangles per quad.
void makeTerrain(uint32_t triangles, std::vector<nvcluster_AABB>& boxes, std::vector<nvcluster_Vec3f>& centroids)
{
  const uint32_t side   = std::max(1u, uint32_t(std::sqrt(double(triangles) / 2.0)));
  auto           height = [](float x, float z) { return 3.0f * std::sin(x * 0.05f) * std::cos(z * 0.037f) + std::sin(x * 0.31f + z * 0.17f); };
  for(uint32_t zi = 0; zi < side; ++zi)
    for(uint32_t xi = 0; xi < side; ++xi)
    {
      const float x0 = float(xi), x1 = float(xi + 1), z0 = float(zi), z1 = float(zi + 1);
      const float corners[4][3] = {{x0, height(x0, z0), z0}, {x1, height(x1, z0), z0}, {x1, height(x1, z1), z1}, {x0, height(x0, z1), z1}};
      const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
      for(const auto& tri : tris)
      {
        nvcluster_AABB b{};
        for(int k = 0; k < 3; ++k)
        {
          b.bboxMin[k] = std::min({corners[tri[0]][k], corners[tri[1]][k], corners[tri[2]][k]});
          b.bboxMax[k] = std::max({corners[tri[0]][k], corners[tri[1]][k], corners[tri[2]][k]});
        }
        boxes.push_back(b);
        centroids.push_back({(b.bboxMin[0] + b.bboxMax[0]) * 0.5f, (b.bboxMin[1] + b.bboxMax[1]) * 0.5f,
                             (b.bboxMin[2] + b.bboxMax[2]) * 0.5f});
      }
    }
}

float halfArea(const nvcluster_AABB& b)
{
  const float sx = b.bboxMax[0] - b.bboxMin[0], sy = b.bboxMax[1] - b.bboxMin[1], sz = b.bboxMax[2] - b.bboxMin[2];
  return sx * (sy + sz) + sy * sz;
}

}  // namespace

int main(int argc, char** argv)
{
  Options options;
  if(!parseOptions(argc, argv, options))
    return 2;

  std::vector<nvcluster_AABB>  boxes;
  std::vector<nvcluster_Vec3f> centroids;
  makeTerrain(options.triangles, boxes, centroids);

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
  nvcluster_Input input{};
  input.itemBoundingBoxes = boxes.data();
  input.itemCentroids     = centroids.data();
  input.itemCount         = uint32_t(boxes.size());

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

  nvcluster_AABB root{};
  double         clusterArea = 0.0;
  uint32_t       smallest = ~0u, largest = 0;
  for(const nvcluster_Range& r : clusters.clusterItemRanges)
  {
    nvcluster_AABB b{};
    for(uint32_t k = r.offset; k < r.offset + r.count; ++k)
      for(int a = 0; a < 3; ++a)
      {
        b.bboxMin[a] = std::min(b.bboxMin[a], boxes[clusters.items[k]].bboxMin[a]);
        b.bboxMax[a] = std::max(b.bboxMax[a], boxes[clusters.items[k]].bboxMax[a]);
        root.bboxMin[a] = std::min(root.bboxMin[a], b.bboxMin[a]);
        root.bboxMax[a] = std::max(root.bboxMax[a], b.bboxMax[a]);
      }
    clusterArea += halfArea(b);
    smallest = std::min(smallest, r.count);
    largest  = std::max(largest, r.count);
  }
  const size_t clusterCount = clusters.clusterItemRanges.size();
  std::printf("clusterlab example: built-in terrain, %u triangles, config [%u,%u] underfill %.3g overlap %.3g, %s\n",
              input.itemCount, config.minClusterSize, config.maxClusterSize, double(config.costUnderfill),
              double(config.costOverlap), options.parallel ? "parallel" : "sequential");
  std::printf("  clusters      %zu (sizes %u to %u)\n", clusterCount, clusterCount ? smallest : 0, largest);
  std::printf("  fill          %.4f\n", clusterCount ? double(input.itemCount) / (double(clusterCount) * config.maxClusterSize) : 0.0);
  std::printf("  SA ratio      %.4f (sum of cluster box areas / root box area)\n",
              clusterCount ? clusterArea / double(halfArea(root)) : 0.0);
  std::printf("  time          %.3f s (%.2f M triangles/s)\n", seconds, double(input.itemCount) / seconds * 1e-6);
  return 0;
}
