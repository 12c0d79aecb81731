#include "test_util.hpp"

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>

namespace test {

nvcluster_AABB box(Vec3 lo, Vec3 hi)
{
  nvcluster_AABB b;
  for(int k = 0; k < 3; ++k)
  {
    b.bboxMin[k] = lo[size_t(k)];
    b.bboxMax[k] = hi[size_t(k)];
  }
  return b;
}

Items Mesh::items() const
{
  Items items;
  for(const Tri& t : triangles)
  {
    Vec3 lo, hi;
    for(size_t k = 0; k < 3; ++k)
    {
      lo[k] = std::min({positions[t[0]][k], positions[t[1]][k], positions[t[2]][k]});
      hi[k] = std::max({positions[t[0]][k], positions[t[1]][k], positions[t[2]][k]});
    }
    items.add(box(lo, hi));
  }
  return items;
}

std::vector<uint32_t> flatIndices(const Mesh& mesh)
{
  std::vector<uint32_t> indices;
  for(const Tri& t : mesh.triangles)
    indices.insert(indices.end(), t.begin(), t.end());
  return indices;
}

MeshInput::MeshInput(const Mesh& mesh) : items(mesh.items()), vertices(flatIndices(mesh)), input(items.input())
{
  input.itemVertices = vertices.data();
  input.vertexCount  = uint32_t(mesh.positions.size());
}

Items randomBoxes(uint32_t count, uint32_t seed, float maxSize)
{
  std::mt19937                          rng(seed);
  std::uniform_real_distribution<float> position(0.0f, 100.0f), size(0.0f, maxSize);
  Items                                 items;
  for(uint32_t i = 0; i < count; ++i)
  {
    const Vec3 lo{position(rng), position(rng), position(rng)};
    items.add(box(lo, {lo[0] + size(rng), lo[1] + size(rng), lo[2] + size(rng)}));
  }
  return items;
}

Items duplicateCentroids(uint32_t count, uint32_t distinct, uint32_t seed)
{
  std::mt19937                            rng(seed);
  std::uniform_int_distribution<uint32_t> pick(0, distinct - 1);
  std::uniform_real_distribution<float>   size(0.0f, 2.0f);
  Items                                   items;
  for(uint32_t i = 0; i < count; ++i)
  {
    const float c = float(pick(rng));  // exactly equal centroids, different boxes
    const float s = size(rng);
    items.add(box({c - s, c * 0.5f - s, -s}, {c + s, c * 0.5f + s, s}));
  }
  return items;
}

Items zeroSizeBoxes(uint32_t count, uint32_t seed)
{
  std::mt19937                            rng(seed);
  std::uniform_int_distribution<uint32_t> cell(0, 31);
  Items                                   items;
  for(uint32_t i = 0; i < count; ++i)
  {
    const Vec3 p{float(cell(rng)), float(cell(rng)), 0.0f};
    items.add(box(p, p));
  }
  return items;
}

Mesh gridMesh(uint32_t cellsX, uint32_t cellsY)
{
  Mesh mesh;
  for(uint32_t y = 0; y <= cellsY; ++y)
    for(uint32_t x = 0; x <= cellsX; ++x)
      mesh.positions.push_back({float(x), float(y), 0.0f});
  for(uint32_t y = 0; y < cellsY; ++y)
    for(uint32_t x = 0; x < cellsX; ++x)
    {
      const uint32_t v = y * (cellsX + 1) + x;
      mesh.triangles.push_back({v, v + 1, v + cellsX + 2});
      mesh.triangles.push_back({v, v + cellsX + 2, v + cellsX + 1});
    }
  return mesh;
}

Mesh icosphere(uint32_t subdivisions)
{
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  Mesh        mesh;
  mesh.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  mesh.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for(uint32_t s = 0; s < subdivisions; ++s)
  {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
    auto                                              midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = midpoints.try_emplace({key.first, key.second}, uint32_t(mesh.positions.size()));
      if(inserted)
      {
        Vec3 m;
        for(size_t k = 0; k < 3; ++k)
          m[k] = (mesh.positions[a][k] + mesh.positions[b][k]) * 0.5f;
        mesh.positions.push_back(m);
      }
      return it->second;
    };
    std::vector<Tri> next;
    for(const Tri& tri : mesh.triangles)
    {
      const uint32_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      next.insert(next.end(), {Tri{tri[0], a, c}, Tri{tri[1], b, a}, Tri{tri[2], c, b}, Tri{a, b, c}});
    }
    mesh.triangles = std::move(next);
  }
  for(Vec3& p : mesh.positions)
  {
    const float len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for(float& c : p)
      c /= len;
  }
  return mesh;
}

