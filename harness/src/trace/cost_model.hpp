// The modelled traversal cost: what an ideal traversal of the reference BVHs
// (reference_bvh.hpp) enters and tests, weighted per test. Pure functions,
// so that the arithmetic can be checked by hand.
//
// Two-level:   cost = node * (topNodes + nodes) + instance * instances + triangle * triangles
//              (top-level boxes entered, instance leaves included; every
//              entered cluster's bottom-level nodes and triangles)
// Flat:        cost = node * nodes + triangle * triangles
//
// cost_ratio = two-level cost / flat cost, summed over the rays of a kind:
// above 1 the clustering costs more than the flat BVH (it predicts the
// inverse of the measured throughput ratio).
//
// The default weights are fixed constants, never fitted on the machine at
// hand, so that the gate and tune give the same answer on every CPU. They
// are this project's calibration, rounded: `clusterlab calibrate` with one
// base per scene over 6 shared scenes x 16 points at --repeat 3 (doc/tune.md)
// fitted, per AO ray, node 1.04 ns, instance 29.2 ns, triangle 10.6 ns
// (R^2 0.93), and per primary ray 2.7, 44 and 12.5 ns (R^2 0.88). Only the
// instance entry is well determined (+-7 ns; a second session's sweeps gave
// 30 +- 5 ns): over a knob grid a scene's node and triangle counts rise
// together, so their split (+-3 ns and +-30 ns) is the first fit's point
// estimate, not a measurement. An
// instance entry is dear because Embree transforms the ray and starts a new
// traversal; a triangle test dearer than one box of our binary reference BVH
// because Embree's wide nodes test four boxes in one instruction. The first
// model (node 1, instance 2, triangle 1, after Embree's SAH convention
// travCost = intCost = 1) ranked the AO points of q3_oacmpctf3 and
// kicad_samtec_fmc worse against their median times (Spearman +0.78 and
// -0.12, against +0.91 and +0.18 with these). `clusterlab calibrate` fits them to a user's machine and
// prints how well the model explains its timings.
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

struct CostWeights
{
  double node = 1.0, instance = 30.0, triangle = 10.0;
};
inline constexpr CostWeights kDefaultCostWeights{};

inline double modelledCost(const TraversalCounts& c, const CostWeights& w = kDefaultCostWeights)
{
  return w.node * double(c.topNodes + c.nodes) + w.instance * double(c.instances) + w.triangle * double(c.triangles);
}

// Two-level over flat; 0 when flat costs nothing (no rays).
inline double costRatio(const TraversalCounts& twoLevel, const TraversalCounts& flat,
                        const CostWeights& w = kDefaultCostWeights)
{
  const double f = modelledCost(flat, w);
  return f > 0.0 ? modelledCost(twoLevel, w) / f : 0.0;
}

}  // namespace clusterlab
