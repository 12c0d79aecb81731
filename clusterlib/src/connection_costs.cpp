#include "connection_costs.hpp"

#include "debug_assert.hpp"
#include "parallel.hpp"
#include "presort.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace nvcluster {

ConnectionCosts::ConnectionCosts(bool parallel, const Connections& connections,
                                 std::span<const nvcluster_Vec3f> centroids, uint32_t itemVertexCount,
                                 std::optional<VertexUnderfillConfig> vertexUnderfill)
    : m_connections(connections), m_centroids(centroids), m_itemVertexCount(itemVertexCount),
      m_vertexUnderfill(vertexUnderfill), m_addsCosts(vertexUnderfill.has_value() || !connections.weights.empty())
{
  const size_t itemCount = centroids.size();
  if(!connections.empty())
    m_records.resize(itemCount);
  if(m_addsCosts)
    for(std::vector<float>& costs : m_costs)
      costs.resize(itemCount);
  if(deltasAreExact(connections))
  {
    for(std::vector<int32_t>& deltas : m_itemDeltas)
      deltas.resize(itemCount);
    m_cutReach = measureCutReach(parallel, connections, centroids);
  }
}

// Integer weights, and every item's at most 2^24 in sum: every partial sum of
// a delta is then an integer of at most that size, exact in float whatever the
// order of its additions, so an integer delta is the bits of the float one.
// (Weights are finite and non-negative: the C boundary checked them.)
bool ConnectionCosts::deltasAreExact(const Connections& connections)
{
  constexpr float kExactLimit = float(1u << 24);
  if(connections.weights.empty())
    return false;
  for(const float w : connections.weights)
    if(!(w <= kExactLimit && float(int32_t(w)) == w))
      return false;
  for(const nvcluster_Range& r : connections.ranges)
  {
    double sum = 0.0;
    for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
      sum += double(connections.weights[c]);
    if(sum > double(kExactLimit))
      return false;
  }
  return true;
}

// One pass over every connection. Minima and maxima are exact, so chunks
// combine in any order. The differences of two floats and the thresholds that
// removeCrossingDeltas() makes from them round by at most a few 2^-53 of the
// largest coordinate; the margin, 2^-30 of it, covers that with room to spare
// and widens the band of items checked by far less than a float's step there.
ConnectionCosts::CutReach ConnectionCosts::measureCutReach(bool parallel, const Connections& connections,
                                                           std::span<const nvcluster_Vec3f> centroids)
{
  struct Extent
  {
    std::array<double, 3> lowest{}, highest{};  // of target - item, and 0
    double                largest = 0.0;        // |coordinate|, over every item
  };
  const uint32_t      itemCount = uint32_t(centroids.size());
  std::vector<Extent> chunks(chunkCountOf(itemCount, kPartitionChunk));
  forEachRange(parallel, itemCount, kPartitionChunk, [&](ChunkRange chunk) {
    Extent& e = chunks[chunk.index];
    for(uint32_t item = uint32_t(chunk.begin); item < uint32_t(chunk.end); ++item)
    {
      const nvcluster_Vec3f& from = centroids[item];
      e.largest = std::max({e.largest, std::abs(double(from.x)), std::abs(double(from.y)), std::abs(double(from.z))});
      const nvcluster_Range r = connections.ranges[item];
      for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
      {
        const nvcluster_Vec3f& to = centroids[connections.targets[c]];
        const double d[3]{double(to.x) - double(from.x), double(to.y) - double(from.y), double(to.z) - double(from.z)};
        for(uint32_t a = 0; a < 3; ++a)
        {
          e.lowest[a]  = std::min(e.lowest[a], d[a]);
          e.highest[a] = std::max(e.highest[a], d[a]);
        }
      }
    }
  });
  CutReach reach;
  double   largest = 0.0;
  for(const Extent& e : chunks)
  {
    for(uint32_t a = 0; a < 3; ++a)
    {
      reach.forward[a]  = std::max(reach.forward[a], e.highest[a]);
      reach.backward[a] = std::max(reach.backward[a], -e.lowest[a]);
    }
    largest = std::max(largest, e.largest);
  }
  reach.margin = std::ldexp(largest, -30);
  return reach;
}

