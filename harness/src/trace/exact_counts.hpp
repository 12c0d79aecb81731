// The exact counts of a view's rays, deterministic on every machine: the
// flat reference's frames and AO ends (made once, by measureFlat), the
// cluster boxes each ray pierces and the traversal cost of both levels
// through our own reference BVHs.
#pragma once

#include "cluster/cluster_table.hpp"
#include "trace/rays.hpp"
#include "trace/traversal_cost.hpp"

#include <cstdint>
#include <vector>

namespace clusterlab {

// The structures rays are traced against (structures.hpp); only their
// references pass through here, so this header needs no Embree.
class FlatStructure;
class PierceStructure;

// What every method's exact counts need of one view, made once by the flat
// reference (measureFlat) and only read afterwards:
//   frames  per pixel, the hit frame of the flat hit (zero for a miss);
//   aoEnds  per pixel and AO sample (pixel * aoSamples + sample), the closest
//           hit of the flat structure between the AO ray's start and the AO
//           distance (a closest-hit query: an occlusion query stops at any
//           hit), or the AO distance and kNoHit; a missed pixel has none.
// 8 bytes per AO ray and 28 per pixel (measure/run_options.hpp's estimate).
struct FlatView
{
  Camera                camera;
  uint32_t              index = 0;  // the view's number: it seeds the AO directions
  std::vector<HitFrame> frames;
  std::vector<RayEnd>   aoEnds;
};
// `flatHits` are the flat structure's primary hits of this view.
FlatView flatView(const FlatStructure& flat, const TriangleMesh& mesh, const Camera& camera, uint32_t viewIndex,
                  const Bounds& bounds, const TraceSettings& settings, const PrimaryFrame& flatHits);

// The exact count of each ray (pierce.hpp, rayCount): a primary ray's from
// the camera to the flat hit's frame (to kHuge on a miss), an AO ray's from
// its start on that frame to its aoEnds entry; per pixel, primary and the
// sum over its AO rays. Deterministic on every machine.
struct PiercedView
{
  std::vector<uint32_t> primary;
  std::vector<uint32_t> ao;
  uint64_t              aoRays = 0;
};

// The exact traversal cost of the same rays (traversal_cost.hpp), summed over
// the view's primary rays and over its AO rays. Deterministic on every
// machine and thread count.
struct ViewCost
{
  TraversalCounts primary, ao;
};

// A clustering's two exact counts, made in one pass over the view's rays:
// the cluster boxes pierced (`boxes`, the hit's cluster from
// reference.clusterOfTriangle) and the two-level traversal cost. With
// `perCluster`, each pierced box is also added at its cluster
// (primaryPierced, aoPierced).
struct ClusteredView
{
  PiercedView pierced;
  ViewCost    cost;
};
ClusteredView countClusteredView(const PierceStructure& boxes, const TwoLevelReference& reference,
                                 const PrimaryFrame& flatHits, const FlatView& view, const Bounds& bounds,
                                 const TraceSettings& settings, ClusterRayCounts* perCluster = nullptr);

ViewCost countFlatCost(const ReferenceBvh& flat, const PrimaryFrame& flatHits, const FlatView& view,
                       const Bounds& bounds, const TraceSettings& settings);

}  // namespace clusterlab
