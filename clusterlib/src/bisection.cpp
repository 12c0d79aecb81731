// Recursive bisection: the tree walk, the choice of a split and its
// application. See bisection.hpp for the contract and doc/algorithm.md for the
// algorithm.
//
// Data, for n items:
//   lists[3]   item indices sorted along x, y, z; lists[0] is the caller's output
//              items array. Every tree node is the same contiguous range
//              [begin, begin + count) in all three lists.
//   sides[n]   per item: 1 while it is on the smaller side of a split being
//              applied, else 0.
//   temp[n]    stable-partition scratch, indexed like the lists, so nodes being
//              split at the same time never share any of it.
//   underfill[n] per position of the node being split: kNotAdmissible, or the
//              items missing to fill both sides (shared by the three axes).
//   connection costs (connection_costs.hpp), with connections: per-item
//              position records and per-position costs, indexed like the lists.
// Nodes of at least kPlanMinItems items are planned first (sweep_plan.cpp):
// block boundaries give a seed cost and blocks that cannot beat it are not
// swept. The split sweep (split_sweep.cpp) works in runs of at most
// kSweepChunk positions with per-thread scratch of that size, so its scratch
// stays in cache and does not grow with n.
#include "bisection.hpp"

#include "connection_costs.hpp"
#include "cost_model.hpp"
#include "debug_assert.hpp"
#include "node.hpp"
#include "parallel.hpp"
#include "presort.hpp"
#include "split_sweep.hpp"
#include "stable_partition.hpp"
#include "sweep_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace nvcluster {
namespace {

// Nodes at least this large are split in a task of their own.
constexpr uint32_t kTaskMinItems = 4096;

std::optional<VertexUnderfillConfig> vertexUnderfillOf(const BisectionConfig& config, const Connections& connections)
{
  if(!config.hasVertexLimit() || config.costUnderfillVertices == 0.0f || connections.vertexBits.empty())
    return std::nullopt;
  return VertexUnderfillConfig{config.maxClusterSize, config.maxClusterVertices, config.costUnderfill,
                               config.costUnderfillVertices};
}

class Bisection
{
public:
  Bisection(bool parallel, const BisectionConfig& config, const BisectionInput& input, std::span<uint32_t> items)
      : m_parallel(parallel), m_config(config), m_boxes(input.boxes), m_centroids(input.centroids),
        m_listY(items.size()), m_listZ(items.size()), m_sides(items.size()),
        m_connectionCosts(parallel, input.connections, input.centroids, config.itemVertexCount,
                          vertexUnderfillOf(config, input.connections))
  {
    m_lists = {items.data(), m_listY.data(), m_listZ.data()};
  }

  nvcluster_Result build(std::span<const nvcluster_Range> segments, Clustering& clustering);

private:
  Aabb             segmentBox(const nvcluster_Range& segment);
  void             collectRoots(Node node, std::vector<Node>& roots);
  nvcluster_Result gatherClusters(std::span<const nvcluster_Range> segments, std::span<const uint32_t> rootsPerSegment,
                                  Clustering& clustering);
  void             processNode(Node node);
  Split            findBestSplit(const Node& node);
  Split            sweep(const Node& node, bool relaxed);
  std::vector<SweepRun>     sweepRuns(const Node& node, bool parallel, float costUnderfill, float maxAbsCoordinate,
                                      Split& seed);
  Aabb                      unionOfBoxes(const uint32_t* list, uint32_t begin, uint32_t end) const;
  std::array<MovedRange, 3> applySplit(const Node& node, uint32_t axis, uint32_t position, bool swept);
  void                      markSides(const uint32_t* list, uint32_t begin, uint32_t end, uint8_t mark);
  void                      emit(const Node& node) { m_emitted.local().push_back(node); }
  bool                      isComplete(const Node& node, uint32_t axis);
  // Complete whatever its items: at most maxClusterSize of them, and too few
  // to pass a vertex limit.
  bool isCompleteBySize(uint32_t count) const
  {
    return count <= m_config.maxClusterSize &&
           (!m_config.hasVertexLimit() ||
            uint64_t(count) * m_config.itemVertexCount <= uint64_t(m_config.maxClusterVertices));
  }
  bool isParallel(const Node& node) const { return m_parallel && node.count >= kParallelMinItems; }

