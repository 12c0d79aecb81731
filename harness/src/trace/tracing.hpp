// Cameras, primary and ambient-occlusion rays, and the per-pixel buffers the
// metrics and images are made from.
#pragma once

#include "cluster/cluster_table.hpp"
#include "scene/mesh.hpp"
#include "trace/trace_results.hpp"
#include "trace/traversal_cost.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace clusterlab {

// The structures rays are traced against (structures.hpp); only their
// references pass through here, so this header needs no Embree.
struct TraceTarget;
class FlatStructure;
class ClusteredStructures;
class PierceStructure;

struct Bounds
{
  Vec3  lo{kHuge, kHuge, kHuge};
  Vec3  hi{-kHuge, -kHuge, -kHuge};
  float diagonal() const;
};
Bounds meshBounds(const TriangleMesh& mesh);

struct TraceSettings
{
  uint32_t width      = 1024;
  uint32_t height     = 768;
  uint32_t aoSamples  = 8;
  float    aoDistance = 0.1f;  // fraction of the scene's diagonal
  int      threads    = 0;     // 0: all
  // Rays per Embree call for flat and two-level: 1 (rtcIntersect1 /
  // rtcOccluded1), 4, 8 or 16 (rtcIntersect4/8/16, rtcOccluded4/8/16).
  // Visit counts always use single rays.
  uint32_t packets = 1;
  // Read the cycle counter around every pixel (for the trace-time heatmap).
  // Off for the passes that measure rays per second: in a virtual machine the
  // counter can cost as much as a ray.
  bool pixelTimes = false;
};

// One view's primary hits (reference: the flat structure).
struct PrimaryFrame
{
  uint32_t         width = 0, height = 0;
  std::vector<Hit> hits;
};

// A camera's primary rays at one image size: the basis, the field of view's
// scale and the aspect ratio are worked out once per view, so a ray costs
// only its pixel's offset and one normalisation.
class CameraRays
{
public:
  CameraRays(const Camera& camera, uint32_t width, uint32_t height);
  const float* origin() const { return m_origin; }
  // Ray direction of pixel (x, y) through its centre, of unit length.
  void direction(uint32_t x, uint32_t y, float direction[3]) const;

private:
  float    m_origin[3];
  Vec3     m_forward, m_right, m_up;
  float    m_scale, m_aspect;
  uint32_t m_width, m_height;
};

// The AO sample directions are cosine-weighted around the normal facing the
// viewer; their random numbers hash (view, pixel, sample), so every run and
// every structure traces the same rays.
void aoDirection(const float normal[3], uint32_t view, uint32_t pixel, uint32_t sample, float direction[3]);

struct TraceTimes
{
  double   primarySeconds = 0.0;
  double   aoSeconds      = 0.0;
  uint64_t primaryRays    = 0;
  uint64_t aoRays         = 0;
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

// Where a flat hit's AO rays start: the primary ray's distance to the hit
// triangle's plane, the point there and the plane's normal facing the
// viewer, worked out in double from the triangle's vertices (not Embree's
// distance and normal, whose last bits depend on the ISA).
struct HitFrame
{
  float t = 0.0f;
  float point[3]{}, normal[3]{};
};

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

// Hits agree when both miss, or both hit at distances within a relative
// 1e-4; a different triangle at the same distance is a tie (shared edge or
// duplicated surface). A ray on which one structure goes further than the
// other (misses, or hits something behind) is an edge crack, not a wrong
// answer, when the nearer hit lies on its triangle's boundary (`onEdge`):
// Embree's triangle test rounds by the leaf layout it stores (each layout
// precomputes edges its own way), so a ray grazing an edge can pass between
// two triangles in one structure and not in another.
// fraction() counts only agreeing rays.
struct Agreement
{
  uint64_t rays = 0, agreeing = 0, ties = 0, edgeCracks = 0;
  double   fraction() const { return rays ? double(agreeing) / double(rays) : 1.0; }
  // Every ray agrees or is an edge crack.
  bool consistent() const { return agreeing + edgeCracks == rays; }
};
// Whether pixel `pixel`'s primary ray meets mesh triangle `triangle` on its
// boundary; empty: never (every hit/miss disagreement is a disagreement).
using EdgeTest = std::function<bool(uint32_t pixel, uint32_t triangle)>;
Agreement compareHits(const PrimaryFrame& reference, const PrimaryFrame& other, const EdgeTest& onEdge = {});

// The edge test of a view's primary rays: the ray meets the triangle's plane
// (in double, as exactHitFrame) within `tolerance`, in scene units, of the
// triangle's boundary.
EdgeTest primaryEdgeTest(const TriangleMesh& mesh, const Camera& camera, uint32_t width, uint32_t height,
                         double tolerance);
// The distance of `point` from the boundary of mesh triangle `triangle`: from
// the nearest point of its three edges.
double distanceFromBoundary(const TriangleMesh& mesh, uint32_t triangle, const double point[3]);

}  // namespace clusterlab
