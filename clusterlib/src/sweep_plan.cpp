#include "sweep_plan.hpp"

#include "parallel.hpp"
#include "split_sweep.hpp"

#include <algorithm>
#include <limits>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace nvcluster {
namespace {

constexpr uint32_t kBlocksPerTask = 64;
constexpr uint32_t kGroupBlocks   = 32;  // blocks per group of the plan's first bounds

// Per axis, with m blocks: prefix[k] is the union of blocks [0, k) (the left
// box at the start of block k), suffix[k] that of blocks [k, m) (the right
// box there); prefix[0] and suffix[m] are empty.
struct BlockBoxes
{
  uint32_t          blockCount;
  std::vector<Aabb> prefix[3];
  std::vector<Aabb> suffix[3];
};

// Blocks [begin, end) of one axis to gather.
struct GatherPiece
{
  uint32_t axis, begin, end;
};

BlockBoxes blockBoxes(bool parallel, const SweepPlanInput& in)
{
  const uint32_t n = in.nodeCount, first = in.firstBlockSize, m = planBlockCount(n, first);
  const uint32_t owned0 = first == kPlanBlock ? 0 : 1;  // the first block stored
  BlockBoxes     b{m, {}, {}};
  // The block unions go into suffix[k] first: the stored ones, then the
  // gathered ones, in pieces of consecutive blocks so that a gather streams
  // through a piece with its prefetches running ahead.
  std::vector<GatherPiece> pieces;
  for(uint32_t axis = 0; axis < 3; ++axis)
  {
    b.prefix[axis].resize(m + 1);
    b.suffix[axis].resize(m + 1);
    const uint32_t validBegin = std::max(in.validBegin[axis], owned0), validEnd = std::min(in.validEnd[axis], m);
    auto           addPieces = [&](uint32_t begin, uint32_t end) {
      for(uint32_t k = begin; k < end; k += kBlocksPerTask)
        pieces.push_back(GatherPiece{axis, k, std::min(end, k + kBlocksPerTask)});
    };
    if(validBegin < validEnd)
    {
      std::copy(in.storedBlocks[axis] + (validBegin - owned0), in.storedBlocks[axis] + (validEnd - owned0),
                b.suffix[axis].begin() + validBegin);
      addPieces(0, validBegin);
      addPieces(validEnd, m);
    }
    else
      addPieces(0, m);
  }
  // min and max are exact, so any order of the unions gives the same boxes.
  forEachChunk(parallel, pieces.size(), [&](size_t c) {
    const GatherPiece& piece     = pieces[c];
    const uint32_t     begin     = planBlockStart(piece.begin, first);
    const uint32_t     end       = std::min(n, planBlockStart(piece.end, first));
    const uint32_t     firstSize = piece.begin == 0 ? std::min(first, n) : kPlanBlock;
    Aabb*              out       = b.suffix[piece.axis].data() + piece.begin;
    unionsOfItemBlocks(in.boxes, in.lists[piece.axis] + begin, end - begin, firstSize, kPlanBlock, out);
    for(uint32_t k = std::max(piece.begin, owned0); k < piece.end; ++k)
      in.storedBlocks[piece.axis][k - owned0] = b.suffix[piece.axis][k];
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

// Makes the boundary at block k along `axis` the seed when it is admissible
// and cheaper, or as cheap and earlier in axis then position order: whatever
// order the boundaries come in, the seed is the first cheapest. (A cost that
// is not below the float maximum never makes a seed.)
void considerBoundary(const SweepPlanInput& in, const BlockBoxes& b, uint32_t axis, uint32_t k, Split& seed)
{
  const uint32_t i = planBlockStart(k, in.firstBlockSize);
  if(in.underfill[i] == kNotAdmissible)
    return;
  const float cost    = boundaryCost(in, axis, i, b.prefix[axis][k], b.suffix[axis][k]);
  const bool  earlier = axis < seed.axis || (axis == seed.axis && i < seed.position);
  if(cost < seed.cost || (cost == seed.cost && seed.valid() && earlier))
    seed = Split{cost, axis, i, b.prefix[axis][k], b.suffix[axis][k]};
}

// Per block, the smallest underfill of its admissible positions (the table is
// shared by the three axes), or kNoneAdmissible. Read as unsigned,
// kNotAdmissible is the largest value, so a plain minimum skips it.
constexpr uint32_t kNoneAdmissible = uint32_t(kNotAdmissible);

uint32_t blockMinUnderfill(const SweepPlanInput& in, uint32_t k)
{
  const uint32_t end = std::min(in.nodeCount, planBlockStart(k + 1, in.firstBlockSize));
  uint32_t       low = kNoneAdmissible;
  for(uint32_t i = std::max(planBlockStart(k, in.firstBlockSize), 1u); i < end; ++i)
    low = std::min(low, uint32_t(in.underfill[i]));
  return low;
}

// Per block, blockMinUnderfill() when first asked for: a block that its
// bound without the underfill term already prunes on every axis never reads
// its positions' underfill.
class BlockMinUnderfill
{
public:
  BlockMinUnderfill(const SweepPlanInput& in, uint32_t blockCount) : m_in(in), m_values(blockCount, kUnknown) {}

  uint32_t operator()(uint32_t k)
  {
    if(m_values[k] == kUnknown)
      m_values[k] = blockMinUnderfill(m_in, k);
    return m_values[k];
  }

private:
  static constexpr uint32_t kUnknown = kNoneAdmissible - 1;  // above every underfill
  const SweepPlanInput&     m_in;
  std::vector<uint32_t>     m_values;
};

// The smallest of values[0, count), +infinity when there are none; four
// at a time where SSE is there. (A NaN cost never wins, so whether the
// minimum skips it or not, it bounds every position that can.)
float smallestOf(const float* values, uint32_t count)
{
  float    smallest = std::numeric_limits<float>::infinity();
  uint32_t i        = 0;
#if defined(__SSE2__)
  if(count >= 4)
  {
    __m128 lanes = _mm_loadu_ps(values);
    for(i = 4; i + 4 <= count; i += 4)
      lanes = _mm_min_ps(lanes, _mm_loadu_ps(values + i));
    alignas(16) float four[4];
    _mm_store_ps(four, lanes);
    smallest = std::min({four[0], four[1], four[2], four[3]});
  }
#endif
  for(; i < count; ++i)
    smallest = std::min(smallest, values[i]);
  return smallest;
}

// Per block of one axis, the smallest extra cost of its positions (block 0
// starts at position 1: position 0 is no split), in one pass over the node.
std::vector<float> blockMinExtraCosts(const SweepPlanInput& in, uint32_t axis, uint32_t blockCount)
{
  std::vector<float> smallest(blockCount);
  for(uint32_t k = 0; k < blockCount; ++k)
  {
    const uint32_t a   = std::max(planBlockStart(k, in.firstBlockSize), 1u),
                   end = std::min(in.nodeCount, planBlockStart(k + 1, in.firstBlockSize));
    smallest[k]        = end > a ? smallestOf(in.extra[axis] + a, end - a) : std::numeric_limits<float>::infinity();
  }
  return smallest;
}

// A lower bound of the cost of every admissible position of blocks [k, kEnd)
// (with minUnderfill their smallest underfill and minExtra their smallest
// extra cost; the blocks are read as one block below).
// For i in [a, b) the left box contains the boxes [0, a) and the right box
// those [b - 1, n) and so [b, n); float rounding is monotone, so with
// non-negative cost weights each term is at least its value for those boxes
// and counts, added in the cost's order, and the extra costs at least their
// minimum over the block.
//
// The overlap term is at least that of the overlap of those two boxes, which
// holds in the overlap of the children at every position of the block:
//
//     0        a             b         n
//     |[0, a)  |  block k    |[b, n)   |      L(i) contains [0, a)
//     |<------ L(i) ------>| |          |      R(i) contains [b, n)
//                          |<-- R(i) ->|      L(i) and R(i) overlap in at least
//                                             [0, a) and [b, n)'s overlap
//
// The sweep measures an overlap extent as (lo + d) - lo, which can round
// below d by a few ulps of the coordinates, so the bound's extents take off
// 8 ulps of the node's largest coordinate, as the sweep's own block bound
// does (split_sweep.cpp). At high overlap costs this prunes the middle of
// a node whose best cut peels a small piece off one end, where a bound
// without it let every block through.
float blockLowerBound(const SweepPlanInput& in, const BlockBoxes& b, uint32_t axis, uint32_t k, uint32_t kEnd,
                      uint32_t minUnderfill, float minExtra)
{
  const uint32_t n = in.nodeCount, a = planBlockStart(k, in.firstBlockSize);
  const uint32_t end   = std::min(n, planBlockStart(kEnd, in.firstBlockSize));
  const float    left  = a == 0 ? 0.0f : halfArea(b.prefix[axis][k]) * float(a);
  const float    right = end == n ? 0.0f : halfArea(b.suffix[axis][kEnd]) * float(n - (end - 1));
  float          bound = left + right;
  bound += in.nodeHalfArea * float(minUnderfill) * in.costUnderfill;
  if(in.costOverlap > 0.0f && a > 0 && end < n)
  {
    const Aabb& before = b.prefix[axis][k];
    const Aabb& after  = b.suffix[axis][kEnd];
    const float slack  = 8.0f * std::numeric_limits<float>::epsilon() * in.maxAbsCoordinate;
    float       extent[3];
    for(int j = 0; j < 3; ++j)
    {
      const float lo    = std::max(before.lo[j], after.lo[j]);
      const float hiMin = std::min(before.hi[j], after.hi[j]);
      extent[j]         = std::max((hiMin - lo) - slack, 0.0f);
    }
    const float overlapHalfArea = extent[0] * (extent[1] + extent[2]) + extent[1] * extent[2];
    bound += overlapHalfArea * float(n) * in.costOverlap;
  }
  if(in.extra[axis])
    bound += minExtra;
  return bound;
}

}  // namespace

SweepPlan planSweep(bool parallel, const SweepPlanInput& in)
{
  const BlockBoxes b                = blockBoxes(parallel, in);
  const uint32_t   n                = in.nodeCount;
  const uint32_t   m                = b.blockCount;
  const bool       nonNegativeCosts = in.costUnderfill >= 0.0f && in.costOverlap >= 0.0f;

  // Groups of kGroupBlocks blocks are bounded first, against a seed from the
  // group boundaries and the boundaries of the first and last group (where a
  // peel cuts). A group whose bound exceeds it holds no block whose bound
  // does not (each block bound is at least its group's, term by term), and
  // no boundary as cheap as the seed; so the seed of the boundaries left is
  // the seed of all of them, and the runs are those of bounding every block.
  SweepPlan  plan;
  const auto inFirstSeed = [&](uint32_t k) {
    return k % kGroupBlocks == 0 || k < kGroupBlocks || k + kGroupBlocks >= m;
  };
  for(uint32_t axis = 0; axis < 3; ++axis)
    for(uint32_t k = 1; k < m; ++k)
      if(inFirstSeed(k))
        considerBoundary(in, b, axis, k, plan.seed);
  const uint32_t       groupCount  = (m + kGroupBlocks - 1) / kGroupBlocks;
  const Split          firstSeed   = plan.seed;
  const bool           pruneGroups = firstSeed.valid() && nonNegativeCosts && groupCount > 1;
  std::vector<uint8_t> groupPruned[3];
  std::vector<float>   minExtra[3];  // per block, with extra costs
  for(uint32_t axis = 0; axis < 3; ++axis)
  {
    if(in.extra[axis])
      minExtra[axis] = blockMinExtraCosts(in, axis, m);
    groupPruned[axis].assign(groupCount, 0);
    for(uint32_t g = 0; pruneGroups && g < groupCount; ++g)
    {
      const uint32_t kBegin = g * kGroupBlocks, kEnd = std::min(m, kBegin + kGroupBlocks);
      const float    groupMinExtra =
          in.extra[axis] ? *std::min_element(minExtra[axis].begin() + kBegin, minExtra[axis].begin() + kEnd) : 0.0f;
      groupPruned[axis][g] = blockLowerBound(in, b, axis, kBegin, kEnd, 0, groupMinExtra) > firstSeed.cost;
    }
    for(uint32_t k = 1; k < m; ++k)
      if(!inFirstSeed(k) && !groupPruned[axis][k / kGroupBlocks])
        considerBoundary(in, b, axis, k, plan.seed);
  }

  const bool        prune = plan.seed.valid() && nonNegativeCosts;
  BlockMinUnderfill minUnderfill(in, m);
  for(uint32_t axis = 0; axis < 3; ++axis)
  {
    uint32_t runBegin = kInvalid;  // first block of the open run
    auto     closeRun = [&](uint32_t endBlock) {
      if(runBegin == kInvalid)
        return;
      plan.runs.push_back(SweepRun{axis, planBlockStart(runBegin, in.firstBlockSize),
                                   std::min(n, planBlockStart(endBlock, in.firstBlockSize)), b.prefix[axis][runBegin],
                                   b.suffix[axis][endBlock]});
      runBegin = kInvalid;
    };
    for(uint32_t k = 0; k < b.blockCount; ++k)
    {
      // A block without admissible positions has nothing to sweep. With
      // non-negative weights the bound only grows with the underfill term,
      // so a block that the bound without it prunes is pruned with it.
      const bool  inPrunedGroup = groupPruned[axis][k / kGroupBlocks] != 0;
      const float blockMinExtra = prune && !inPrunedGroup && in.extra[axis] ? minExtra[axis][k] : 0.0f;
      const bool  needed =
          !inPrunedGroup && !(prune && blockLowerBound(in, b, axis, k, k + 1, 0, blockMinExtra) > plan.seed.cost) &&
          minUnderfill(k) != kNoneAdmissible &&
          !(prune && blockLowerBound(in, b, axis, k, k + 1, minUnderfill(k), blockMinExtra) > plan.seed.cost);
      if(!needed)
        closeRun(k);
      else
      {
        if(runBegin != kInvalid &&
           planBlockStart(k, in.firstBlockSize) - planBlockStart(runBegin, in.firstBlockSize) >= kSweepChunk)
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
