#include "trace/traversal_cost.hpp"

namespace clusterlab {

ReferenceBvh flatReferenceBvh(std::span<const nvcluster_AABB> triangleBoxes)
{
  return buildReferenceBvh(triangleBoxes, kReferenceTriangleLeaf);
}

TwoLevelReference twoLevelReference(std::span<const nvcluster_AABB>  triangleBoxes,
                                    std::span<const nvcluster_AABB>  clusterBoxes,
                                    std::span<const nvcluster_Range> ranges, std::span<const uint32_t> items)
{
  TwoLevelReference r;
  r.top    = buildReferenceBvh(clusterBoxes, kReferenceInstanceLeaf);
  r.bottom = buildReferenceBvh(triangleBoxes, ranges, items, kReferenceTriangleLeaf);
  r.clusterOfTriangle.assign(triangleBoxes.size(), kNoItem);
  for(uint32_t c = 0; c < ranges.size(); ++c)
    for(uint32_t k = 0; k < ranges[c].count; ++k)
      r.clusterOfTriangle[items[ranges[c].offset + k]] = c;
  return r;
}

TraversalCounts flatRayCost(const ReferenceBvh& flat, const RayCount& ray)
{
  EnteredCounts entered;
  enterTree(flat, 0, ray.tested, ray.hitBox, entered, [](uint32_t) {});
  TraversalCounts c;
  c.nodes     = entered.nodes;
  c.triangles = entered.items;
  c.rays      = 1;
  return c;
}

TraversalCounts twoLevelRayCost(const TwoLevelReference& reference, const RayCount& ray)
{
  const uint32_t hitTriangle = ray.hitBox;
  const uint32_t hitCluster  = hitTriangle == kNoBox ? kNoItem : reference.clusterOfTriangle[hitTriangle];
  EnteredCounts  top, bottom;
  enterTree(reference.top, 0, ray.tested, hitCluster, top, [&](uint32_t cluster) {
    enterTree(reference.bottom, cluster, ray.tested, cluster == hitCluster ? hitTriangle : kNoItem, bottom,
              [](uint32_t) {});
  });
  TraversalCounts c;
  c.topNodes  = top.nodes;
  c.instances = top.items;
  c.nodes     = bottom.nodes;
  c.triangles = bottom.items;
  c.rays      = 1;
  return c;
}

}  // namespace clusterlab
