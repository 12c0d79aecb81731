// Clustering speed, working set and quality, on generated and shared meshes.
//
//   bench_clustering [--mesh=LIST] [--config=LIST] [--threads=LIST] [benchmark flags]
//     --mesh     terrain:N (a generated terrain of about N triangles), a shared
//                scene name (../shared/scenes/NAME.glb) or a .glb/.gltf path;
//                comma-separated. Default: terrain:1000000,terrain:4000000 and
//                every shared scene present.
//     --config   MIN/MAX/UNDERFILL/OVERLAP[/PRESPLIT], comma-separated.
//                Default: 32/128/0.1/0.1.
//     --threads  thread counts, comma-separated; 1 runs with parallelize off
//                (the calling thread only). Default: 1,2.
//   Write JSON with --benchmark_out=FILE --benchmark_out_format=json.
//
// Counters: Mtris_per_s (triangles per second, millions), clusters, fill,
// sa_ratio (sum of cluster box half areas / root box half area), and
// bytes_per_item (peak heap growth during one build, output arrays included,
// over the item count); with a vertex limit, vertex_fill (mean unique vertices
// per cluster / maxClusterVertices, counted from the index buffer).
#include "bench_flags.hpp"
#include "cluster/cluster_stats.hpp"
#include "cluster/clusterlib_input.hpp"
#include "heap_counter.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/mesh.hpp"
#include "scene/shared_scenes.hpp"

#include <nvcluster/nvcluster.h>
#include <nvcluster/nvcluster_storage.hpp>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::vector<std::string> splitList(const std::string& s, char separator)
{
  std::vector<std::string> parts;
  std::stringstream        in(s);
  for(std::string part; std::getline(in, part, separator);)
    if(!part.empty())
      parts.push_back(part);
  return parts;
}

struct NamedItems
{
  std::string              name;
  clusterlab::ClusterItems items;
  std::vector<uint32_t>    indices;  // 3 per triangle
  uint32_t                 vertexCount = 0;
};

void setMesh(NamedItems& named, const clusterlab::TriangleMesh& mesh)
{
  named.items       = clusterlab::triangleItems(mesh);
  named.indices     = clusterlab::flattenIndices(mesh);
  named.vertexCount = uint32_t(mesh.positions.size());
}

// Loads or generates one mesh; exits with a message on a bad argument.
std::shared_ptr<NamedItems> loadMesh(const std::string& spec)
{
  auto result = std::make_shared<NamedItems>();
  if(spec.rfind("terrain:", 0) == 0)
  {
    const long triangles = std::strtol(spec.c_str() + 8, nullptr, 10);
    if(triangles < 2)
    {
      std::fprintf(stderr, "bench_clustering: bad mesh size in '%s'\n", spec.c_str());
      std::exit(2);
    }
    setMesh(*result, clusterlab::makeTerrain(uint32_t(triangles)));
    result->name = "terrain" + std::to_string(result->items.boxes.size());
    return result;
  }
  std::string path = std::filesystem::exists(spec) ? spec : clusterlab::sharedScenePath(spec);
  if(path.empty())
    return nullptr;
  try
  {
    setMesh(*result, clusterlab::loadGltf(path).mesh);
  }
  catch(const std::runtime_error& e)
  {
    std::fprintf(stderr, "bench_clustering: %s\n", e.what());
    std::exit(2);
  }
  result->name = std::filesystem::path(path).stem().string();
  return result;
}

bool parseConfig(const std::string& spec, nvcluster_Config& config)
{
  const std::vector<std::string> f = splitList(spec, '/');
  if(f.size() < 4 || f.size() > 5)
    return false;
  config                = nvcluster_Config{};
  config.minClusterSize = uint32_t(std::stoul(f[0]));
  config.maxClusterSize = uint32_t(std::stoul(f[1]));
  config.costUnderfill  = std::stof(f[2]);
  config.costOverlap    = std::stof(f[3]);
  if(f.size() == 5)
    config.preSplitThreshold = uint32_t(std::stoul(f[4]));
  return true;
}

double meanVertexFill(const NamedItems& mesh, const nvcluster::ClusterStorage& s, uint32_t maxVertices)
{
  double                fill = 0.0;
  std::vector<uint32_t> vertices;
  for(const nvcluster_Range& r : s.clusterItemRanges)
    fill += double(clusterlab::uniqueVertexCount(mesh.indices, r, s.items, vertices)) / double(maxVertices);
  return s.clusterItemRanges.empty() ? 0.0 : fill / double(s.clusterItemRanges.size());
}