nvcluster_Config makeConfig(uint32_t minSize, uint32_t maxSize, float costUnderfill, float costOverlap,
                            uint32_t preSplit)
{
  nvcluster_Config config{};
  config.minClusterSize    = minSize;
  config.maxClusterSize    = maxSize;
  config.costUnderfill     = costUnderfill;
  config.costOverlap       = costOverlap;
  config.preSplitThreshold = preSplit;
  return config;
}

nvcluster_Config limitConfig(uint32_t maxSize, uint32_t maxVertices, float costUnderfillVertices)
{
  nvcluster_Config config      = makeConfig(1, maxSize);
  config.maxClusterVertices    = maxVertices;
  config.costUnderfillVertices = costUnderfillVertices;
  return config;
}

nvcluster::ClusterStorage cluster(const nvcluster_Input& input, const nvcluster_Config& config, bool parallel)
{
  ScopedContext             context(parallel);
  nvcluster::ClusterStorage storage;
  EXPECT_EQ(nvcluster::generateClusters(context.context, config, input, storage), NVCLUSTER_SUCCESS);
  return storage;
}

nvcluster::ClusterStorage cluster(const Items& items, const nvcluster_Config& config, bool parallel)
{
  return cluster(items.input(), config, parallel);
}

std::vector<uint32_t> clusterVertexCounts(const nvcluster::ClusterStorage& s, const std::vector<uint32_t>& indices,
                                          uint32_t verticesPerItem)
{
  std::vector<uint32_t> counts;
  for(const nvcluster_Range& r : s.clusterItemRanges)
  {
    std::vector<uint32_t> vertices;
    for(uint32_t k = r.offset; k < r.offset + r.count; ++k)
      for(uint32_t j = 0; j < verticesPerItem; ++j)
        vertices.push_back(indices[size_t(s.items[k]) * verticesPerItem + j]);
    std::sort(vertices.begin(), vertices.end());
    counts.push_back(uint32_t(std::unique(vertices.begin(), vertices.end()) - vertices.begin()));
  }
  return counts;
}

bool sameClusters(const nvcluster::ClusterStorage& a, const nvcluster::ClusterStorage& b)
{
  return a.items == b.items && a.clusterItemRanges.size() == b.clusterItemRanges.size() &&
         std::memcmp(a.clusterItemRanges.data(), b.clusterItemRanges.data(),
                     a.clusterItemRanges.size() * sizeof(nvcluster_Range)) == 0;
}

void expectDeterministic(const Items& items, const nvcluster_Config& config)
{
  const nvcluster::ClusterStorage sequential = cluster(items, config, false);
  for(int threads : {1, 2, 3, 8})
  {
    tbb::global_control             limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    const nvcluster::ClusterStorage parallel = cluster(items, config, true);
    EXPECT_TRUE(sameClusters(sequential, parallel)) << threads << " threads";
  }
  EXPECT_TRUE(sameClusters(sequential, cluster(items, config, false))) << "repeated sequential run";
}

void expectVertexLimitsHold(const Mesh& mesh, const std::string& name)
{
  const MeshInput              meshInput(mesh);
  const Items&                 items    = meshInput.items;
  const std::vector<uint32_t>& vertices = meshInput.vertices;
  for(uint32_t maxSize : {64u, 128u, 256u})
    for(uint32_t maxVertices : {64u, 128u, 255u, 256u})
    {
      SCOPED_TRACE(name + " size " + std::to_string(maxSize) + " vertices " + std::to_string(maxVertices));
      const nvcluster::ClusterStorage result = cluster(meshInput.input, limitConfig(maxSize, maxVertices));
      // Every item once, contiguous tiling.
      std::vector<uint32_t> sorted = result.items;
      std::sort(sorted.begin(), sorted.end());
      for(uint32_t i = 0; i < sorted.size(); ++i)
        ASSERT_EQ(sorted[i], i);
      uint32_t next = 0;
      for(const nvcluster_Range& r : result.clusterItemRanges)
      {
        ASSERT_EQ(r.offset, next);
        ASSERT_LE(r.count, maxSize);
        next += r.count;
      }
      ASSERT_EQ(next, items.size());
      for(uint32_t count : clusterVertexCounts(result, vertices, 3))
        ASSERT_LE(count, maxVertices);
    }
}

