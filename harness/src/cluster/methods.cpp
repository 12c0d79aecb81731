#include "cluster/methods.hpp"

#include "base/timing.hpp"
#include "cluster/clusterlib_clustering.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <stdexcept>

namespace clusterlab {
namespace {

Clustering chunks(const std::string& method, std::vector<uint32_t> order, uint32_t size)
{
  Clustering c;
  c.method = method;
  c.items  = std::move(order);
  for(uint32_t offset = 0; offset < c.items.size(); offset += size)
    c.ranges.push_back({offset, std::min<uint32_t>(size, uint32_t(c.items.size()) - offset)});
  return c;
}

// 10 bits per axis, interleaved.
uint32_t spreadBits(uint32_t v)
{
  v = (v | (v << 16)) & 0x030000FFu;
  v = (v | (v << 8)) & 0x0300F00Fu;
  v = (v | (v << 4)) & 0x030C30C3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

Clustering mortonChunks(const ClusterItems& items, uint32_t size)
{
  float lo[3]{kHuge, kHuge, kHuge}, hi[3]{-kHuge, -kHuge, -kHuge};
  for(const nvcluster_Vec3f& c : items.centroids)
  {
    const float v[3]{c.x, c.y, c.z};
    for(int a = 0; a < 3; ++a)
      lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
  }
  // Cubic cells (the largest extent on every axis), so flat scenes keep
  // compact chunks.
  const float                                cube = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  std::vector<std::pair<uint32_t, uint32_t>> keyed(items.centroids.size());
  for(size_t i = 0; i < keyed.size(); ++i)
  {
    const nvcluster_Vec3f& c = items.centroids[i];
    const float            v[3]{c.x, c.y, c.z};
    uint32_t               code = 0;
    for(int a = 0; a < 3; ++a)
    {
      const uint32_t q = cube > 0 ? std::min(1023u, uint32_t((v[a] - lo[a]) / cube * 1024.0f)) : 0u;
      code |= spreadBits(q) << (2 - a);
    }
    keyed[i] = {code, uint32_t(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<uint32_t> order(keyed.size());
  for(size_t i = 0; i < keyed.size(); ++i)
    order[i] = keyed[i].second;
  return chunks("morton", std::move(order), size);
}

std::vector<uint32_t> inFileOrder(uint32_t count)
{
  std::vector<uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  return order;
}

// Fisher-Yates with splitmix64: the same order on every platform.
Clustering randomChunks(uint32_t count, uint32_t size)
{
  std::vector<uint32_t> order = inFileOrder(count);
  uint64_t              state = 0x9e3779b97f4a7c15ull;
  auto                  next  = [&state] {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z          = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z          = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  for(uint32_t i = count; i > 1; --i)
    std::swap(order[i - 1], order[next() % i]);
  return chunks("random", std::move(order), size);
}

Clustering clusterlibClusters(const MethodInput& in)
{
  const ClusterSettings&      s = in.settings;
  const std::vector<uint32_t> indices =
      s.adjacency != Adjacency::none || s.maxVertices != 0 ? flattenIndices(in.mesh) : std::vector<uint32_t>();
  return clusterTriangles(in.items, indices, uint32_t(in.mesh.positions.size()), s, in.parallel);
}

// meshoptimizer's bounds: triangles in multiples of 4 up to 512, at most 255
// vertices (its default when there is no limit).
ClusterLimits meshoptLimits(const ClusterSettings& s)
{
  return {std::clamp<uint32_t>(s.maxSize / 4 * 4, 4, 512),
          std::clamp<uint32_t>(s.maxVertices == 0 ? 255 : s.maxVertices, 3, 255)};
}

Clustering meshoptClusters(const MethodInput& in)
{
  const TriangleMesh&          mesh         = in.mesh;
  const ClusterLimits          limits       = meshoptLimits(in.settings);
  const size_t                 maxTriangles = limits.triangles, maxVertices = limits.vertices;
  const std::vector<uint32_t>  indices = flattenIndices(mesh);
  const size_t                 bound   = meshopt_buildMeshletsBound(indices.size(), maxVertices, maxTriangles);
  std::vector<meshopt_Meshlet> meshlets(bound);
  std::vector<unsigned int>    meshletVertices(bound * maxVertices);
  std::vector<unsigned char>   meshletTriangles(bound * maxTriangles * 3);
  const size_t count = meshopt_buildMeshlets(meshlets.data(), meshletVertices.data(), meshletTriangles.data(),
                                             indices.data(), indices.size(), &mesh.positions[0][0],
                                             mesh.positions.size(), sizeof(Vec3), maxVertices, maxTriangles, 0.0f);
  // Meshlets list their triangles by vertex: find each one's id again (a
  // triangle's corners in order, any rotation; duplicates are taken in turn).
  std::map<std::array<uint32_t, 3>, std::vector<uint32_t>> byCorners;
  auto                                                     key = [](uint32_t a, uint32_t b, uint32_t c) {
    std::array<uint32_t, 3> k{a, b, c};
    std::rotate(k.begin(), std::min_element(k.begin(), k.end()), k.end());
    return k;
  };
  for(uint32_t t = uint32_t(mesh.triangles.size()); t-- > 0;)
    byCorners[key(mesh.triangles[t][0], mesh.triangles[t][1], mesh.triangles[t][2])].push_back(t);
  Clustering c;
  c.method = "meshopt";
  for(size_t m = 0; m < count; ++m)
  {
    const meshopt_Meshlet& meshlet = meshlets[m];
    c.ranges.push_back({uint32_t(c.items.size()), meshlet.triangle_count});
    for(uint32_t t = 0; t < meshlet.triangle_count; ++t)
    {
      const unsigned char* corner = &meshletTriangles[meshlet.triangle_offset + t * 3];
      const uint32_t*      v      = &meshletVertices[meshlet.vertex_offset];
      auto&                ids    = byCorners[key(v[corner[0]], v[corner[1]], v[corner[2]])];
      if(ids.empty())
        throw std::runtime_error("meshopt: a meshlet triangle does not match the mesh");
      c.items.push_back(ids.back());
      ids.pop_back();
    }
  }
  return c;
}

ClusterLimits sizeLimit(const ClusterSettings& s)
{
  return {s.maxSize, 0};
}

ClusterLimits noLimit(const ClusterSettings&)
{
  return {};
}

std::vector<ConfigValue> noConfig(const ClusterSettings&)
{
  return {};
}

std::vector<ConfigValue> sizeConfig(const ClusterSettings& s)
{
  return {knobValue(knob::kMaxSize, s)};
}

// Every knob: clusterlib honours them all.
std::vector<ConfigValue> clusterlibConfig(const ClusterSettings& s)
{
  std::vector<ConfigValue> config;
  for(const KnobName& k : knobNames())
    config.push_back(knobValue(k, s));
  return config;
}

// The sizes meshoptimizer is given, which may be below the settings'
// (run.json has recorded the settings' before: a --max-size of 130 as 130,
// not the 128 used).
std::vector<ConfigValue> meshoptConfig(const ClusterSettings& s)
{
  const ClusterLimits used = meshoptLimits(s);
  return {{knob::kMaxSize.key, used.triangles}, {knob::kMaxVertices.key, used.vertices}};
}

const std::vector<ClusteringMethod> kMethods{
    {"clusterlib", "nvcluster with every knob", false, true, clusterlibClusters,
     [](const ClusterSettings& s) {
       return ClusterLimits{s.maxSize, s.maxVertices};
     },
     clusterlibConfig},
    {"index", "chunks of max-size triangles in file order", false, true,
     [](const MethodInput& in) {
       return chunks("index", inFileOrder(uint32_t(in.mesh.triangles.size())), in.settings.maxSize);
     },
     sizeLimit, sizeConfig},
    {"morton", "chunks after a Morton sort of the centroids", false, true,
     [](const MethodInput& in) { return mortonChunks(in.items, in.settings.maxSize); }, sizeLimit, sizeConfig},
    {"random", "chunks of a shuffled order", false, true,
     [](const MethodInput& in) { return randomChunks(uint32_t(in.mesh.triangles.size()), in.settings.maxSize); },
     sizeLimit, sizeConfig},
    {"meshopt", "meshoptimizer's meshlets", false, false, meshoptClusters, meshoptLimits, meshoptConfig},
    {"flat", "no clusters: the reference", false, true, nullptr, noLimit, noConfig},
    {"file", "the clustering of a .clu file (--clusters)", true, true,
     [](const MethodInput& in) { return readClu(in.clustersFile, uint32_t(in.mesh.triangles.size())); }, noLimit,
     noConfig},
};

}  // namespace

ClusterSettings settingsFromConfigs(const std::vector<const ClusteringMethod*>&  methods,
                                    const std::vector<std::vector<ConfigValue>>& configs, ClusterSettings settings)
{
  // The rank of a method's config: knobs as given first, then how many.
  auto rank = [](const ClusteringMethod& m) {
    return std::pair{m.configIsSettings, m.config(ClusterSettings{}).size()};
  };
  size_t best = methods.size();
  for(size_t i = 0; i < methods.size() && i < configs.size(); ++i)
    if(!methods[i]->config(ClusterSettings{}).empty() &&
       (best == methods.size() || rank(*methods[i]) > rank(*methods[best])))
      best = i;
  if(best == methods.size())
    return settings;
  for(const ConfigValue& expected : methods[best]->config(ClusterSettings{}))
  {
    const auto given = std::find_if(configs[best].begin(), configs[best].end(),
                                    [&](const ConfigValue& v) { return v.key == expected.key; });
    if(given == configs[best].end())
      throw std::runtime_error("no " + expected.key + " in " + methods[best]->name + "'s config");
    setKnob(settings, *given);
  }
  return settings;
}

const ClusteringMethod* findMethod(const std::string& name)
{
  for(const ClusteringMethod& m : kMethods)
    if(m.name == name)
      return &m;
  return nullptr;
}

std::string listedMethodNames()
{
  std::string names;
  for(const ClusteringMethod& m : kMethods)
    if(!m.readsClusters)
      names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

std::string cannotHonour(const ClusteringMethod& method, const ClusterSettings& s)
{
  const ClusterLimits used = method.limits(s);
  if(used.triangles > s.maxSize && s.maxSize != 0)
    return method.name + " cannot honour --max-size " + std::to_string(s.maxSize) + ": its clusters may hold " +
           std::to_string(used.triangles) + " triangles";
  if(used.vertices > s.maxVertices && s.maxVertices != 0)
    return method.name + " cannot honour --max-vertices " + std::to_string(s.maxVertices) + ": its clusters may hold " +
           std::to_string(used.vertices) + " vertices";
  return "";
}

Clustering makeClustering(const ClusteringMethod& method, const MethodInput& input, double& seconds)
{
  if(method.make == nullptr)
    throw std::runtime_error("method '" + method.name + "' makes no clusters");
  const auto start = std::chrono::steady_clock::now();
  Clustering c     = method.make(input);
  seconds          = method.readsClusters ? 0.0 : secondsSince(start);
  return c;
}

Clustering makeClustering(const std::string& method, const TriangleMesh& mesh, const ClusterItems& items,
                          const ClusterSettings& settings, bool parallel, double& seconds)
{
  const ClusteringMethod* m = findMethod(method);
  if(m == nullptr)
    throw std::runtime_error("unknown clustering method '" + method + "' (" + listedMethodNames() + ")");
  const std::string noFile;
  return makeClustering(*m, MethodInput{mesh, items, settings, noFile, parallel}, seconds);
}

}  // namespace clusterlab