  bool                             m_parallel;
  BisectionConfig                  m_config;
  std::span<const nvcluster_AABB>  m_boxes;
  std::span<const nvcluster_Vec3f> m_centroids;
  std::vector<uint32_t>            m_listY;
  std::vector<uint32_t>            m_listZ;
  SortedLists                      m_lists{};
  std::vector<uint8_t>             m_sides;
  std::vector<uint32_t>            m_temp;
  std::vector<int32_t>             m_underfill;  // per position, indexed like the lists (see kNotAdmissible)
  ConnectionCosts                  m_connectionCosts;
  // Per axis, the union of the boxes of every block of kPlanBlock positions
  // (sweep_plan.hpp), written by the plan of the node the block starts in.
  std::array<std::vector<Aabb>, 3> m_blockUnions;
  ThreadLocal<SweepScratch>        m_sweepScratch;
  ThreadLocal<std::vector<Node>>   m_emitted;
};

// The union of a segment's boxes, in parallel chunks for large segments (min
// and max are exact, so any chunking gives the same box).
Aabb Bisection::segmentBox(const nvcluster_Range& segment)
{
  const uint32_t    count     = segment.count;
  const bool        parallel  = m_parallel && count >= kParallelMinItems;
  const uint32_t    chunkSize = parallel ? kPartitionChunk : std::max(count, 1u);
  std::vector<Aabb> chunkBoxes(chunkCountOf(count, chunkSize), kEmptyAabb);
  forEachRange(parallel, count, chunkSize, [&](ChunkRange chunk) {
    chunkBoxes[chunk.index] = unionOfBoxes(m_lists[0] + segment.offset, uint32_t(chunk.begin), uint32_t(chunk.end));
  });
  Aabb box = kEmptyAabb;
  for(const Aabb& b : chunkBoxes)
    box = unite(box, b);
  return box;
}

// Pre-splitting: halve nodes of at least P* = max(preSplitThreshold,
// 2 * maxClusterSize) items along the longest side of their centroid bounds.
// The reference cuts at the median, which can leave every half uncuttable into
// [min, max] clusters and so one undersized cluster per half; clusterlib cuts at
// the position nearest the median that keeps both halves cuttable (or, when the
// node itself is not, the left half), so the whole segment still makes at most
// one undersized cluster and the GetRequirements bound holds.
void Bisection::collectRoots(Node node, std::vector<Node>& roots)
{
  const uint64_t threshold = std::max<uint64_t>(m_config.preSplitThreshold, 2ull * uint64_t(m_config.maxClusterSize));
  if(m_config.preSplitThreshold == 0 || node.count < threshold)
  {
    roots.push_back(node);
    return;
  }
  float extent[3];
  for(uint32_t axis = 0; axis < 3; ++axis)
  {
    const uint32_t* list  = m_lists[axis] + node.begin;
    const auto      coord = [&](uint32_t item) {
      const nvcluster_Vec3f& c = m_centroids[item];
      return axis == 0 ? c.x : (axis == 1 ? c.y : c.z);
    };
    extent[axis] = coord(list[node.count - 1]) - coord(list[0]);
  }
  const uint32_t axis = (extent[0] > extent[1] && extent[0] > extent[2]) ? 0 : (extent[1] > extent[2] ? 1 : 2);

  const uint32_t minSize = m_config.minClusterSize, maxSize = m_config.maxClusterSize;
  const bool     relaxed  = !canCutIntoClusters(node.count, minSize, maxSize);
  const uint32_t middle   = node.count / 2;
  uint32_t       position = kInvalid;
  for(uint32_t d = 0; position == kInvalid && d <= middle; ++d)
  {
    for(const uint32_t candidate : {middle - d, middle + d})
      if(candidate >= 1 && candidate < node.count &&
         isAdmissibleSplit(candidate, node.count, minSize, maxSize, relaxed))
      {
        position = candidate;
        break;
      }
  }
  // node.count >= 2 * maxSize, so the candidates reach every position up to
  // maxSize: a node that can be cut into [min, max] pieces keeps both halves
  // cuttable at the end of its first piece, and for one that cannot, the
  // relaxed rule admits i = minSize.
  NVCLUSTER_ASSERT(position != kInvalid);
  applySplit(node, axis, position, false);
  const uint32_t* list = m_lists[axis] + node.begin;
  collectRoots(Node{node.begin, position, node.segment, unionOfBoxes(list, 0, position)}, roots);
  collectRoots(
      Node{node.begin + position, node.count - position, node.segment, unionOfBoxes(list, position, node.count)},
      roots);
}

nvcluster_Result Bisection::build(std::span<const nvcluster_Range> segments, Clustering& clustering)
{
  presortSegments(m_parallel, m_lists, m_centroids, segments);
  // The presort's scratch (12 bytes per item) is the peak of the working set:
  // what only the bisection needs (16 bytes per item with the block unions)
  // is allocated once it is freed.
  m_temp.resize(m_sides.size());
  m_underfill.resize(m_sides.size());
  for(std::vector<Aabb>& blocks : m_blockUnions)
    blocks.resize((m_sides.size() + kPlanBlock - 1) / kPlanBlock);

  std::vector<Node>     roots;
  std::vector<uint32_t> rootsPerSegment(segments.size(), 0);
  for(uint32_t s = 0; s < segments.size(); ++s)
  {
    const size_t before = roots.size();
    collectRoots(Node{segments[s].offset, segments[s].count, s, segmentBox(segments[s])}, roots);
    rootsPerSegment[s] = uint32_t(roots.size() - before);
  }

  {
    TaskGroup tasks(m_parallel);
    for(const Node& root : roots)
      tasks.run([this, root] { processNode(root); });
    tasks.wait();
  }
  return gatherClusters(segments, rootsPerSegment, clustering);
}

// The emitted clusters in tree order, grouped by segment.
nvcluster_Result Bisection::gatherClusters(std::span<const nvcluster_Range> segments,
                                           std::span<const uint32_t> rootsPerSegment, Clustering& clustering)
{
  // Clusters tile each segment, so ascending offset is tree order.
  std::vector<Node> clusters;
  m_emitted.forEach(
      [&](const std::vector<Node>& local) { clusters.insert(clusters.end(), local.begin(), local.end()); });
  std::sort(clusters.begin(), clusters.end(), [](const Node& a, const Node& b) {
    return a.segment != b.segment ? a.segment < b.segment : a.begin < b.begin;
  });

  // At most one undersized cluster per root (segment or pre-split leaf).
  std::vector<uint32_t> undersized(segments.size(), 0);
  for(const Node& c : clusters)
    if(!m_config.hasVertexLimit() && c.count < m_config.minClusterSize &&
       ++undersized[c.segment] > rootsPerSegment[c.segment])
      return NVCLUSTER_ERROR_INTERNAL_MULTIPLE_UNDERFLOW;

  clustering.clusterItemRanges.resize(clusters.size());
  clustering.segmentClusterRanges.assign(segments.size(), nvcluster_Range{0, 0});
  for(size_t k = 0; k < clusters.size(); ++k)
  {
    clustering.clusterItemRanges[k] = nvcluster_Range{clusters[k].begin, clusters[k].count};
    nvcluster_Range& segmentRange   = clustering.segmentClusterRanges[clusters[k].segment];
    if(segmentRange.count++ == 0)
      segmentRange.offset = uint32_t(k);
  }
  // Segments without clusters point at the position their clusters would have.
  uint32_t next = 0;
  for(nvcluster_Range& r : clustering.segmentClusterRanges)
  {
    if(r.count == 0)
      r.offset = next;
    next = r.offset + r.count;
  }
  return NVCLUSTER_SUCCESS;
}

// Splits until every piece has at most maxClusterSize items. The larger child
// is processed in this loop and the smaller one recursively (or as a task), so
// the stack depth stays O(log n) even when a cost model peels off tiny nodes.
void Bisection::processNode(Node node)
{
  TaskGroup tasks(m_parallel);
  if(node.count == 0)
    return;
  bool complete = isComplete(node, 0);
  while(!complete)
  {
    const Split                     split = findBestSplit(node);
    const std::array<MovedRange, 3> moved = applySplit(node, split.axis, split.position, true);
    const uint32_t                  end   = node.begin + node.count;
    Node                            left{node.begin, split.position, node.segment, split.left};
    Node right{node.begin + split.position, node.count - split.position, node.segment, split.right};
    // Children of a planned node inherit its block unions where their lists
    // kept the parent's order.
    if(node.count >= kPlanMinItems)
    {
      for(uint32_t axis = 0; axis < 3; ++axis)
      {
        left.keptBegin[axis]  = node.begin;
        left.keptEnd[axis]    = node.begin + moved[axis].begin;
        right.keptBegin[axis] = node.begin + moved[axis].end;
        right.keptEnd[axis]   = end;
      }
      left.parentEnd = right.parentEnd = end;
    }
    left.inheritsConnectionDeltas  = m_connectionCosts.keepsItemDeltas() && !isCompleteBySize(left.count);
    right.inheritsConnectionDeltas = m_connectionCosts.keepsItemDeltas() && !isCompleteBySize(right.count);
    const bool leftIsSmaller       = left.count < right.count;
    Node&      smaller             = leftIsSmaller ? left : right;
    node                           = leftIsSmaller ? right : left;
    if(isComplete(smaller, split.axis))
      emit(smaller);
    else if(m_parallel && smaller.count >= kTaskMinItems)
      tasks.run([this, smaller] { processNode(smaller); });
    else
      processNode(smaller);
    complete = isComplete(node, split.axis);
  }
  emit(node);
  tasks.wait();
}

// A node is a cluster when it has at most maxClusterSize items and, under a
// vertex limit, at most maxClusterVertices unique vertices, counted along
// `axis` (the axis it was cut on, so the count follows the order the node's
// items will have in the output).
bool Bisection::isComplete(const Node& node, uint32_t axis)
{
  if(node.count > m_config.maxClusterSize)
    return false;
  if(isCompleteBySize(node.count))
    return true;
  return m_connectionCosts.countUniqueVertices(node, m_lists, axis, m_config.maxClusterVertices) <=
         m_config.maxClusterVertices;
}

Split Bisection::findBestSplit(const Node& node)
{
  // A node that cannot be cut into [min, max] clusters has no split with both
  // sides cuttable (their sum would be cuttable), so it goes straight to the
  // relaxed rule: one side cuttable. That is where the one undersized cluster
  // of a segment comes from.
  const bool relaxed =
      !m_config.hasVertexLimit() && !canCutIntoClusters(node.count, m_config.minClusterSize, m_config.maxClusterSize);
  Split best = sweep(node, relaxed);
  if(!best.valid() && !relaxed)
    best = sweep(node, true);
  if(!best.valid())
  {
    // Only reachable when every cost is NaN or infinite (boxes near FLT_MAX):
    // cut at the first multiple of minClusterSize past the middle, which is
    // admissible under the relaxed rule.
    const uint32_t  minSize = m_config.minClusterSize;
    const uint32_t  p       = std::min(std::max(minSize, (node.count / 2) / minSize * minSize), node.count - 1);
    const uint32_t* list    = m_lists[0] + node.begin;
    best                    = Split{0.0f, 0, p, unionOfBoxes(list, 0, p), unionOfBoxes(list, p, node.count)};
  }
  // Both children are non-empty.
  NVCLUSTER_ASSERT(best.axis < 3 && best.position >= 1 && best.position < node.count);
  return best;
}

Aabb Bisection::unionOfBoxes(const uint32_t* list, uint32_t begin, uint32_t end) const
{
  return unionOfItemBoxes(m_boxes.data(), list + begin, end - begin);
}

// The runs of a node's sweep: every position of every axis for a small node;
// for a larger one, the positions its plan (sweep_plan.hpp) could not rule out,
// and the plan's seed, the cheapest block boundary.
std::vector<SweepRun> Bisection::sweepRuns(const Node& node, bool parallel, float costUnderfill, float maxAbsCoordinate,
                                           Split& seed)
{
  const uint32_t n = node.count;
  NVCLUSTER_ASSERT(n >= 2);  // complete nodes are never split
  if(n < kPlanMinItems)
  {
    seed = Split{};
    std::vector<SweepRun> runs;
    for(uint32_t axis = 0; axis < 3; ++axis)
      runs.push_back(SweepRun{axis, 0, n, kEmptyAabb, kEmptyAabb});
    return runs;
  }
  // Blocks are aligned in the whole list; the first one stored is the first
  // that starts inside the node. A stored block is the node's when it lies in
  // the part of the list the node kept from its parent and ends where the
  // parent's block ended: at a block boundary, or at the node's end when that
  // is the parent's (the last block of a node that ends inside one, at a cut,
  // is not).
  const uint32_t          firstBlockSize = kPlanBlock - node.begin % kPlanBlock;
  const uint32_t          blockCount     = planBlockCount(n, firstBlockSize);
  const uint32_t          end            = node.begin + n;
  const uint32_t          firstStored    = (node.begin + kPlanBlock - 1) / kPlanBlock;
  const auto              blockBegin     = [&](uint32_t k) { return node.begin + planBlockStart(k, firstBlockSize); };
  const auto              blockEnd       = [&](uint32_t k) { return std::min(end, blockBegin(k + 1)); };
  std::array<Aabb*, 3>    stored{};
  std::array<uint32_t, 3> validBegin{}, validEnd{};
  for(uint32_t axis = 0; axis < 3; ++axis)
  {
    stored[axis] = m_blockUnions[axis].data() + firstStored;
    uint32_t k   = 0;
    while(k < blockCount && blockBegin(k) < node.keptBegin[axis])
      ++k;
    validBegin[axis] = k;
    while(k < blockCount && blockEnd(k) <= node.keptEnd[axis] &&
          (blockEnd(k) % kPlanBlock == 0 || end == node.parentEnd))
      ++k;
    validEnd[axis] = k;
  }
  const bool extraCosts = m_connectionCosts.addsCosts();
  // Designated: the adjacent float and count pairs cannot swap silently.
  const SweepPlanInput input{.boxes     = m_boxes.data(),
                             .lists     = {m_lists[0] + node.begin, m_lists[1] + node.begin, m_lists[2] + node.begin},
                             .nodeCount = n,
                             .firstBlockSize   = firstBlockSize,
                             .storedBlocks     = stored,
                             .validBegin       = validBegin,
                             .validEnd         = validEnd,
                             .nodeHalfArea     = halfArea(node.box),
                             .maxAbsCoordinate = maxAbsCoordinate,
                             .underfill        = m_underfill.data() + node.begin,
                             .costUnderfill    = costUnderfill,
                             .costOverlap      = m_config.costOverlap,
                             .extra            = {extraCosts ? m_connectionCosts.costs(0, node) : nullptr,
                                       extraCosts ? m_connectionCosts.costs(1, node) : nullptr,
                                       extraCosts ? m_connectionCosts.costs(2, node) : nullptr}};
  SweepPlan            plan = planSweep(parallel, input);
  seed                      = plan.seed;
  return std::move(plan.runs);
}

// Runs look for costs up to and including the best known: an equal cost
// earlier in axis then position order must still win.
float sweepBound(const Split& best)
{
  return best.valid() ? std::nextafter(best.cost, std::numeric_limits<float>::infinity())
                      : std::numeric_limits<float>::max();
}

Split Bisection::sweep(const Node& node, bool relaxed)
{
  const uint32_t n        = node.count;
  const bool     parallel = isParallel(node);

  // Under a vertex limit minClusterSize is ignored: every split is admissible.
  const uint32_t minSize = m_config.hasVertexLimit() ? 1 : m_config.minClusterSize;
  fillUnderfillTable({m_underfill.data() + node.begin, n}, minSize, m_config.maxClusterSize, relaxed);
  const bool extraCosts = m_connectionCosts.addsCosts();
  if(extraCosts)
    m_connectionCosts.compute(parallel, node, m_lists, node.inheritsConnectionDeltas);
  const float costUnderfill    = m_connectionCosts.replacesItemUnderfill() ? 0.0f : m_config.costUnderfill;
  const float nodeHalfArea     = halfArea(node.box);
  float       maxAbsCoordinate = 0.0f;
  for(int a = 0; a < 3; ++a)
    maxAbsCoordinate = std::max({maxAbsCoordinate, std::fabs(node.box.lo[a]), std::fabs(node.box.hi[a])});
  Split                 seed;
  std::vector<SweepRun> runs = sweepRuns(node, parallel, costUnderfill, maxAbsCoordinate, seed);

  auto sweepOne = [&](const SweepRun& run, float bound) {
    const SweepInput  input{.boxes            = m_boxes.data(),
                            .items            = m_lists[run.axis] + node.begin + run.begin,
                            .size             = run.end - run.begin,
                            .chunkBegin       = run.begin,
                            .nodeCount        = n,
                            .leftBefore       = run.leftBefore,
                            .rightAfter       = run.rightAfter,
                            .nodeHalfArea     = nodeHalfArea,
                            .maxAbsCoordinate = maxAbsCoordinate,
                            .underfill        = m_underfill.data() + node.begin + run.begin,
                            .costUnderfill    = costUnderfill,
                            .costOverlap      = m_config.costOverlap,
                            .extra = extraCosts ? m_connectionCosts.costs(run.axis, node) + run.begin : nullptr,
                            .bound = bound};
    const SweepResult r = sweepChunk(input, m_sweepScratch.local());
    return r.position == kInvalid ? Split{} : Split{r.cost, run.axis, r.position, r.left, r.right};
  };
  std::vector<Split> best(runs.size());
  if(parallel)
    forEachChunk(true, runs.size(), [&](size_t c) { best[c] = sweepOne(runs[c], sweepBound(seed)); });
  else
  {
    // In order, each run bounded by the best found before it.
    Split sofar = seed;
    for(size_t c = 0; c < runs.size(); ++c)
    {
      best[c] = sweepOne(runs[c], sweepBound(sofar));
      if(isBetter(best[c], sofar))
        sofar = best[c];
    }
  }
  Split result = seed;
  for(const Split& s : best)
    if(isBetter(s, result))
      result = s;
  return result;
}

// sides[list[k]] = mark for k in [begin, end); the prefetching part is a
// loop of its own, without a bound check per item.
void Bisection::markSides(const uint32_t* list, uint32_t begin, uint32_t end, uint8_t mark)
{
  uint8_t* sides = m_sides.data();
  uint32_t k     = begin;
  for(; k + 64 < end; ++k)
  {
    __builtin_prefetch(&sides[list[k + 64]], 1);
    sides[list[k]] = mark;
  }
  for(; k < end; ++k)
    sides[list[k]] = mark;
}

// Cuts the node's list along `axis` before `position` and partitions the
// other two; returns, per axis, the positions that moved (relative to the
// node; none along `axis`). A swept node (its connection costs computed)
// also hands its children their connection deltas.
//
// Every item's side is 0 but while its node is split: the split marks its
// smaller side 1 and clears it again, so a peel marks what it peels, not the
// whole node.
std::array<MovedRange, 3> Bisection::applySplit(const Node& node, uint32_t axis, uint32_t position, bool swept)
{
  const uint32_t* list      = m_lists[axis] + node.begin;
  const bool      parallel  = isParallel(node);
  const bool      marksLeft = position <= node.count - position;
  const uint32_t  markBegin = marksLeft ? 0 : position, markEnd = marksLeft ? position : node.count;
  const uint8_t   leftMark = marksLeft ? 1 : 0;
  const auto      mark     = [&](uint8_t value) {
    forEachRange(parallel, markEnd - markBegin, kPartitionChunk, [&](ChunkRange chunk) {
      markSides(list, markBegin + uint32_t(chunk.begin), markBegin + uint32_t(chunk.end), value);
    });
  };
  mark(1);
  if(swept && m_connectionCosts.keepsItemDeltas())
  {
    // Only for the children that will be split: a cluster needs no deltas.
    const uint32_t begin = isCompleteBySize(position) ? position : 0;
    const uint32_t end   = isCompleteBySize(node.count - position) ? position : node.count;
    m_connectionCosts.removeCrossingDeltas(parallel, node, m_lists, axis, position, m_sides.data(), begin, end);
  }
  std::array<MovedRange, 3> moved{};
  for(uint32_t other = 0; other < 3; ++other)
  {
    if(other == axis)
    {
      moved[other] = MovedRange{position, position};
      continue;
    }
    uint32_t* const                 items = m_lists[other] + node.begin;
    const MovedRange                range = movedRange({items, node.count}, m_sides.data(), leftMark);
    [[maybe_unused]] const uint32_t left =
        stablePartition(parallel, {items + range.begin, range.end - range.begin}, m_sides.data(), leftMark,
                        {m_temp.data() + node.begin + range.begin, range.end - range.begin});
    // The node's items are the same in every list: each has `position` left.
    NVCLUSTER_ASSERT(range.begin + left == position);
    moved[other] = range;
  }
  mark(0);
  return moved;
}

}  // namespace

nvcluster_Result buildClusters(bool parallel, const BisectionConfig& config, const BisectionInput& input,
                               std::span<const nvcluster_Range> segments, std::span<uint32_t> items,
                               Clustering& clustering)
{
  if(items.empty())
  {
    // Nothing to cluster; every segment is empty.
    clustering.clusterItemRanges.clear();
    clustering.segmentClusterRanges.assign(segments.size(), nvcluster_Range{0, 0});
    return NVCLUSTER_SUCCESS;
  }
  Bisection bisection(parallel, config, input, items);
  return bisection.build(segments, clustering);
}

}  // namespace nvcluster
