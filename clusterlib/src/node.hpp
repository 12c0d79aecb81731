// A node of the bisection tree, a candidate split of it, and the sizes that
// decide how the bisection divides its work.
#pragma once

#include "cost_model.hpp"

#include <array>
#include <cstdint>
#include <limits>

namespace nvcluster {

inline constexpr uint32_t kSweepChunk       = 8192;   // positions per sweep chunk (its scratch stays in cache)
inline constexpr uint32_t kParallelMinItems = 32768;  // nodes smaller than this run on one thread
inline constexpr uint32_t kPartitionChunk   = 32768;  // items per chunk of the per-item passes
inline constexpr uint32_t kInvalid          = std::numeric_limits<uint32_t>::max();

// The item indices sorted along x, y and z, each covering every item; the
// first is the caller's output array.
using SortedLists = std::array<uint32_t*, 3>;

// Items [begin, begin + count) of every sorted list: a node is the same range
// in all three.
struct Node
{
  uint32_t begin   = 0;
  uint32_t count   = 0;
  uint32_t segment = 0;
  Aabb     box     = kEmptyAabb;  // union of the node's item boxes
  // When the node's parent was planned (its block unions are stored, see
  // sweep_plan.hpp): per axis, the positions [keptBegin, keptEnd) of the list
  // that still hold the items the parent had there, so that the stored unions
  // of the blocks inside them are the node's; and where the parent ended.
  // Along the cut axis that is the whole node; along the other two, what the
  // stable partition did not move. Empty otherwise.
  std::array<uint32_t, 3> keptBegin{};
  std::array<uint32_t, 3> keptEnd{};
  uint32_t                parentEnd = 0;
  // The node's connection deltas were left by its parent's split
  // (connection_costs.hpp).
  bool inheritsConnectionDeltas = false;
};

// Cut along `axis` before `position`: [0, position) left, the rest right.
struct Split
{
  float    cost     = std::numeric_limits<float>::max();
  uint32_t axis     = kInvalid;
  uint32_t position = kInvalid;
  Aabb     left     = kEmptyAabb;  // the children's boxes
  Aabb     right    = kEmptyAabb;

  bool valid() const { return axis != kInvalid; }
};

// The reference keeps the first minimum in axis then position order; this
// makes that a total order, so any reduction order picks the same split.
inline bool isBetter(const Split& a, const Split& b)
{
  if(a.cost != b.cost)
    return a.cost < b.cost;
  if(a.axis != b.axis)
    return a.axis < b.axis;
  return a.position < b.position;
}

}  // namespace nvcluster