void ConnectionCosts::writePositions(const Node& node, const uint32_t* list, uint32_t axis, uint32_t stamp)
{
  PositionRecord* records = m_records.data();
  for(uint32_t p = node.begin; p < node.begin + node.count; ++p)
  {
    PositionRecord& record = records[list[p]];
    std::atomic_ref<uint32_t>(record.position[axis]).store(p, std::memory_order_relaxed);
    std::atomic_ref<uint32_t>(record.stamp).store(stamp, std::memory_order_relaxed);
  }
}

void ConnectionCosts::compute(bool parallel, const Node& node, const SortedLists& lists, bool inheritsDeltas)
{
  NVCLUSTER_ASSERT(m_addsCosts);
  const uint32_t stamp             = newStamp();
  const auto     writeAllPositions = [&] {
    forEachChunk(parallel, 3, [&](size_t axis) { writePositions(node, lists[axis], uint32_t(axis), stamp); });
  };
  if(keepsItemDeltas())
  {
    // The prefix sums read every list in order, so they write the records;
    // counting the deltas needs them first.
    if(!inheritsDeltas)
    {
      writeAllPositions();
      computeItemDeltas(parallel, node, lists[0] + node.begin, stamp);
    }
    ratioCutFromItemDeltas(parallel, node, lists, stamp);
  }
  else
  {
    writeAllPositions();
    if(!m_connections.weights.empty())
      computeRatioCut(parallel, node, lists[0] + node.begin, stamp);
    else
      forEachChunk(parallel, 3, [&](size_t axis) {
        std::fill(m_costs[axis].data() + node.begin, m_costs[axis].data() + node.begin + node.count, 0.0f);
      });
  }
  if(m_vertexUnderfill)
    forEachChunk(parallel, 3,
                 [&](size_t axis) { addVertexUnderfill(node, uint32_t(axis), lists[axis] + node.begin, stamp); });
}

uint32_t ConnectionCosts::countUniqueVertices(const Node& node, const SortedLists& lists, uint32_t axis,
                                              uint32_t stopAbove)
{
  // Counting needs the records; vertex bits may be empty when no item has a
  // neighbour.
  NVCLUSTER_ASSERT(!m_records.empty());
  const uint32_t stamp = newStamp();
  writePositions(node, lists[axis], axis, stamp);
  const PositionRecord* records    = m_records.data();
  const uint32_t*       list       = lists[axis] + node.begin;
  const uint32_t        vertexMask = (1u << m_itemVertexCount) - 1u;
  uint32_t              total      = 0;
  for(uint32_t k = 0; k < node.count && total <= stopAbove; ++k)
  {
    const uint32_t        item   = list[k];
    const nvcluster_Range r      = m_connections.ranges[item];
    uint32_t              shared = 0;
    for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
    {
      const uint32_t position = positionInNode(records, node, axis, m_connections.targets[c], stamp);
      if(position < k)  // kInvalid, outside the node, is never below k
        shared |= m_connections.vertexBits[c];
    }
    total += m_itemVertexCount - uint32_t(std::popcount(shared & vertexMask));
  }
  return total;
}

