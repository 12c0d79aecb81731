// Which positions of a node's split sweep need sweeping at all.
//
// The positions of each axis are cut into blocks of kPlanBlock, aligned to
// positions of the whole list (not of the node), so that the first and the
// last block of a node may be shorter. One pass over the node's boxes gives
// the union of every block, and from those the exact left and right boxes at
// every block boundary: the cost at each boundary is known without a sweep
// (the seed), and every block gets a lower bound of the cost of its positions.
// Blocks whose bound exceeds the seed cannot hold the cheapest position and
// are not swept; the rest are swept in runs. Groups of blocks are bounded
// first, so that a pruned group's blocks are never looked at one by one.
// Pruning only drops positions strictly worse than a real candidate, so the
// cheapest position (first in axis then position order) is the one a full
// sweep finds.
//
// Block unions are kept between nodes: a block that starts inside a node is
// stored at its index in the whole list. A child's list along the axis its
// parent was cut on is a piece of the parent's list, and along the other two
// the stable partition leaves a run at each end in place (Node::keptBegin,
// keptEnd); every stored block inside those parts but one cut short at the
// child's end has the union the parent stored, and only the others are
// gathered again. That saves at least a third of the plan's box gathers,
// which are random reads of the caller's boxes and the most expensive part
// of a large node's plan.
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

// Where block k of a node of n items starts: the first block has
// firstBlockSize positions (1 to kPlanBlock), every other kPlanBlock.
inline uint32_t planBlockStart(uint32_t k, uint32_t firstBlockSize)
{
  return k == 0 ? 0 : firstBlockSize + (k - 1) * kPlanBlock;
}

// The blocks of a node whose first block has firstBlockSize positions.
inline uint32_t planBlockCount(uint32_t n, uint32_t firstBlockSize)
{
  return firstBlockSize >= n ? 1 : 1 + (n - firstBlockSize + kPlanBlock - 1) / kPlanBlock;
}

struct SweepPlanInput
{
  const nvcluster_AABB*          boxes;      // the caller's boxes, by item index
  std::array<const uint32_t*, 3> lists;      // the node's list of each axis, from its first position
  uint32_t                       nodeCount;  // n
  // Positions in the first block: kPlanBlock - (the node's first position mod
  // kPlanBlock), so that blocks are aligned in the whole list.
  uint32_t firstBlockSize;
  // Per axis, the stored block unions from the node's first block that starts
  // inside it (block 0 when firstBlockSize == kPlanBlock, else block 1): the
  // plan reads the valid ones and writes the others.
  std::array<Aabb*, 3> storedBlocks;
  // Per axis, the blocks [validBegin, validEnd) whose stored unions are the
  // node's (an empty range for none).
  std::array<uint32_t, 3>     validBegin;
  std::array<uint32_t, 3>     validEnd;
  float                       nodeHalfArea;
  float                       maxAbsCoordinate;  // of the node's box: the overlap bound's rounding slack
  const int32_t*              underfill;         // per position; see kNotAdmissible
  float                       costUnderfill;
  float                       costOverlap;
  std::array<const float*, 3> extra;  // per-position costs added last, per axis, or null
};

struct SweepPlan
{
  Split                 seed;  // the cheapest block boundary, or none
  std::vector<SweepRun> runs;  // in axis then position order, at most kSweepChunk positions each
};

// The plan of a node of at least kPlanMinItems items.
SweepPlan planSweep(bool parallel, const SweepPlanInput& input);

}  // namespace nvcluster
