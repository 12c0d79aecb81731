#include "tie_order.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <tuple>

namespace test {
namespace {

// Triangle indices grouped by centroid: equal centroids (as floats, -0 equal
// to +0) next to each other, each group in index order.
std::vector<std::vector<uint32_t>> tieGroups(const Mesh& mesh)
{
  const Items           items = mesh.items();
  std::vector<uint32_t> byCentroid(items.size());
  std::iota(byCentroid.begin(), byCentroid.end(), 0u);
  auto key = [&](uint32_t t) {
    const nvcluster_Vec3f& c = items.centroids[t];
    return std::tuple(c.x, c.y, c.z);
  };
  std::stable_sort(byCentroid.begin(), byCentroid.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  std::vector<std::vector<uint32_t>> groups;
  for(size_t k = 0; k < byCentroid.size(); ++k)
  {
    if(k == 0 || key(byCentroid[k]) != key(byCentroid[k - 1]))
      groups.emplace_back();
    groups.back().push_back(byCentroid[k]);
  }
  return groups;
}

}  // namespace

Renumbering shuffleKeepingTies(const Mesh& mesh, uint32_t seed)
{
  // Shuffle the positions, then give each group's positions, in ascending
  // order, to the group's triangles in their order.
  Renumbering order(mesh.triangles.size());
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<uint32_t> newIndexOf(order.size());
  for(uint32_t k = 0; k < order.size(); ++k)
    newIndexOf[order[k]] = k;
  for(const std::vector<uint32_t>& group : tieGroups(mesh))
  {
    std::vector<uint32_t> slots;
    for(uint32_t t : group)
      slots.push_back(newIndexOf[t]);
    std::sort(slots.begin(), slots.end());
    for(size_t j = 0; j < group.size(); ++j)
      order[slots[j]] = group[j];
  }
  return order;
}

Renumbering reverseTies(const Mesh& mesh)
{
  Renumbering order(mesh.triangles.size());
  for(const std::vector<uint32_t>& group : tieGroups(mesh))
    for(size_t j = 0; j < group.size(); ++j)
      order[group[j]] = group[group.size() - 1 - j];
  return order;
}

uint32_t tiedTriangleCount(const Mesh& mesh)
{
  uint32_t tied = 0;
  for(const std::vector<uint32_t>& group : tieGroups(mesh))
    if(group.size() > 1)
      tied += uint32_t(group.size());
  return tied;
}

std::vector<std::vector<uint32_t>> renumberedClusters(const Mesh& mesh, const Renumbering& order,
                                                      const nvcluster_Config& config)
{
  Mesh renumbered{mesh.positions, {}};
  for(uint32_t old : order)
    renumbered.triangles.push_back(mesh.triangles[old]);
  const MeshInput                    input(renumbered);
  const nvcluster::ClusterStorage    s = cluster(input.input, config, false);
  std::vector<std::vector<uint32_t>> clusters;
  for(const nvcluster_Range& r : s.clusterItemRanges)
  {
    clusters.emplace_back();
    for(uint32_t k = r.offset; k < r.offset + r.count; ++k)
      clusters.back().push_back(order[s.items[k]]);
  }
  return clusters;
}

}  // namespace test