// Adds halfArea(node) times each side's sideUnderfillCost(), from the exact
// unique-vertex counts of [0, i) and [i, n), to the costs along `axis`. Sums
// run in position order, so the result does not depend on threads.
void ConnectionCosts::addVertexUnderfill(const Node& node, uint32_t axis, const uint32_t* list, uint32_t stamp)
{
  const uint32_t n     = node.count;
  float*         costs = m_costs[axis].data() + node.begin;

  // leftUnique[i]: unique vertices of [0, i); rightUnique[i]: of [i, n).
  std::vector<uint32_t> leftUnique(n + 1, 0), rightUnique(n + 1, 0);
  const uint32_t        vertexMask = (1u << m_itemVertexCount) - 1u;
  const PositionRecord* records    = m_records.data();
  for(uint32_t k = 0; k < n; ++k)
  {
    const uint32_t        item   = list[k];
    const nvcluster_Range r      = m_connections.ranges[item];
    uint32_t              before = 0, after = 0;
    for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
    {
      const uint32_t position = positionInNode(records, node, axis, m_connections.targets[c], stamp);
      if(position == kInvalid || position == k)
        continue;
      (position < k ? before : after) |= m_connections.vertexBits[c];
    }
    leftUnique[k + 1] = leftUnique[k] + m_itemVertexCount - uint32_t(std::popcount(before & vertexMask));
    rightUnique[k]    = m_itemVertexCount - uint32_t(std::popcount(after & vertexMask));
  }
  for(uint32_t k = n; k-- > 0;)
    rightUnique[k] += rightUnique[k + 1];
  // The vertices a cut duplicates, on average over the positions.
  float cutSum = 0.0f;
  for(uint32_t i = 1; i < n; ++i)
    cutSum += float(leftUnique[i] + rightUnique[i] - rightUnique[0]);
  const float                  averageCut   = n > 1 ? cutSum / float(n - 1) : 0.0f;
  const VertexUnderfillConfig& c            = *m_vertexUnderfill;
  const float                  nodeHalfArea = halfArea(node.box);
  for(uint32_t i = 1; i < n; ++i)
    costs[i] += nodeHalfArea * sideUnderfillCost(i, leftUnique[i], averageCut, c) +
                nodeHalfArea * sideUnderfillCost(n - i, rightUnique[i], averageCut, c);
}

namespace {

// values[k] = ratioCutCost(values[k], k, n) for k in [1, n), values[0] = 0.
// Four positions at a time where SSE2 is there: the same IEEE divisions,
// additions and products lane for lane, so the same bits (k < 2^31, so its
// signed conversion is exact as the unsigned one).
void ratioCutCosts(float* values, uint32_t n)
{
  uint32_t k = 1;
#if defined(__SSE2__)
  const __m128  scale = _mm_set1_ps(float(n) * float(n));
  const __m128i nn = _mm_set1_epi32(int32_t(n)), lanes = _mm_setr_epi32(0, 1, 2, 3);
  for(; k + 4 <= n && n < 0x80000000u; k += 4)
  {
    const __m128i i   = _mm_add_epi32(_mm_set1_epi32(int32_t(k)), lanes);
    const __m128  cut = _mm_loadu_ps(values + k);
    const __m128  sum =
        _mm_add_ps(_mm_div_ps(cut, _mm_cvtepi32_ps(i)), _mm_div_ps(cut, _mm_cvtepi32_ps(_mm_sub_epi32(nn, i))));
    _mm_storeu_ps(values + k, _mm_mul_ps(sum, scale));
  }
#endif
  for(; k < n; ++k)
    values[k] = ratioCutCost(values[k], k, n);
  values[0] = 0.0f;
}

}  // namespace

// For each item of the node, in x order: its delta along each axis, +w for
// each neighbour in the node after it in that axis's order and -w for each
// one before it, summed in Delta in connection order; then store(item, its
// positions k[3], the deltas).
template <typename Delta, typename Store>
void ConnectionCosts::sumItemDeltas(bool parallel, const Node& node, const uint32_t* listX, uint32_t stamp,
                                    const Store& store) const
{
  const nvcluster_Range* ranges  = m_connections.ranges.data();
  const uint32_t*        targets = m_connections.targets.data();
  const float*           weights = m_connections.weights.data();
  const PositionRecord*  records = m_records.data();
  forEachRange(parallel, node.count, kPartitionChunk, [&](ChunkRange chunk) {
    const uint32_t end = uint32_t(chunk.end);
    for(uint32_t kx = uint32_t(chunk.begin); kx < end; ++kx)
    {
      if(kx + 8 < end)
        __builtin_prefetch(&ranges[listX[kx + 8]]);
      const uint32_t        item = listX[kx];
      const uint32_t        k[3]{kx, positionOf(records, item, 1, node), positionOf(records, item, 2, node)};
      Delta                 delta[3]{Delta(0), Delta(0), Delta(0)};
      const nvcluster_Range r = ranges[item];
      for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
      {
        const uint32_t target = targets[c];
        if(target == item || !isInNode(records, target, stamp))
          continue;  // a self-connection, or outside the node
        const Delta    w = Delta(weights[c]);
        const uint32_t p[3]{positionOf(records, target, 0, node), positionOf(records, target, 1, node),
                            positionOf(records, target, 2, node)};
        for(int a = 0; a < 3; ++a)
          delta[a] += p[a] > k[a] ? w : -w;
      }
      store(item, k, delta);
    }
  });
}

