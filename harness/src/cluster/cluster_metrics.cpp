#include "cluster/cluster_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace clusterlab {
namespace {

// Binned SAH (16 bins on centroids, the longest centroid axis), recursive
// over an index range.
struct SahBuilder
{
  const std::vector<nvcluster_AABB>& boxes;
  std::vector<uint32_t>              order;
  uint32_t                           leafSize;
  double                             cost = 0.0;

  float centre(uint32_t i, int a) const { return (boxes[i].bboxMin[a] + boxes[i].bboxMax[a]) * 0.5f; }

  void build(uint32_t begin, uint32_t end, int depth)
  {
    nvcluster_AABB box{};
    float          lo[3]{kHuge, kHuge, kHuge}, hi[3]{-kHuge, -kHuge, -kHuge};
    for(uint32_t k = begin; k < end; ++k)
    {
      growBox(box, boxes[order[k]]);
      for(int a = 0; a < 3; ++a)
        lo[a] = std::min(lo[a], centre(order[k], a)), hi[a] = std::max(hi[a], centre(order[k], a));
    }
    const uint32_t n = end - begin;
    if(n <= leafSize || depth > 64)
    {
      cost += double(n) * boxHalfArea(box);
      return;
    }
    cost += boxHalfArea(box);  // traversal of this inner node
    const int   axis   = (hi[0] - lo[0] >= hi[1] - lo[1] && hi[0] - lo[0] >= hi[2] - lo[2])
                             ? 0
                             : (hi[1] - lo[1] >= hi[2] - lo[2] ? 1 : 2);
    const float extent = hi[axis] - lo[axis];
    uint32_t    middle = begin + n / 2;
    if(extent > 0)
    {
      constexpr int  kBins = 16;
      nvcluster_AABB binBox[kBins];
      uint32_t       binCount[kBins]{};
      auto binOf = [&](uint32_t i) { return std::min(kBins - 1, int((centre(i, axis) - lo[axis]) / extent * kBins)); };
      for(uint32_t k = begin; k < end; ++k)
      {
        const int b = binOf(order[k]);
        growBox(binBox[b], boxes[order[k]]);
        ++binCount[b];
      }
      double         best      = 1e300;
      int            bestSplit = kBins / 2;
      nvcluster_AABB left{};
      uint32_t       leftCount = 0;
      for(int s = 1; s < kBins; ++s)
      {
        growBox(left, binBox[s - 1]);
        leftCount += binCount[s - 1];
        nvcluster_AABB right{};
        uint32_t       rightCount = 0;
        for(int b = s; b < kBins; ++b)
          growBox(right, binBox[b]), rightCount += binCount[b];
        if(leftCount == 0 || rightCount == 0)
          continue;
        const double c = boxHalfArea(left) * leftCount + boxHalfArea(right) * rightCount;
        if(c < best)
          best = c, bestSplit = s;
      }
      const auto split =
          std::partition(order.begin() + begin, order.begin() + end, [&](uint32_t i) { return binOf(i) < bestSplit; });
      middle = uint32_t(split - order.begin());
    }
    if(middle == begin || middle == end)
    {
      // All centroids in one bin: split in the middle of the sorted order.
      std::nth_element(order.begin() + begin, order.begin() + begin + n / 2, order.begin() + end,
                       [&](uint32_t a, uint32_t b) { return centre(a, axis) < centre(b, axis); });
      middle = begin + n / 2;
    }
    build(begin, middle, depth + 1);
    build(middle, end, depth + 1);
  }
};

}  // namespace

double sahCost(const std::vector<nvcluster_AABB>& boxes, uint32_t leafSize, double rootHalfArea)
{
  if(boxes.empty() || rootHalfArea <= 0)
    return 0.0;
  SahBuilder builder{boxes, std::vector<uint32_t>(boxes.size()), leafSize};
  for(uint32_t i = 0; i < boxes.size(); ++i)
    builder.order[i] = i;
  builder.build(0, uint32_t(boxes.size()), 0);
  return builder.cost / rootHalfArea;
}

double flatSahCost(const ClusterItems& items)
{
  nvcluster_AABB root{};
  for(const nvcluster_AABB& b : items.boxes)
    growBox(root, b);
  return sahCost(items.boxes, 4, boxHalfArea(root));
}