void benchmarkClustering(benchmark::State& state, std::shared_ptr<NamedItems> mesh, nvcluster_Config config,
                         int threads, clusterlab::Adjacency adjacency)
{
  std::unique_ptr<tbb::global_control> limit;
  if(threads > 1)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));
  nvcluster_ContextCreateInfo info{};
  info.parallelize          = threads > 1 ? NVCLUSTER_TRUE : NVCLUSTER_FALSE;
  nvcluster_Context context = nullptr;
  nvclusterCreateContext(&info, &context);
  const bool                        vertexLimit = config.maxClusterVertices != 0 && config.maxClusterVertices != ~0u;
  const clusterlab::ClusterlibInput clusterlibInput =
      clusterlab::makeClusterlibInput(mesh->items, mesh->indices, mesh->vertexCount, adjacency, vertexLimit);
  const nvcluster_Input& input = clusterlibInput.input;

  nvcluster::ClusterStorage storage;
  size_t                    peakBytes = 0;
  for(auto _ : state)
  {
    storage             = {};
    const size_t before = clusterlab::bench::heapBytesInUse();
    clusterlab::bench::resetHeapPeak();
    const nvcluster_Result result = nvcluster::generateClusters(context, config, input, storage);
    peakBytes                     = std::max(peakBytes, clusterlab::bench::heapPeakBytes() - before);
    if(result != NVCLUSTER_SUCCESS)
    {
      state.SkipWithError(nvclusterResultString(result));
      break;
    }
    benchmark::DoNotOptimize(storage.items.data());
  }
  nvclusterDestroyContext(context);

  const clusterlab::ClusterStats stats =
      clusterlab::clusterStats(mesh->items.boxes, storage.clusterItemRanges, storage.items, config.maxClusterSize);
  const double n                   = double(input.itemCount);
  state.counters["Mtris_per_s"]    = benchmark::Counter(n * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles"]      = n;
  state.counters["clusters"]       = stats.clusterCount;
  state.counters["fill"]           = stats.fill;
  state.counters["sa_ratio"]       = stats.saRatio;
  state.counters["bytes_per_item"] = double(peakBytes) / n;
  if(vertexLimit)
    state.counters["vertex_fill"] = meanVertexFill(*mesh, storage, config.maxClusterVertices);
}

}  // namespace

int main(int argc, char** argv)
{
  std::string meshList = "terrain:1000000,terrain:4000000,bunny,kicad_samtec_fmc,q3_oa_minia,q3_oacmpctf3,torcs_forza,"
                         "fg_terrain_reykjavik";
  std::string configList    = "32/128/0.1/0.1";
  std::string threadList    = "1,2";
  std::string adjacencyList = "none";
  std::string vertexList    = "0";
  if(!clusterlab::bench::parseFlags(argc, argv,
                                    {{"--mesh=", &meshList},
                                     {"--config=", &configList},
                                     {"--threads=", &threadList},
                                     {"--adjacency=", &adjacencyList},
                                     {"--max-vertices=", &vertexList}}))
    return 2;

  std::vector<nvcluster_Config> configs;
  for(const std::string& spec : splitList(configList, ','))
  {
    nvcluster_Config config{};
    if(!parseConfig(spec, config))
    {
      std::fprintf(stderr, "bench_clustering: bad --config entry '%s' (want MIN/MAX/UNDERFILL/OVERLAP[/PRESPLIT])\n",
                   spec.c_str());
      return 2;
    }
    configs.push_back(config);
  }
  for(const std::string& spec : splitList(meshList, ','))
  {
    std::shared_ptr<NamedItems> mesh = loadMesh(spec);
    if(!mesh)
    {
      std::fprintf(stderr, "bench_clustering: skipping '%s': not found in ../shared/scenes\n", spec.c_str());
      continue;
    }
    for(nvcluster_Config config : configs)
      for(const std::string& adjacencyName : splitList(adjacencyList, ','))
        for(const std::string& vertices : splitList(vertexList, ','))
          for(const std::string& t : splitList(threadList, ','))
          {
            const std::optional<clusterlab::Adjacency> adjacency = clusterlab::parseAdjacency(adjacencyName);
            if(!adjacency)
            {
              std::fprintf(stderr, "bench_clustering: bad --adjacency '%s' (none, edges or vertices)\n",
                           adjacencyName.c_str());
              return 2;
            }
            config.maxClusterVertices = uint32_t(std::stoul(vertices));
            const int threads         = std::max(1, std::atoi(t.c_str()));
            char      name[320];
            std::snprintf(name, sizeof(name), "Clustering/%s/[%u,%u]/u%g/o%g/p%u/adj:%s/v%u/threads:%d",
                          mesh->name.c_str(), config.minClusterSize, config.maxClusterSize,
                          double(config.costUnderfill), double(config.costOverlap), config.preSplitThreshold,
                          adjacencyName.c_str(), config.maxClusterVertices, threads);
            benchmark::RegisterBenchmark(name, benchmarkClustering, mesh, config, threads, *adjacency)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
          }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
