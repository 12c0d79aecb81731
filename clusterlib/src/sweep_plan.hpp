// Which positions of a node's split sweep need sweeping at all.
//
// The positions of each axis are cut into blocks of kPlanBlock. One pass over
// the node's boxes gives the union of every block, and from those the exact
// left and right boxes at every block boundary: the cost at each boundary is
// known without a sweep (the seed), and every block gets a lower bound of the
// cost of its positions. Blocks whose bound exceeds the seed cannot hold the
// cheapest position and are not swept; the rest are swept in runs. Pruning
// only drops positions strictly worse than a real candidate, so the cheapest
// position (first in axis then position order) is the one a full sweep finds.
#pragma once

#include "cost_model.hpp"
#include "node.hpp"

#include <nvcluster/nvcluster.h>

#include <array>
#include <cstdint>
#include <vector>

namespace nvcluster {

inline constexpr uint32_t kPlanBlock    = 64;   // positions per block of the plan
inline constexpr uint32_t kPlanMinItems = 256;  // smaller nodes are swept whole

// Positions [begin, end) of one axis, relative to the node, to sweep with the
// union of the boxes before and after them.
struct SweepRun
{
  uint32_t axis;
  uint32_t begin;
  uint32_t end;
  Aabb     leftBefore;  // union of boxes [0, begin)
  Aabb     rightAfter;  // union of boxes [end, n)
};

struct SweepPlanInput
{
  const nvcluster_AABB*          boxes;      // the caller's boxes, by item index
  std::array<const uint32_t*, 3> lists;      // the node's list of each axis, from its first position
  uint32_t                       nodeCount;  // n
  float                          nodeHalfArea;
  const int32_t*                 underfill;  // per position; see kNotAdmissible
  float                          costUnderfill;
  float                          costOverlap;
  std::array<const float*, 3>    extra;  // per-position costs added last, per axis, or null
};

struct SweepPlan
{
  Split                 seed;  // the cheapest block boundary, or none
  std::vector<SweepRun> runs;  // in axis then position order, at most kSweepChunk positions each
};

// The plan of a node of at least kPlanMinItems items.
SweepPlan planSweep(bool parallel, const SweepPlanInput& input);

}  // namespace nvcluster
