// Recursive bisection. See bisection.hpp and cost_model.hpp for the model, and
// ../../shared/spec/clusterlib-algorithm.md (sections 2.1 to 2.9) for what the
// reference computes.
//
// Data, for n items:
//   lists[3]   item indices sorted along x, y, z; lists[0] is the caller's output
//              items array. Every tree node is the same contiguous range
//              [begin, begin + count) in all three lists.
//   sides[n]   per item: 1 if it goes to the left child of the node being split.
//   temp[n]    stable-partition scratch, indexed like the lists, so nodes being
//              split at the same time never share any of it.
//   underfill[n] per position of the node being split: kNotAdmissible, or the
//              items missing to fill both sides (shared by the three axes).
//   positions, with connectivity: per item, its position in each list and
//              the number of the node that wrote them, written for a node's
//              items before its connections are read; an entry with another
//              number belongs to an item outside the node. One 16-byte record
//              per item, so a neighbour costs one cache line.
//   extra[3]   with weights or vertex underfill: the per-position costs they
//              add, per axis, indexed like the lists.
// The split sweep (split_sweep.cpp) works in chunks of kSweepChunk positions
// with per-thread scratch of that size, so its scratch stays in cache and does
// not grow with n.
#include "bisection.hpp"

#include "cost_model.hpp"
#include "parallel.hpp"
#include "presort.hpp"
#include "split_sweep.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace nvcluster {
namespace {

constexpr uint32_t kSweepChunk       = 8192;   // positions per sweep chunk
constexpr uint32_t kParallelMinItems = 32768;  // nodes smaller than this run on one thread
constexpr uint32_t kPartitionChunk   = 32768;
constexpr uint32_t kInvalid          = std::numeric_limits<uint32_t>::max();

struct Node
{
  uint32_t begin   = 0;
  uint32_t count   = 0;
  uint32_t segment = 0;
  Aabb     box     = kEmptyAabb;  // union of the node's item boxes
};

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
bool isBetter(const Split& a, const Split& b)
{
  if(a.cost != b.cost)
    return a.cost < b.cost;
  if(a.axis != b.axis)
    return a.axis < b.axis;
  return a.position < b.position;
}

struct SweepChunk
{
  uint32_t axis;
  uint32_t begin;  // first position of the chunk, relative to the node
  uint32_t end;
  Aabb     leftBefore;  // union of boxes [0, begin)
  Aabb     rightAfter;  // union of boxes [end, n)
};

class Bisection
{
public:
  Bisection(bool parallel, const BisectionConfig& config, const BisectionInput& input, std::span<uint32_t> items)
      : m_parallel(parallel), m_config(config), m_boxes(input.boxes), m_centroids(input.centroids),
        m_connections(input.connections), m_listY(items.size()), m_listZ(items.size()), m_sides(items.size()),
        m_temp(items.size()), m_underfill(items.size())
  {
    m_lists[0] = items.data();
    m_lists[1] = m_listY.data();
    m_lists[2] = m_listZ.data();
    m_vertexUnderfill =
        config.hasVertexLimit() && config.costUnderfillVertices != 0.0f && !input.connections.vertexBits.empty();
    m_connectionCosts = m_vertexUnderfill || !input.connections.weights.empty();
    if(!input.connections.empty())
      m_positions.resize(4 * items.size());
    for(int a = 0; a < 3; ++a)
    {
      if(m_connectionCosts)
        m_extra[a].resize(items.size());
    }
  }

