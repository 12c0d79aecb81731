// The modelled traversal cost: what an ideal traversal of the reference BVHs
// (reference_bvh.hpp) enters and tests, weighted per test. Pure functions,
// so that the arithmetic can be checked by hand.
//
// Two-level:   cost = node * (topNodes + nodes) + instance * instances + triangle * triangles
//              (top-level boxes entered, instance leaves included; every
//              entered cluster's bottom-level nodes and triangles)
// Flat:        cost = node * nodes + triangle * triangles
//
// Both add a per-ray base, `ray * rays`: the work every ray pays whatever
// the clustering (its generation, the call into Embree, the root box, the
// hit record). Without it the ratio of two small counts overstates every
// difference: on a flat board an AO ray enters about 3 flat nodes, so a
// clustering that adds 3 more looks twice as dear though the time grows by
// a sixth.
//
// cost_ratio = (base + two-level cost) / (base + flat cost), summed over the
// rays of a kind: above 1 the clustering costs more than the flat BVH (it
// predicts the inverse of the measured throughput ratio).
//
// The default weights are fixed constants, never fitted on the machine at
// hand, so that the gate and tune give the same answer on every CPU. They
// are this project's calibration, rounded, in nanoseconds: `clusterlab
// calibrate` (sweep/calibrate.hpp: non-negative least squares with one base
// per scene, the model's base their median) over the seven shared scenes'
// sweeps (doc/run.md, "The traversal cost of both levels", has the fit, its
// errors and its leave-one-scene-out check). Primary and AO rays differ:
// an AO ray is any-hit, shorter, and starts where a primary one ended.
#pragma once

#include <cstdint>

namespace clusterlab {

struct TraversalCounts
{
  uint64_t topNodes  = 0;  // two-level: top-level boxes entered; flat: 0
  uint64_t instances = 0;  // two-level: clusters entered; flat: 0
  uint64_t nodes     = 0;  // bottom-level nodes entered (flat: the flat BVH's)
  uint64_t triangles = 0;  // triangles tested
  uint64_t rays      = 0;

  void add(const TraversalCounts& o)
  {
    topNodes += o.topNodes, instances += o.instances, nodes += o.nodes, triangles += o.triangles, rays += o.rays;
  }
};

// Nanoseconds per ray, per box entered, per instance entered, per triangle.
struct CostWeights
{
  double ray = 0.0, node = 1.0, instance = 30.0, triangle = 10.0;
};
inline constexpr CostWeights kPrimaryCostWeights{50.0, 0.0, 28.0, 0.0};
inline constexpr CostWeights kAoCostWeights{95.0, 0.0, 17.0, 0.0};

inline double modelledCost(const TraversalCounts& c, const CostWeights& w)
{
  return w.ray * double(c.rays) + w.node * double(c.topNodes + c.nodes) + w.instance * double(c.instances) +
         w.triangle * double(c.triangles);
}

// Two-level over flat; 0 when flat costs nothing (no rays).
inline double costRatio(const TraversalCounts& twoLevel, const TraversalCounts& flat, const CostWeights& w)
{
  const double f = modelledCost(flat, w);
  return f > 0.0 ? modelledCost(twoLevel, w) / f : 0.0;
}

}  // namespace clusterlab
