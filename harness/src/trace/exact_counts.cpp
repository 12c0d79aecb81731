#include "trace/exact_counts.hpp"

#include "trace/pierce.hpp"
#include "trace/ray_queries.hpp"

namespace clusterlab {

static_assert(sizeof(HitFrame) == 28, "the memory estimate counts 28 bytes a pixel and view (run_options.hpp)");

FlatView flatView(const FlatStructure& flat, const TriangleMesh& mesh, const Camera& camera, uint32_t viewIndex,
                  const Bounds& bounds, const TraceSettings& s, const PrimaryFrame& flatHits)
{
  FlatView view;
  view.camera = camera;
  view.index  = viewIndex;
  view.frames.resize(size_t(s.width) * s.height);
  view.aoEnds.resize(size_t(s.width) * s.height * s.aoSamples);
  const CameraRays rays(camera, s.width, s.height);
  forEachTile(s.width, s.height, s.threads, [&](uint32_t x, uint32_t y) {
    const uint32_t pixel = y * s.width + x;
    if(flatHits.hits[pixel].triangle == kNoHit)
      return;
    float d[3];
    rays.direction(x, y, d);
    const HitFrame& frame = view.frames[pixel] = exactHitFrame(mesh, flatHits.hits[pixel].triangle, rays.origin(), d);
    forEachAoRay(frame.point, frame.normal, viewIndex, pixel, bounds, s,
                 [&](uint32_t k, const float o[3], const float a[3], float tnear, float tfar) {
                   view.aoEnds[size_t(pixel) * s.aoSamples + k] = closestFlatHit(flat, o, a, tnear, tfar);
                 });
  });
  return view;
}

namespace {

// Every exactly counted ray of a view, from the flat hits, in parallel over
// tiles: count(pixel, isAo, ray) with ray.hitBox the mesh triangle the ray
// ends on (kNoBox for a miss). The one place that decides each ray's
// segment for the pierced and the traversal counts.
template <class Count>
void forEachExactRay(const PrimaryFrame& flatHits, const FlatView& view, const Bounds& bounds, const TraceSettings& s,
                     Count&& count)
{
  const float      diagonal = bounds.diagonal();
  const CameraRays rays(view.camera, s.width, s.height);
  forEachTile(s.width, s.height, s.threads, [&](uint32_t x, uint32_t y) {
    const uint32_t pixel = y * s.width + x;
    const Hit&     hit   = flatHits.hits[pixel];
    float          d[3];
    rays.direction(x, y, d);
    if(hit.triangle == kNoHit)
    {
      count(pixel, false, rayCount(rays.origin(), d, 0.0f, kHuge, kNoBox, diagonal));
      return;
    }
    const HitFrame& frame = view.frames[pixel];
    count(pixel, false, rayCount(rays.origin(), d, 0.0f, frame.t, hit.triangle, diagonal));
    forEachAoRay(frame.point, frame.normal, view.index, pixel, bounds, s,
                 [&](uint32_t k, const float o[3], const float a[3], float tnear, float) {
                   const RayEnd& e = view.aoEnds[size_t(pixel) * s.aoSamples + k];
                   count(pixel, true, rayCount(o, a, tnear, e.t, e.triangle, diagonal));
                 });
  });
}

uint64_t aoRaysOf(const PrimaryFrame& flatHits, const TraceSettings& s)
{
  uint64_t rays = 0;
  for(const Hit& h : flatHits.hits)
    rays += h.triangle != kNoHit ? s.aoSamples : 0;
  return rays;
}

// Per-pixel counts summed in pixel order: the same total whatever the tiles.
ViewCost summed(const std::vector<TraversalCounts>& primary, const std::vector<TraversalCounts>& ao)
{
  ViewCost cost;
  for(size_t p = 0; p < primary.size(); ++p)
    cost.primary.add(primary[p]), cost.ao.add(ao[p]);
  return cost;
}

}  // namespace

ClusteredView countClusteredView(const PierceStructure& boxes, const TwoLevelReference& reference,
                                 const PrimaryFrame& flatHits, const FlatView& view, const Bounds& bounds,
                                 const TraceSettings& s, ClusterRayCounts* perCluster)
{
  uint64_t*                    primaryTally = perCluster ? perCluster->primaryPierced.data() : nullptr;
  uint64_t*                    aoTally      = perCluster ? perCluster->aoPierced.data() : nullptr;
  ClusteredView                out;
  const size_t                 pixels = size_t(s.width) * s.height;
  std::vector<TraversalCounts> primaryCost(pixels), aoCost(pixels);
  out.pierced.primary.assign(pixels, 0);
  out.pierced.ao.assign(pixels, 0);
  forEachExactRay(flatHits, view, bounds, s, [&](uint32_t pixel, bool isAo, const RayCount& ray) {
    (isAo ? aoCost : primaryCost)[pixel].add(twoLevelRayCost(reference, ray));
    RayCount toCluster = ray;  // the pierced count ends on the hit's cluster box
    toCluster.hitBox   = ray.hitBox == kNoBox ? kNoBox : reference.clusterOfTriangle[ray.hitBox];
    (isAo ? out.pierced.ao : out.pierced.primary)[pixel] += boxes.count(toCluster, isAo ? aoTally : primaryTally);
  });
  out.pierced.aoRays = aoRaysOf(flatHits, s);
  out.cost           = summed(primaryCost, aoCost);
  return out;
}

ViewCost countFlatCost(const ReferenceBvh& flat, const PrimaryFrame& flatHits, const FlatView& view,
                       const Bounds& bounds, const TraceSettings& s)
{
  const size_t                 pixels = size_t(s.width) * s.height;
  std::vector<TraversalCounts> primary(pixels), ao(pixels);
  forEachExactRay(flatHits, view, bounds, s, [&](uint32_t pixel, bool isAo, const RayCount& ray) {
    (isAo ? ao : primary)[pixel].add(flatRayCost(flat, ray));
  });
  return summed(primary, ao);
}

}  // namespace clusterlab