  nvcluster_Result build(std::span<const nvcluster_Range> segments, Clustering& clustering);

private:
  void     presort(std::span<const nvcluster_Range> segments);
  void     collectRoots(Node node, std::vector<Node>& roots);
  void     processNode(Node node);
  Split    findBestSplit(const Node& node);
  Split    sweep(const Node& node, bool relaxed);
  Aabb     unionOfBoxes(const uint32_t* list, uint32_t begin, uint32_t end) const;
  void     applySplit(const Node& node, uint32_t axis, uint32_t position);
  void     stablePartition(uint32_t* list, const Node& node);
  void     emit(const Node& node) { m_emitted.local().push_back(node); }
  bool     isComplete(const Node& node, uint32_t axis);
  uint32_t newStamp() { return m_nextStamp.fetch_add(1, std::memory_order_relaxed); }
  void     writePositions(const Node& node, uint32_t axis, uint32_t stamp);
  uint32_t positionInNode(const Node& node, uint32_t axis, uint32_t item, uint32_t stamp) const;
  uint32_t uniqueVertices(const Node& node, uint32_t axis, uint32_t stopAbove);
  void     computeConnectionCosts(const Node& node, uint32_t axis, uint32_t stamp);
  void     addRatioCut(const Node& node, uint32_t stamp);

  bool                             m_parallel;
  BisectionConfig                  m_config;
  std::span<const nvcluster_AABB>  m_boxes;
  std::span<const nvcluster_Vec3f> m_centroids;
  Connections                      m_connections;
  bool                             m_vertexUnderfill = false;  // vertex underfill replaces item underfill
  bool                             m_connectionCosts = false;  // weights or vertex underfill: m_extra is used
  std::vector<uint32_t>            m_listY;
  std::vector<uint32_t>            m_listZ;
  std::vector<uint8_t>             m_sides;
  std::vector<uint32_t>            m_temp;
  std::vector<int32_t>             m_underfill;  // per position, indexed like the lists (see kNotAdmissible)
  uint32_t*                        m_lists[3]{};
  // Per item {x, y, z, stamp}: its position in each list, written for a node
  // (stamped with the node's number) before the node's connections are read.
  std::vector<uint32_t> m_positions;
  std::atomic<uint32_t> m_nextStamp{1};
  std::vector<float>    m_extra[3];

  tbb::enumerable_thread_specific<SweepScratch>       m_sweepScratch;
  tbb::enumerable_thread_specific<std::vector<float>> m_cutScratch;
  tbb::enumerable_thread_specific<std::vector<Node>>  m_emitted;
};

// Sorts each segment's range of the three lists. X is sorted fully; Z is X
// re-sorted stably by z, and Y is Z re-sorted stably by y (see
// resortByCentroid()), which spares two of the three tie fixings.
void Bisection::presort(std::span<const nvcluster_Range> segments)
{
  // Items outside every segment keep their place.
  const size_t n = m_sides.size();
  forEachChunk(m_parallel, (n + kPartitionChunk - 1) / kPartitionChunk, [&](size_t c) {
    const size_t end = std::min(n, (c + 1) * kPartitionChunk);
    for(size_t k = c * kPartitionChunk; k < end; ++k)
      m_lists[0][k] = uint32_t(k);
  });
  auto sortSegment = [&](bool parallel, const nvcluster_Range& range, SortScratch& scratch) {
    std::span<uint32_t> x(m_lists[0] + range.offset, range.count), y(m_lists[1] + range.offset, range.count),
        z(m_lists[2] + range.offset, range.count);
    sortByCentroid(parallel, x, m_centroids, 0, scratch);
    std::copy(x.begin(), x.end(), z.begin());
    resortByCentroid(parallel, z, m_centroids, 2, scratch);
    std::copy(z.begin(), z.end(), y.begin());
    resortByCentroid(parallel, y, m_centroids, 1, scratch);
  };
  // Items outside every segment: the same in every list.
  std::memcpy(m_lists[1], m_lists[0], n * sizeof(uint32_t));
  std::memcpy(m_lists[2], m_lists[0], n * sizeof(uint32_t));
  // Large segments one at a time with a parallel sort inside; small ones in
  // parallel with each other.
  std::vector<uint32_t> small, large;
  for(uint32_t s = 0; s < segments.size(); ++s)
    (segments[s].count >= kParallelMinItems ? large : small).push_back(s);
  SortScratch sortScratch;  // reused by the large segments, stays at one segment's size
  for(uint32_t s : large)
    sortSegment(m_parallel, segments[s], sortScratch);
  constexpr size_t kSegmentsPerTask = 64;
  forEachChunk(m_parallel, (small.size() + kSegmentsPerTask - 1) / kSegmentsPerTask, [&](size_t c) {
    SortScratch  localScratch;
    const size_t end = std::min(small.size(), (c + 1) * kSegmentsPerTask);
    for(size_t k = c * kSegmentsPerTask; k < end; ++k)
      sortSegment(false, segments[small[k]], localScratch);
  });
}

// Pre-splitting (spec 2.5): halve nodes of at least P* = max(preSplitThreshold,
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
  if(position == kInvalid)
    position = middle;  // unreachable: minClusterSize itself is always admissible here
  applySplit(node, axis, position);
  const uint32_t* list = m_lists[axis] + node.begin;
  collectRoots(Node{node.begin, position, node.segment, unionOfBoxes(list, 0, position)}, roots);
  collectRoots(
      Node{node.begin + position, node.count - position, node.segment, unionOfBoxes(list, position, node.count)},
      roots);
}

