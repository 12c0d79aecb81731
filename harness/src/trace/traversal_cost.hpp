// The exact traversal cost of one ray in each structure: what an ideal
// traversal of the reference BVHs (reference_bvh.hpp) enters, counted as
// cost_model.hpp's TraversalCounts. Like the pierced count (pierce.hpp) it
// depends only on the float boxes and the ray's segment, so it is the same
// on every machine, ISA and thread count.
#pragma once

#include "trace/cost_model.hpp"
#include "trace/pierce.hpp"
#include "trace/reference_bvh.hpp"

#include <nvcluster/nvcluster.h>

#include <span>
#include <vector>

namespace clusterlab {

// The leaf sizes of reference_bvh.hpp's documentation.
inline constexpr uint32_t kReferenceTriangleLeaf = 4, kReferenceInstanceLeaf = 1;

// The flat reference: one BVH over every triangle box.
ReferenceBvh flatReferenceBvh(std::span<const nvcluster_AABB> triangleBoxes);

// A clustering's two levels: the top over the cluster boxes, one instance
// per leaf; below it one tree per cluster over its triangles.
struct TwoLevelReference
{
  ReferenceBvh          top, bottom;
  std::vector<uint32_t> clusterOfTriangle;
};
TwoLevelReference twoLevelReference(std::span<const nvcluster_AABB>  triangleBoxes,
                                    std::span<const nvcluster_AABB>  clusterBoxes,
                                    std::span<const nvcluster_Range> ranges, std::span<const uint32_t> items);

// One ray's counts. `ray.hitBox` is the mesh triangle the ray ends on
// (kNoBox for a miss) and ray.tested the segment the boxes are tested against
// (pierce.hpp's rayCount with that triangle).
TraversalCounts flatRayCost(const ReferenceBvh& flat, const RayCount& ray);
TraversalCounts twoLevelRayCost(const TwoLevelReference& reference, const RayCount& ray);

}  // namespace clusterlab