static bool centroidLessX(const nvcluster_Vec3f& a, const nvcluster_Vec3f& b)
{
  if(a.x != b.x)
    return a.x < b.x;
  if(a.y != b.y)
    return a.y < b.y;
  return a.z < b.z;
}

void expectValidClustering(const Items& items, const nvcluster_Config& config,
                           const std::vector<nvcluster_Range>& clusterRanges, const std::vector<uint32_t>& clusterItems,
                           const std::vector<nvcluster_Range>& segmentsIn,
                           const std::vector<nvcluster_Range>& segmentClusters)
{
  const uint32_t n = items.size();
  ASSERT_EQ(clusterItems.size(), n);
  std::vector<uint32_t> seen(n, 0);
  for(uint32_t item : clusterItems)
  {
    ASSERT_LT(item, n);
    ++seen[item];
  }
  for(uint32_t i = 0; i < n; ++i)
    ASSERT_EQ(seen[i], 1u) << "item " << i << " appears " << seen[i] << " times";

  std::vector<nvcluster_Range> segments   = segmentsIn;
  std::vector<nvcluster_Range> perSegment = segmentClusters;
  if(segments.empty())
  {
    segments.push_back({0, n});
    perSegment.push_back({0, uint32_t(clusterRanges.size())});
  }
  ASSERT_EQ(perSegment.size(), segments.size());
  ScopedContext     context(false);
  uint64_t          totalClusters = 0;
  std::vector<bool> inSegment(n, false);
  for(size_t s = 0; s < segments.size(); ++s)
  {
    SCOPED_TRACE("segment " + std::to_string(s));
    const nvcluster_Range seg = segments[s];
    const nvcluster_Range pc  = perSegment[s];
    ASSERT_LE(uint64_t(pc.offset) + pc.count, clusterRanges.size());
    nvcluster_Counts bound{};
    ASSERT_EQ(nvclusterGetRequirements(context.context, &config, seg.count, &bound), NVCLUSTER_SUCCESS);
    EXPECT_LE(pc.count, bound.clusterCount);
    uint32_t next = seg.offset, undersized = 0;
    for(uint32_t c = pc.offset; c < pc.offset + pc.count; ++c)
    {
      const nvcluster_Range r = clusterRanges[c];
      ASSERT_EQ(r.offset, next) << "clusters must tile the segment in ascending offset";
      ASSERT_GT(r.count, 0u);
      ASSERT_LE(r.count, config.maxClusterSize);
      if(r.count < config.minClusterSize)
        ++undersized;
      for(uint32_t k = r.offset + 1; k < r.offset + r.count; ++k)
        ASSERT_FALSE(centroidLessX(items.centroids[clusterItems[k]], items.centroids[clusterItems[k - 1]]))
            << "items of a cluster must ascend along x";
      for(uint32_t k = r.offset; k < r.offset + r.count; ++k)
        ASSERT_TRUE(clusterItems[k] >= seg.offset && clusterItems[k] < seg.offset + seg.count);
      next += r.count;
    }
    ASSERT_EQ(next, seg.offset + seg.count);
    EXPECT_LE(undersized, 1u);
    totalClusters += pc.count;
    for(uint32_t k = seg.offset; k < seg.offset + seg.count; ++k)
      inSegment[k] = true;
  }
  EXPECT_EQ(totalClusters, clusterRanges.size());
  for(uint32_t k = 0; k < n; ++k)
  {
    if(!inSegment[k])
    {
      EXPECT_EQ(clusterItems[k], k) << "an item outside every segment keeps its place";
    }
  }
}

}  // namespace test