nvcluster_Result Bisection::build(std::span<const nvcluster_Range> segments, Clustering& clustering)
{
  presort(segments);

  std::vector<Node>     roots;
  std::vector<uint32_t> rootsPerSegment(segments.size(), 0);
  for(uint32_t s = 0; s < segments.size(); ++s)
  {
    const size_t before = roots.size();
    // The segment's box, in parallel chunks for large segments (min and max
    // are exact, so any chunking gives the same box).
    const uint32_t count = segments[s].count;
    const uint32_t chunkCount =
        m_parallel && count >= kParallelMinItems ? (count + kPartitionChunk - 1) / kPartitionChunk : 1;
    std::vector<Aabb> chunkBoxes(chunkCount);
    forEachChunk(m_parallel, chunkCount, [&](size_t c) {
      const uint32_t begin = uint32_t(c) * kPartitionChunk;
      const uint32_t end   = chunkCount == 1 ? count : std::min(count, begin + kPartitionChunk);
      chunkBoxes[c]        = unionOfBoxes(m_lists[0] + segments[s].offset, begin, end);
    });
    Aabb box = kEmptyAabb;
    for(const Aabb& b : chunkBoxes)
      box = unite(box, b);
    const Node segment{segments[s].offset, count, s, box};
    collectRoots(segment, roots);
    rootsPerSegment[s] = uint32_t(roots.size() - before);
  }

  {
    TaskGroup tasks(m_parallel);
    for(const Node& root : roots)
      tasks.run([this, root] { processNode(root); });
    tasks.wait();
  }

  // Tree order: clusters tile each segment, so ascending offset is tree order.
  std::vector<Node> clusters;
  for(const auto& local : m_emitted)
    clusters.insert(clusters.end(), local.begin(), local.end());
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
    const Split split = findBestSplit(node);
    applySplit(node, split.axis, split.position);
    Node       left{node.begin, split.position, node.segment, split.left};
    Node       right{node.begin + split.position, node.count - split.position, node.segment, split.right};
    const bool leftIsSmaller = left.count < right.count;
    Node&      smaller       = leftIsSmaller ? left : right;
    node                     = leftIsSmaller ? right : left;
    if(isComplete(smaller, split.axis))
      emit(smaller);
    else if(m_parallel && smaller.count >= 4096)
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
// `axis` (the axis it was cut on; spec 2.3.6).
bool Bisection::isComplete(const Node& node, uint32_t axis)
{
  if(node.count > m_config.maxClusterSize)
    return false;
  if(!m_config.hasVertexLimit() ||
     uint64_t(node.count) * m_config.itemVertexCount <= uint64_t(m_config.maxClusterVertices))
    return true;
  return uniqueVertices(node, axis, m_config.maxClusterVertices) <= m_config.maxClusterVertices;
}

// Positions are written and read through atomic_ref: other threads write the
// records of their own nodes' items, which this node may read (and reject by
// their stamp).
void Bisection::writePositions(const Node& node, uint32_t axis, uint32_t stamp)
{
  const uint32_t* list    = m_lists[axis];
  uint32_t*       records = m_positions.data();
  for(uint32_t p = node.begin; p < node.begin + node.count; ++p)
  {
    uint32_t* record = records + 4 * size_t(list[p]);
    std::atomic_ref<uint32_t>(record[axis]).store(p, std::memory_order_relaxed);
    std::atomic_ref<uint32_t>(record[3]).store(stamp, std::memory_order_relaxed);
  }
}

// The position of `item` relative to the node along `axis`, or kInvalid when
// the item is not in the node.
uint32_t Bisection::positionInNode(const Node& node, uint32_t axis, uint32_t item, uint32_t stamp) const
{
  const uint32_t* record = m_positions.data() + 4 * size_t(item);
  if(std::atomic_ref<const uint32_t>(record[3]).load(std::memory_order_relaxed) != stamp)
    return kInvalid;
  return std::atomic_ref<const uint32_t>(record[axis]).load(std::memory_order_relaxed) - node.begin;
}

// Unique vertices of the node: in list order, each item adds the vertices it
// does not share with an item before it (spec 2.3.2). Stops once past
// stopAbove.
uint32_t Bisection::uniqueVertices(const Node& node, uint32_t axis, uint32_t stopAbove)
{
  const uint32_t stamp = newStamp();
  writePositions(node, axis, stamp);
  const uint32_t* list       = m_lists[axis] + node.begin;
  const uint32_t  vertexMask = (1u << m_config.itemVertexCount) - 1u;
  uint32_t        total      = 0;
  for(uint32_t k = 0; k < node.count && total <= stopAbove; ++k)
  {
    const uint32_t        item   = list[k];
    const nvcluster_Range r      = m_connections.ranges[item];
    uint32_t              shared = 0;
    for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
    {
      const uint32_t position = positionInNode(node, axis, m_connections.targets[c], stamp);
      if(position < k)
        shared |= m_connections.vertexBits[c];
    }
    total += m_config.itemVertexCount - uint32_t(std::popcount(shared & vertexMask));
  }
  return total;
}

// Adds the vertex underfill per position of the node along `axis` to
// m_extra[axis]: halfArea(node) times each side's sideUnderfillCost(), from
// the exact unique-vertex counts of [0, i) and [i, n). Sums run in position
// order, so the result does not depend on threads. Positions must be written.
void Bisection::computeConnectionCosts(const Node& node, uint32_t axis, uint32_t stamp)
{
  const uint32_t  n     = node.count;
  const uint32_t* list  = m_lists[axis] + node.begin;
  float*          extra = m_extra[axis].data() + node.begin;

  if(m_vertexUnderfill)
  {
    // leftUnique[i]: unique vertices of [0, i); rightUnique[i]: of [i, n).
    std::vector<uint32_t> leftUnique(n + 1, 0), rightUnique(n + 1, 0);
    const uint32_t        vertexMask = (1u << m_config.itemVertexCount) - 1u;
    for(uint32_t k = 0; k < n; ++k)
    {
      const uint32_t        item   = list[k];
      const nvcluster_Range r      = m_connections.ranges[item];
      uint32_t              before = 0, after = 0;
      for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
      {
        const uint32_t position = positionInNode(node, axis, m_connections.targets[c], stamp);
        if(position == kInvalid || position == k)
          continue;
        (position < k ? before : after) |= m_connections.vertexBits[c];
      }
      leftUnique[k + 1] = leftUnique[k] + m_config.itemVertexCount - uint32_t(std::popcount(before & vertexMask));
      rightUnique[k]    = m_config.itemVertexCount - uint32_t(std::popcount(after & vertexMask));
    }
    for(uint32_t k = n; k-- > 0;)
      rightUnique[k] += rightUnique[k + 1];
    // The vertices a cut duplicates, on average over the positions.
    float cutSum = 0.0f;
    for(uint32_t i = 1; i < n; ++i)
      cutSum += float(leftUnique[i] + rightUnique[i] - rightUnique[0]);
    const float                 averageCut = n > 1 ? cutSum / float(n - 1) : 0.0f;
    const VertexUnderfillConfig c{m_config.maxClusterSize, m_config.maxClusterVertices, m_config.costUnderfill,
                                  m_config.costUnderfillVertices};
    const float                 nodeHalfArea = halfArea(node.box);
    for(uint32_t i = 1; i < n; ++i)
      extra[i] += nodeHalfArea * sideUnderfillCost(i, leftUnique[i], averageCut, c) +
                  nodeHalfArea * sideUnderfillCost(n - i, rightUnique[i], averageCut, c);
  }
}

// The ratio cut of all three axes: one pass over the node's connections gives
// each item's delta (+w to neighbours after it, -w to those before, in each
// axis's order), stored at its position in each list; then per axis the
// prefix sum in position order gives cut(i), and
// the ratioCutCost() of cut(i).
void Bisection::addRatioCut(const Node& node, uint32_t stamp)
{
  const uint32_t         n        = node.count;
  const nvcluster_Range* ranges   = m_connections.ranges.data();
  const uint32_t*        targets  = m_connections.targets.data();
  const float*           weights  = m_connections.weights.data();
  const uint32_t*        listX    = m_lists[0] + node.begin;
  const uint32_t*        records  = m_positions.data();
  auto                   position = [&](int axis, uint32_t item) {
    return std::atomic_ref<const uint32_t>(records[4 * size_t(item) + size_t(axis)]).load(std::memory_order_relaxed) -
           node.begin;
  };
  auto inNode = [&](uint32_t item) {
    return std::atomic_ref<const uint32_t>(records[4 * size_t(item) + 3]).load(std::memory_order_relaxed) == stamp;
  };
  // The deltas are written into each axis's extra costs, then turned into the
  // ratio cut in place.
  float*     deltas[3]{m_extra[0].data() + node.begin, m_extra[1].data() + node.begin, m_extra[2].data() + node.begin};
  const bool parallel = m_parallel && n >= kParallelMinItems;
  forEachChunk(parallel, (n + kPartitionChunk - 1) / kPartitionChunk, [&](size_t chunk) {
    const uint32_t end = std::min(n, uint32_t(chunk + 1) * kPartitionChunk);
    for(uint32_t kx = uint32_t(chunk) * kPartitionChunk; kx < end; ++kx)
    {
      if(kx + 8 < end)
        __builtin_prefetch(&ranges[listX[kx + 8]]);
      const uint32_t        item = listX[kx];
      const uint32_t        k[3]{kx, position(1, item), position(2, item)};
      float                 delta[3]{0.0f, 0.0f, 0.0f};
      const nvcluster_Range r = ranges[item];
      for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
      {
        const uint32_t target = targets[c];
        if(target == item || !inNode(target))
          continue;  // a self-connection, or outside the node
        const uint32_t px = position(0, target);
        const float    w  = weights[c];
        const uint32_t p[3]{px, position(1, target), position(2, target)};
        for(int a = 0; a < 3; ++a)
          delta[a] += p[a] > k[a] ? w : -w;
      }
      for(int a = 0; a < 3; ++a)
        deltas[a][k[a]] = delta[a];
    }
  });
  forEachChunk(parallel, 3, [&](size_t a) {
    float* values = deltas[a];
    // cut(k): the exclusive prefix sum, in position order.
    float cut = 0.0f;
    for(uint32_t k = 0; k < n; ++k)
    {
      const float delta = values[k];
      values[k]         = cut;
      cut += delta;
    }
    for(uint32_t k = 1; k < n; ++k)
      values[k] = ratioCutCost(values[k], k, n);
    values[0] = 0.0f;
  });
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
  return best;
}

Aabb Bisection::unionOfBoxes(const uint32_t* list, uint32_t begin, uint32_t end) const
{
  return unionOfItemBoxes(m_boxes.data(), list + begin, end - begin);
}

Split Bisection::sweep(const Node& node, bool relaxed)
{
  const uint32_t n          = node.count;
  const uint32_t chunkCount = (n + kSweepChunk - 1) / kSweepChunk;
  const bool     parallel   = m_parallel && n >= kParallelMinItems;

  // Under a vertex limit minClusterSize is ignored: every split is admissible.
  const uint32_t minSize = m_config.hasVertexLimit() ? 1 : m_config.minClusterSize;
  fillUnderfillTable({m_underfill.data() + node.begin, n}, minSize, m_config.maxClusterSize, relaxed);
  if(m_connectionCosts)
  {
    const uint32_t stamp = newStamp();
    forEachChunk(parallel, 3, [&](size_t axis) { writePositions(node, uint32_t(axis), stamp); });
    if(!m_connections.weights.empty())
      addRatioCut(node, stamp);
    else
      forEachChunk(parallel, 3, [&](size_t axis) {
        std::fill(m_extra[axis].data() + node.begin, m_extra[axis].data() + node.begin + node.count, 0.0f);
      });
    if(m_vertexUnderfill)
      forEachChunk(parallel, 3, [&](size_t axis) { computeConnectionCosts(node, uint32_t(axis), stamp); });
  }
  std::vector<SweepChunk> chunks(size_t(chunkCount) * 3);
  if(chunkCount > 1)
  {
    std::vector<Aabb> chunkBoxes(chunks.size());
    forEachChunk(parallel, chunks.size(), [&](size_t c) {
      const uint32_t axis = uint32_t(c / chunkCount), k = uint32_t(c % chunkCount);
      chunkBoxes[c] = unionOfBoxes(m_lists[axis] + node.begin, k * kSweepChunk, std::min(n, (k + 1) * kSweepChunk));
    });
    for(uint32_t axis = 0; axis < 3; ++axis)
    {
      const size_t base = size_t(axis) * chunkCount;
      Aabb         left = kEmptyAabb;
      for(uint32_t k = 0; k < chunkCount; ++k)
      {
        chunks[base + k] = SweepChunk{axis, k * kSweepChunk, std::min(n, (k + 1) * kSweepChunk), left, kEmptyAabb};
        left             = unite(left, chunkBoxes[base + k]);
      }
      Aabb right = kEmptyAabb;
      for(uint32_t k = chunkCount; k-- > 0;)
      {
        chunks[base + k].rightAfter = right;
        right                       = unite(right, chunkBoxes[base + k]);
      }
    }
  }
  else
  {
    for(uint32_t axis = 0; axis < 3; ++axis)
      chunks[axis] = SweepChunk{axis, 0, n, kEmptyAabb, kEmptyAabb};
  }

  const float nodeHalfArea     = halfArea(node.box);
  float       maxAbsCoordinate = 0.0f;
  for(int a = 0; a < 3; ++a)
    maxAbsCoordinate = std::max({maxAbsCoordinate, std::fabs(node.box.lo[a]), std::fabs(node.box.hi[a])});
  auto sweepOne = [&](const SweepChunk& chunk, float bound) {
    const SweepInput  input{m_boxes.data(),
                           m_lists[chunk.axis] + node.begin + chunk.begin,
                           chunk.end - chunk.begin,
                           chunk.begin,
                           n,
                           chunk.leftBefore,
                           chunk.rightAfter,
                           nodeHalfArea,
                           maxAbsCoordinate,
                           m_underfill.data() + node.begin + chunk.begin,
                           m_vertexUnderfill ? 0.0f : m_config.costUnderfill,
                           m_config.costOverlap,
                           m_connectionCosts ? m_extra[chunk.axis].data() + node.begin + chunk.begin : nullptr,
                           bound};
    const SweepResult r = sweepChunk(input, m_sweepScratch.local());
    return r.position == kInvalid ? Split{} : Split{r.cost, chunk.axis, r.position, r.left, r.right};
  };
  std::vector<Split> best(chunks.size());
  if(parallel)
    forEachChunk(true, chunks.size(),
                 [&](size_t c) { best[c] = sweepOne(chunks[c], std::numeric_limits<float>::max()); });
  else
  {
    // In order, each chunk bounded by the best of those before it.
    float bound = std::numeric_limits<float>::max();
    for(size_t c = 0; c < chunks.size(); ++c)
    {
      best[c] = sweepOne(chunks[c], bound);
      if(best[c].valid())
        bound = std::min(bound, best[c].cost);
    }
  }
  Split result;
  for(const Split& s : best)
    if(isBetter(s, result))
      result = s;
  return result;
}

void Bisection::applySplit(const Node& node, uint32_t axis, uint32_t position)
{
  const uint32_t* list     = m_lists[axis] + node.begin;
  const uint32_t  n        = node.count;
  const bool      parallel = m_parallel && n >= kParallelMinItems;
  forEachChunk(parallel, (n + kPartitionChunk - 1) / kPartitionChunk, [&](size_t c) {
    const uint32_t end = std::min(n, uint32_t(c + 1) * kPartitionChunk);
    for(uint32_t k = uint32_t(c) * kPartitionChunk; k < end; ++k)
    {
      if(k + 64 < end)
        __builtin_prefetch(&m_sides[list[k + 64]], 1);
      m_sides[list[k]] = k < position ? 1 : 0;
    }
  });
  for(uint32_t other = 0; other < 3; ++other)
    if(other != axis)
      stablePartition(m_lists[other], node);
}

// Left items first, each side keeping its order: the children stay sorted.
void Bisection::stablePartition(uint32_t* list, const Node& node)
{
  uint32_t*      items = list + node.begin;
  uint32_t*      temp  = m_temp.data() + node.begin;
  const uint32_t n     = node.count;
  const uint8_t* sides = m_sides.data();
  if(!m_parallel || n < kParallelMinItems)
  {
    // Branch-free: which side an item goes to is data, not a branch to predict.
    uint32_t left = 0, right = 0;
    for(uint32_t k = 0; k < n; ++k)
    {
      if(k + 64 < n)
        __builtin_prefetch(&sides[items[k + 64]]);
      const uint32_t item = items[k];
      const uint32_t side = sides[item];
      items[left]         = item;
      temp[right]         = item;
      left += side;
      right += 1 - side;
    }
    std::memcpy(items + left, temp, right * sizeof(uint32_t));
    return;
  }
  const uint32_t        chunkCount = (n + kPartitionChunk - 1) / kPartitionChunk;
  std::vector<uint32_t> leftCounts(chunkCount + 1, 0);
  forEachChunk(true, chunkCount, [&](size_t c) {
    const uint32_t end   = std::min(n, uint32_t(c + 1) * kPartitionChunk);
    uint32_t       count = 0;
    for(uint32_t k = uint32_t(c) * kPartitionChunk; k < end; ++k)
      count += sides[items[k]];
    leftCounts[c + 1] = count;
  });
  for(uint32_t c = 0; c < chunkCount; ++c)
    leftCounts[c + 1] += leftCounts[c];
  const uint32_t totalLeft = leftCounts[chunkCount];
  forEachChunk(true, chunkCount, [&](size_t c) {
    const uint32_t begin = uint32_t(c) * kPartitionChunk;
    const uint32_t end   = std::min(n, begin + kPartitionChunk);
    uint32_t       left  = leftCounts[c];
    uint32_t       right = totalLeft + (begin - leftCounts[c]);
    for(uint32_t k = begin; k < end; ++k)
    {
      if(k + 64 < end)
        __builtin_prefetch(&sides[items[k + 64]]);
      const uint32_t item       = items[k];
      const uint32_t side       = sides[item];
      temp[side ? left : right] = item;  // a select, not a branch
      left += side;
      right += 1 - side;
    }
  });
  forEachChunk(true, chunkCount, [&](size_t c) {
    const uint32_t begin = uint32_t(c) * kPartitionChunk;
    const uint32_t end   = std::min(n, begin + kPartitionChunk);
    std::memcpy(items + begin, temp + begin, (end - begin) * sizeof(uint32_t));
  });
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
