#include "sweep_plan.hpp"

#include "parallel.hpp"
#include "split_sweep.hpp"

#include <algorithm>
#include <limits>

namespace nvcluster {
namespace {

constexpr size_t kBlocksPerTask = 64;

// Per axis, with m blocks: prefix[k] is the union of blocks [0, k) (the left
// box at position k * kPlanBlock), suffix[k] that of blocks [k, m) (the right
// box there); prefix[0] and suffix[m] are empty.
struct BlockBoxes
{
  uint32_t          blockCount;
  std::vector<Aabb> prefix[3];
  std::vector<Aabb> suffix[3];
};

BlockBoxes blockBoxes(bool parallel, const SweepPlanInput& in)
{
  const uint32_t n = in.nodeCount, m = (n + kPlanBlock - 1) / kPlanBlock;
  BlockBoxes     b{m, {}, {}};
  for(uint32_t axis = 0; axis < 3; ++axis)
  {
    b.prefix[axis].resize(m + 1);
    b.suffix[axis].resize(m + 1);
  }
  // The block unions go into suffix[k] first; min and max are exact, so any
  // order of the unions gives the same boxes.
  forEachRange(parallel, size_t(m) * 3, kBlocksPerTask, [&](ChunkRange chunk) {
    for(size_t c = chunk.begin; c < chunk.end; ++c)
    {
      const uint32_t axis = uint32_t(c / m), k = uint32_t(c % m);
      const uint32_t begin = k * kPlanBlock, end = std::min(n, begin + kPlanBlock);
      b.suffix[axis][k] = unionOfItemBoxes(in.boxes, in.lists[axis] + begin, end - begin);
    }
  });
  for(uint32_t axis = 0; axis < 3; ++axis)
  {
    std::vector<Aabb>& prefix = b.prefix[axis];
    std::vector<Aabb>& suffix = b.suffix[axis];
    prefix[0]                 = kEmptyAabb;
    for(uint32_t k = 0; k < m; ++k)
      prefix[k + 1] = unite(prefix[k], suffix[k]);
    suffix[m] = kEmptyAabb;
    for(uint32_t k = m; k-- > 0;)
      suffix[k] = unite(suffix[k + 1], suffix[k]);
  }
  return b;
}

// The cost at position i with the exact boxes, in the operations and order of
// the sweep (split_sweep.cpp), so that it has the same bits.
float boundaryCost(const SweepPlanInput& in, uint32_t axis, uint32_t i, const Aabb& left, const Aabb& right)
{
  const uint32_t n    = in.nodeCount;
  float          cost = halfArea(left) * float(i) + halfArea(right) * float(n - i);
  cost += in.nodeHalfArea * float(in.underfill[i]) * in.costUnderfill;
  if(in.costOverlap != 0.0f)
    cost += halfArea(overlapBox(left, right)) * float(n) * in.costOverlap;
  if(in.extra[axis])
    cost += in.extra[axis][i];
  return cost;
}

// The cheapest admissible block boundary, the first of equal costs in axis
// then position order.
Split seedSplit(const SweepPlanInput& in, const BlockBoxes& b)
{
  Split best;
  for(uint32_t axis = 0; axis < 3; ++axis)
    for(uint32_t k = 1; k < b.blockCount; ++k)
    {
      const uint32_t i = k * kPlanBlock;
      if(in.underfill[i] == kNotAdmissible)
        continue;
      const float cost = boundaryCost(in, axis, i, b.prefix[axis][k], b.suffix[axis][k]);
      if(cost < best.cost)
        best = Split{cost, axis, i, b.prefix[axis][k], b.suffix[axis][k]};
    }
  return best;
}

// Per block, the smallest underfill of its admissible positions (the table is
// shared by the three axes), or kNoneAdmissible. Read as unsigned,
// kNotAdmissible is the largest value, so a plain minimum skips it.
constexpr uint32_t kNoneAdmissible = uint32_t(kNotAdmissible);

std::vector<uint32_t> blockMinUnderfill(const SweepPlanInput& in, uint32_t blockCount)
{
  std::vector<uint32_t> result(blockCount);
  const uint32_t        n = in.nodeCount;
  for(uint32_t k = 0; k < blockCount; ++k)
  {
    const uint32_t end = std::min(n, (k + 1) * kPlanBlock);
    uint32_t       low = kNoneAdmissible;
    for(uint32_t i = std::max(k * kPlanBlock, 1u); i < end; ++i)
      low = std::min(low, uint32_t(in.underfill[i]));
    result[k] = low;
  }
  return result;
}

// A lower bound of the cost of every admissible position of block k (with
// minUnderfill its smallest underfill). For i in [a, b) the left box contains
// the boxes [0, a) and the right box those [b - 1, n) and so [b, n); float
// rounding is monotone, so with non-negative cost weights each term is at
// least its value for those boxes and counts, the overlap term at least 0,
// and the extra costs at least their minimum over the block.
float blockLowerBound(const SweepPlanInput& in, const BlockBoxes& b, uint32_t axis, uint32_t k, uint32_t minUnderfill)
{
  const uint32_t n = in.nodeCount, a = k * kPlanBlock, end = std::min(n, a + kPlanBlock);
  const float    left  = a == 0 ? 0.0f : halfArea(b.prefix[axis][k]) * float(a);
  const float    right = end == n ? 0.0f : halfArea(b.suffix[axis][k + 1]) * float(n - (end - 1));
  float          bound = left + right;
  bound += in.nodeHalfArea * float(minUnderfill) * in.costUnderfill;
  if(in.extra[axis])
    bound += *std::min_element(in.extra[axis] + std::max(a, 1u), in.extra[axis] + end);
  return bound;
}

}  // namespace

SweepPlan planSweep(bool parallel, const SweepPlanInput& in)
{
  const BlockBoxes            b = blockBoxes(parallel, in);
  SweepPlan                   plan{seedSplit(in, b), {}};
  const bool                  prune        = plan.seed.valid() && in.costUnderfill >= 0.0f && in.costOverlap >= 0.0f;
  const uint32_t              n            = in.nodeCount;
  const std::vector<uint32_t> minUnderfill = blockMinUnderfill(in, b.blockCount);
  for(uint32_t axis = 0; axis < 3; ++axis)
  {
    uint32_t runBegin = kInvalid;  // first block of the open run
    auto     closeRun = [&](uint32_t endBlock) {
      if(runBegin == kInvalid)
        return;
      plan.runs.push_back(SweepRun{axis, runBegin * kPlanBlock, std::min(n, endBlock * kPlanBlock),
                                   b.prefix[axis][runBegin], b.suffix[axis][endBlock]});
      runBegin = kInvalid;
    };
    for(uint32_t k = 0; k < b.blockCount; ++k)
    {
      // A block without admissible positions has nothing to sweep.
      const bool needed = minUnderfill[k] != kNoneAdmissible &&
                          !(prune && blockLowerBound(in, b, axis, k, minUnderfill[k]) > plan.seed.cost);
      if(!needed)
        closeRun(k);
      else
      {
        if(runBegin != kInvalid && (k - runBegin) * kPlanBlock >= kSweepChunk)
          closeRun(k);
        if(runBegin == kInvalid)
          runBegin = k;
      }
    }
    closeRun(b.blockCount);
  }
  return plan;
}

}  // namespace nvcluster