std::vector<nvcluster_AABB> clusterBoxes(const ClusterItems& items, const Clustering& clustering)
{
  std::vector<nvcluster_AABB> boxes(clustering.ranges.size());
  for(size_t c = 0; c < clustering.ranges.size(); ++c)
    for(uint32_t k = clustering.ranges[c].offset; k < clustering.ranges[c].offset + clustering.ranges[c].count; ++k)
      growBox(boxes[c], items.boxes[clustering.items[k]]);
  return boxes;
}

std::vector<uint32_t> clusterOfTriangle(const Clustering& clustering, uint32_t triangleCount)
{
  std::vector<uint32_t> cluster(triangleCount);
  for(uint32_t c = 0; c < clustering.ranges.size(); ++c)
    for(uint32_t k = 0; k < clustering.ranges[c].count; ++k)
      cluster[clustering.items[clustering.ranges[c].offset + k]] = c;
  return cluster;
}

ClusterMetrics clusterMetrics(const TriangleMesh& mesh, const ClusterItems& items, const Clustering& clustering,
                              uint32_t maxClusterSize, double flatCost)
{
  ClusterMetrics m;
  m.basic = clusterStats(items.boxes, clustering.ranges, clustering.items, maxClusterSize);
  nvcluster_AABB root{};
  for(const nvcluster_AABB& b : items.boxes)
    growBox(root, b);
  const double rootHalfArea = boxHalfArea(root);

  const std::vector<nvcluster_AABB> boxes   = clusterBoxes(items, clustering);
  const std::vector<uint32_t>       indices = flattenIndices(mesh);
  std::vector<uint32_t>             vertices;
  double                            bottomCost = 0.0;
  for(size_t c = 0; c < clustering.ranges.size(); ++c)
  {
    const nvcluster_Range       r = clustering.ranges[c];
    std::vector<nvcluster_AABB> own;
    for(uint32_t k = r.offset; k < r.offset + r.count; ++k)
      own.push_back(items.boxes[clustering.items[k]]);
    const uint32_t unique = uniqueVertexCount(indices, r, clustering.items, vertices);
    m.uniqueVertices.push_back(unique);
    m.meanUniqueVertices += unique;
    m.maxUniqueVertices = std::max(m.maxUniqueVertices, unique);
    if(m.sizeHistogram.size() <= r.count)
      m.sizeHistogram.resize(r.count + 1, 0);
    ++m.sizeHistogram[r.count];
    bottomCost += sahCost(own, 4, rootHalfArea);
  }
  if(!clustering.ranges.empty())
    m.meanUniqueVertices /= double(clustering.ranges.size());

  // Pairwise overlaps: sweep along x over clusters sorted by their min x.
  std::vector<uint32_t> order(boxes.size());
  for(uint32_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return boxes[a].bboxMin[0] < boxes[b].bboxMin[0]; });
  double overlap = 0.0;
  for(size_t i = 0; i < order.size(); ++i)
  {
    const nvcluster_AABB& a = boxes[order[i]];
    for(size_t j = i + 1; j < order.size() && boxes[order[j]].bboxMin[0] <= a.bboxMax[0]; ++j)
    {
      const nvcluster_AABB& b = boxes[order[j]];
      nvcluster_AABB        x;
      bool                  empty = false;
      for(int k = 0; k < 3; ++k)
      {
        x.bboxMin[k] = std::max(a.bboxMin[k], b.bboxMin[k]);
        x.bboxMax[k] = std::min(a.bboxMax[k], b.bboxMax[k]);
        empty |= x.bboxMin[k] > x.bboxMax[k];
      }
      if(!empty)
        overlap += boxHalfArea(x);
    }
  }
  m.overlapRatio = rootHalfArea > 0 ? overlap / rootHalfArea : 0.0;
  // Two-level cost: the top tree over cluster boxes (a cluster per leaf,
  // its leaf cost replaced by the cluster's own tree), plus those trees.
  const double topCost   = sahCost(boxes, 1, rootHalfArea);
  double       topLeaves = 0.0;
  for(const nvcluster_AABB& b : boxes)
    topLeaves += boxHalfArea(b) / rootHalfArea;
  m.sahCostRatio = flatCost > 0 ? (topCost - topLeaves + bottomCost) / flatCost : 0.0;
  return m;
}

}  // namespace clusterlab
