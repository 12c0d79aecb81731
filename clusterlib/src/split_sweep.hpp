// The split sweep: the cost of every split position of one chunk of a node's
// sorted list, and the cheapest. This is the hot loop of clustering; the
// recursion around it is in bisection.cpp, the cost model in cost_model.hpp.
#pragma once

#include "cost_model.hpp"

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace nvcluster {

// Positions i in [chunkBegin, chunkBegin + size) of a node of nodeCount items;
// candidate i puts items [0, i) left and [i, nodeCount) right.
struct SweepInput
{
  const nvcluster_AABB* boxes;       // the caller's boxes, by item index
  const uint32_t*       items;       // the chunk's items: the node's list from chunkBegin
  uint32_t              size;        // positions in the chunk
  uint32_t              chunkBegin;  // first position, relative to the node
  uint32_t              nodeCount;
  Aabb                  leftBefore;  // union of boxes [0, chunkBegin)
  Aabb                  rightAfter;  // union of boxes [chunkBegin + size, nodeCount)
  float                 nodeHalfArea;
  float                 maxAbsCoordinate;  // of the node's box, for rounding bounds
  const int32_t*        underfill;         // per position of the chunk; see kNotAdmissible
  float                 costUnderfill;
  float                 costOverlap;
  // Optional per-position costs added last (connectivity: ratio cut, vertex
  // underfill), per position of the chunk; null for none.
  const float* extra = nullptr;
  // Only positions cheaper than this are looked for: the best cost of the axes
  // swept before, so that the sweep can skip positions that cannot win.
  float bound = std::numeric_limits<float>::max();
};

struct SweepResult
{
  float    cost     = std::numeric_limits<float>::max();
  uint32_t position = std::numeric_limits<uint32_t>::max();  // none when no admissible split
  Aabb     left     = kEmptyAabb;
  Aabb     right    = kEmptyAabb;
};

// Scratch of one thread, grown to the largest chunk seen.
struct SweepScratch
{
  std::vector<float> boxes;  // the chunk's boxes and suffix unions, 8 floats each
};

// The union of the boxes of `count` items.
Aabb unionOfItemBoxes(const nvcluster_AABB* boxes, const uint32_t* items, uint32_t count);

// The unions of consecutive blocks of `count` items: out[0] of the first
// firstBlockSize, then one per blockSize (the last may be shorter). One pass,
// so that prefetches run ahead across block boundaries.
void unionsOfItemBlocks(const nvcluster_AABB* boxes, const uint32_t* items, uint32_t count, uint32_t firstBlockSize,
                        uint32_t blockSize, Aabb* out);

// The cheapest admissible position cheaper than input.bound (the first of
// equal costs), or none. Uses SSE where
// available; both paths compute splitCost()'s operations in its order and give
// identical results.
SweepResult sweepChunk(const SweepInput& input, SweepScratch& scratch);
SweepResult sweepChunkScalar(const SweepInput& input, SweepScratch& scratch);

}  // namespace nvcluster