// The ratio cut of all three axes: one pass over the node's connections gives
// each item's delta (+w to neighbours after it, -w to those before, in each
// axis's order), stored at its position in each list; then per axis the
// prefix sum in position order gives cut(i), the weight crossing position i
// (connections are listed in both directions), and its ratioCutCost().
void ConnectionCosts::computeRatioCut(bool parallel, const Node& node, const uint32_t* listX, uint32_t stamp)
{
  const uint32_t n = node.count;
  // The deltas are written into each axis's costs, then turned into the
  // ratio cut in place.
  float* deltas[3]{m_costs[0].data() + node.begin, m_costs[1].data() + node.begin, m_costs[2].data() + node.begin};
  sumItemDeltas<float>(parallel, node, listX, stamp, [&](uint32_t, const uint32_t(&k)[3], const float(&delta)[3]) {
    for(int a = 0; a < 3; ++a)
      deltas[a][k[a]] = delta[a];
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
    ratioCutCosts(values, n);
  });
}

// The item deltas of every axis, counted: as computeRatioCut()'s, in
// integers, stored at the item.
void ConnectionCosts::computeItemDeltas(bool parallel, const Node& node, const uint32_t* listX, uint32_t stamp)
{
  sumItemDeltas<int32_t>(parallel, node, listX, stamp,
                         [&](uint32_t item, const uint32_t(&)[3], const int32_t(&delta)[3]) {
                           for(int a = 0; a < 3; ++a)
                             m_itemDeltas[a][item] = delta[a];
                         });
}

