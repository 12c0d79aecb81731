// Rays traced through Embree: the timed primary and AO passes of a
// structure (the trace times and the pixels' hits, AO and cycles), and the
// cluster visits Embree's counting structure reports.
#pragma once

#include "cluster/cluster_table.hpp"
#include "trace/rays.hpp"

#include <cstdint>
#include <vector>

namespace clusterlab {

// The structures rays are traced against (structures.hpp); only their
// references pass through here, so this header needs no Embree.
struct TraceTarget;
class ClusteredStructures;

struct TraceTimes
{
  double   primarySeconds = 0.0;
  double   aoSeconds      = 0.0;
  uint64_t primaryRays    = 0;
  uint64_t aoRays         = 0;
  // Per tile, of the passes that measure rays per second (empty with
  // pixelTimes and for the counting structure).
  TileTimes primaryTiles, aoTiles;
};

// Traces a view with a structure: primary hits, AO (fraction unoccluded) per
// pixel (empty without AO samples), trace cycles per pixel (primary and AO;
// empty without pixelTimes), and the wall times.
struct TracedView
{
  PrimaryFrame       primary;
  std::vector<float> ao;
  std::vector<float> cycles;
  TraceTimes         times;
};
TracedView traceView(const TraceTarget& target, const Camera& camera, uint32_t viewIndex, const Bounds& bounds,
                     const TraceSettings& settings);
// The same into `out`, reusing its storage (no allocation when traced again).
void traceView(const TraceTarget& target, const Camera& camera, uint32_t viewIndex, const Bounds& bounds,
               const TraceSettings& settings, TracedView& out);

// Cluster visits of every primary ray and the sum over each pixel's AO rays,
// through the counting structure; also its primary hits, for the agreement
// check. Deterministic. With `perCluster`, each visit is also added at its
// cluster (primaryVisits, aoVisits).
struct VisitView
{
  PrimaryFrame          primary;
  std::vector<uint32_t> primaryVisits;
  std::vector<uint32_t> aoVisits;
  uint64_t              aoRays = 0;
};
VisitView countVisits(const ClusteredStructures& clusters, const Camera& camera, uint32_t viewIndex,
                      const Bounds& bounds, const TraceSettings& settings, ClusterRayCounts* perCluster = nullptr);

}  // namespace clusterlab