// Connections between the two sides of the split node: both ends carry the
// node's stamp (compute() wrote them) and differ in side. Each item takes
// its own connections out of its own deltas, so chunks share nothing.
//
// Only items near the cut can have such a connection. With c(k) the
// centroid coordinate along the cut axis at position k (non-decreasing along
// the list) and the cut before position i, a left item with a neighbour on the
// right has c >= c(i) - forward, and a right item with one on the left has
// c <= c(i - 1) + backward:
//
//      left items               | right items
//   .......... [ checked band   |   checked band ] ..........
//              ^ c(i) - forward |   c(i-1) + backward ^
//
// so only the positions of that band are read, found by binary search.
void ConnectionCosts::removeCrossingDeltas(bool parallel, const Node& node, const SortedLists& lists, uint32_t axis,
                                           uint32_t position, const uint8_t* sides, uint32_t begin, uint32_t end)
{
  NVCLUSTER_ASSERT(keepsItemDeltas() && begin <= position && position <= end && 0 < position && position < node.count);
  const uint32_t* items      = lists[axis] + node.begin;
  const auto      coordinate = [&](uint32_t k) { return double((&m_centroids[items[k]].x)[axis]); };
  const double    lowest     = coordinate(position) - m_cutReach.forward[axis] - m_cutReach.margin;
  const double    highest    = coordinate(position - 1) + m_cutReach.backward[axis] + m_cutReach.margin;
  // The first position of [from, to) at which `before` is false, by binary
  // search: it is true on a prefix of them. (Written out: clang 14 cannot
  // compile libstdc++ 12's ranges, which would give std::ranges::partition_point
  // over std::views::iota.)
  const auto firstNotBefore = [](uint32_t from, uint32_t to, const auto& before) {
    while(from < to)
    {
      const uint32_t middle = from + (to - from) / 2;
      if(before(middle))
        from = middle + 1;
      else
        to = middle;
    }
    return from;
  };
  const uint32_t bandBegin = firstNotBefore(begin, position, [&](uint32_t k) { return coordinate(k) < lowest; });
  const uint32_t bandEnd   = firstNotBefore(position, end, [&](uint32_t k) { return coordinate(k) <= highest; });

  const nvcluster_Range* ranges  = m_connections.ranges.data();
  const uint32_t*        targets = m_connections.targets.data();
  const float*           weights = m_connections.weights.data();
  const PositionRecord*  records = m_records.data();
  forEachRange(parallel, bandEnd - bandBegin, kPartitionChunk, [&](ChunkRange chunk) {
    const uint32_t chunkBegin = bandBegin + uint32_t(chunk.begin), chunkEnd = bandBegin + uint32_t(chunk.end);
    for(uint32_t k = chunkBegin; k < chunkEnd; ++k)
    {
      if(k + 8 < chunkEnd)
        __builtin_prefetch(&ranges[items[k + 8]]);
      const uint32_t item     = items[k];
      const uint32_t stamp    = std::atomic_ref<const uint32_t>(records[item].stamp).load(std::memory_order_relaxed);
      const uint8_t  side     = sides[item];
      const nvcluster_Range r = ranges[item];
      for(uint32_t c = r.offset; c < r.offset + r.count; ++c)
      {
        const uint32_t target = targets[c];
        // The stamp first: the side of an item outside the node may be
        // written by another thread splitting its own node.
        if(!isInNode(records, target, stamp) || sides[target] == side)
          continue;  // outside the node, or on the same side (or itself)
        // The item's delta counted +w for a neighbour after it, -w before.
        const int32_t w = int32_t(weights[c]);
        for(uint32_t a = 0; a < 3; ++a)
          m_itemDeltas[a][item] -= centroidPrecedes(m_centroids, item, target, a) ? w : -w;
      }
    }
  });
}

// cut(k) per axis: the exclusive prefix sum of the item deltas in the node's
// order along it, in float and in position order as computeRatioCut() sums
// its (bit-equal) float deltas, then its ratioCutCost(). On the way, along x,
// it writes each item's stamp, which is all that removeCrossingDeltas()
// reads of the records (it orders neighbours by the presort's order); the
// positions too only when addVertexUnderfill() will read them.
void ConnectionCosts::ratioCutFromItemDeltas(bool parallel, const Node& node, const SortedLists& lists, uint32_t stamp)
{
  const bool writesPositions = m_vertexUnderfill.has_value();
  forEachChunk(parallel, 3, [&](size_t a) {
    const uint32_t* list    = lists[a];
    const int32_t*  deltas  = m_itemDeltas[a].data();
    float*          values  = m_costs[a].data();
    PositionRecord* records = m_records.data();
    const uint32_t  end     = node.begin + node.count;
    const auto      sumCuts = [&](const auto& writeRecord) {
      float cut = 0.0f;
      for(uint32_t p = node.begin; p < end; ++p)
      {
        if(p + 16 < end)
          __builtin_prefetch(&deltas[list[p + 16]]);
        const uint32_t item = list[p];
        values[p]           = cut;
        cut += float(deltas[item]);
        writeRecord(records[item], p);
      }
    };
    const auto writeStamp = [&](PositionRecord& record) {
      std::atomic_ref<uint32_t>(record.stamp).store(stamp, std::memory_order_relaxed);
    };
    if(writesPositions)
      sumCuts([&](PositionRecord& record, uint32_t p) {
        std::atomic_ref<uint32_t>(record.position[a]).store(p, std::memory_order_relaxed);
        if(a == 0)
          writeStamp(record);
      });
    else if(a == 0)
      sumCuts([&](PositionRecord& record, uint32_t) { writeStamp(record); });
    else
      sumCuts([](PositionRecord&, uint32_t) {});
    ratioCutCosts(values + node.begin, node.count);
  });
}

}  // namespace nvcluster
