// LSD radix sort on the primary coordinate (3 passes of 11 bits, stable, so
// items with equal keys stay in index order), then each run of equal primary
// keys is ordered by the remaining coordinates. Runs are short except on meshes
// with many duplicate centroids, and there they are still sorted exactly.
#include "presort.hpp"

#include "parallel.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <utility>

namespace nvcluster {
namespace {

// 11-bit digits: three scatter passes. 8-bit digits (four passes, 256
// places written per array instead of 2048) were tried and were slower on the
// 4M terrain (1382 ms against 1362 ms for the build).
constexpr uint32_t kDigitBits     = 11;
constexpr uint32_t kDigits        = (32 + kDigitBits - 1) / kDigitBits;
constexpr uint32_t kBuckets       = 1u << kDigitBits;
constexpr size_t   kRadixMinItems = 1024;   // below this, a comparison sort is faster
constexpr size_t   kChunkItems    = 65536;  // items per parallel chunk
constexpr size_t   kMaxChunks     = 16;

// Items per chunk of the parallel passes over n items: at most kMaxChunks
// chunks of at least kChunkItems each, or one chunk.
size_t sortChunkSize(bool parallel, size_t n)
{
  const size_t chunkCount = parallel ? std::clamp<size_t>(n / kChunkItems, 1, kMaxChunks) : 1;
  return (n + chunkCount - 1) / chunkCount;
}

// Centroid coordinate `axis` of item i, through one pointer offset.
float coordinate(std::span<const nvcluster_Vec3f> centroids, uint32_t item, uint32_t axis)
{
  static_assert(sizeof(nvcluster_Vec3f) == 3 * sizeof(float));
  return (&centroids[item].x)[axis];
}

// Maps floats to unsigned integers of the same order; -0 maps as +0.
uint32_t sortableKey(float f)
{
  const uint32_t bits = std::bit_cast<uint32_t>(f + 0.0f);  // -0 + 0 = +0
  return (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
}

struct CentroidLess
{
  std::span<const nvcluster_Vec3f> centroids;
  uint32_t                         axis;
  bool operator()(uint32_t a, uint32_t b) const { return centroidPrecedes(centroids, a, b, axis); }
};

using Histograms = std::array<std::array<uint32_t, kBuckets>, kDigits>;

// Sorts (keys, items) by keys, stably. The passes ping-pong between the
// caller's arrays and the scratch arrays; the result ends in the caller's
// items, and in the caller's keys when copyKeys is set. With one chunk the
// histograms of every digit come with the keys (`counted`); with several,
// each pass counts its chunks in the order that pass reads them.
void radixSort(bool parallel, std::span<uint32_t> items, std::span<uint32_t> keys, SortScratch& scratch,
               const Histograms* counted, bool copyKeys)
{
  const size_t            n          = items.size();
  const size_t            chunkSize  = sortChunkSize(parallel, n);
  const size_t            chunkCount = chunkCountOf(n, chunkSize);
  uint32_t *              keysIn = keys.data(), *itemsIn = items.data();
  uint32_t *              keysOut = scratch.keysTemp.data(), *itemsOut = scratch.itemsTemp.data();
  std::vector<Histograms> histograms(chunkCount);

  for(uint32_t digit = 0; digit < kDigits; ++digit)
  {
    const uint32_t shift = digit * kDigitBits;
    if(counted != nullptr && chunkCount == 1)
      histograms[0][digit] = (*counted)[digit];
    else
      forEachRange(parallel, n, chunkSize, [&](ChunkRange chunk) {
        auto& h = histograms[chunk.index][digit];
        h.fill(0);
        for(size_t k = chunk.begin; k < chunk.end; ++k)
          ++h[(keysIn[k] >> shift) & (kBuckets - 1)];
      });
    // Exclusive offsets, bucket-major then chunk order: a stable scatter.
    uint32_t running       = 0;
    bool     onlyOneBucket = false;
    for(uint32_t d = 0; d < kBuckets; ++d)
    {
      uint32_t bucketTotal = 0;
      for(size_t c = 0; c < chunkCount; ++c)
      {
        const uint32_t count    = histograms[c][digit][d];
        histograms[c][digit][d] = running;
        running += count;
        bucketTotal += count;
      }
      if(bucketTotal == n)
        onlyOneBucket = true;
    }
    if(onlyOneBucket)
      continue;  // every key has this digit: the pass would not move anything
    forEachRange(parallel, n, chunkSize, [&](ChunkRange chunk) {
      auto& offsets = histograms[chunk.index][digit];
      for(size_t k = chunk.begin; k < chunk.end; ++k)
      {
        const uint32_t slot = offsets[(keysIn[k] >> shift) & (kBuckets - 1)]++;
        keysOut[slot]       = keysIn[k];
        itemsOut[slot]      = itemsIn[k];
      }
    });
    std::swap(keysIn, keysOut);
    std::swap(itemsIn, itemsOut);
  }
  if(itemsIn != items.data())
  {
    forEachRange(parallel, n, chunkSize, [&](ChunkRange chunk) {
      const size_t size = chunk.end - chunk.begin;
      if(copyKeys)
        std::memcpy(keys.data() + chunk.begin, keysIn + chunk.begin, size * sizeof(uint32_t));
      std::memcpy(items.data() + chunk.begin, itemsIn + chunk.begin, size * sizeof(uint32_t));
    });
  }
}

// Orders each run of equal primary keys in [begin, end) by (second key, third
// key, index), packed into 64-bit keys so the comparison is one integer
// compare. The range must start and end on run boundaries.
void sortRuns(std::span<uint32_t> items, std::span<const uint32_t> keys, std::span<const nvcluster_Vec3f> centroids,
              uint32_t axis, size_t begin, size_t end)
{
  std::vector<std::pair<uint64_t, uint32_t>> run;
  for(size_t runBegin = begin; runBegin < end;)
  {
    size_t runEnd = runBegin + 1;
    while(runEnd < end && keys[runEnd] == keys[runBegin])
      ++runEnd;
    if(runEnd - runBegin > 1)
    {
      run.clear();
      for(size_t k = runBegin; k < runEnd; ++k)
      {
        const uint32_t item   = items[k];
        const uint64_t second = sortableKey(coordinate(centroids, item, (axis + 1) % 3));
        const uint64_t third  = sortableKey(coordinate(centroids, item, (axis + 2) % 3));
        run.emplace_back((second << 32) | third, item);
      }
      std::sort(run.begin(), run.end());
      for(size_t k = runBegin; k < runEnd; ++k)
        items[k] = run[k - runBegin].second;
    }
    runBegin = runEnd;
  }
}

// Radix-sorts `items` by their coordinate along `axis`, stably; with
// keepKeys, leaves the sorted keys in scratch.keys for the caller's tie
// handling. Small inputs are left to the caller (false).
bool radixSortByCoordinate(bool parallel, std::span<uint32_t> items, std::span<const nvcluster_Vec3f> centroids,
                           uint32_t axis, SortScratch& scratch, bool keepKeys)
{
  const size_t n = items.size();
  if(n < kRadixMinItems)
    return false;
  if(scratch.keys.size() < n)
  {
    scratch.keys.resize(n);
    scratch.keysTemp.resize(n);
    scratch.itemsTemp.resize(n);
  }
  std::span<uint32_t> keys(scratch.keys.data(), n);
  const size_t        chunkSize = sortChunkSize(parallel, n);
  // With one chunk, the histograms of every digit are counted here, while the
  // keys are in registers, rather than in a pass of their own per digit.
  Histograms counted{};
  forEachRange(parallel, n, chunkSize, [&](ChunkRange chunk) {
    const size_t end = chunk.end;
    size_t       k   = chunk.begin;
    if(chunkSize < n)
    {
      for(; k < end; ++k)
      {
        if(k + 32 < end)
          __builtin_prefetch(&centroids[items[k + 32]]);
        keys[k] = sortableKey(coordinate(centroids, items[k], axis));
      }
      return;
    }
    for(; k + 32 < end; ++k)
    {
      __builtin_prefetch(&centroids[items[k + 32]]);
      const uint32_t key = sortableKey(coordinate(centroids, items[k], axis));
      keys[k]            = key;
      for(uint32_t digit = 0; digit < kDigits; ++digit)
        ++counted[digit][(key >> (digit * kDigitBits)) & (kBuckets - 1)];
    }
    for(; k < end; ++k)
    {
      const uint32_t key = sortableKey(coordinate(centroids, items[k], axis));
      keys[k]            = key;
      for(uint32_t digit = 0; digit < kDigits; ++digit)
        ++counted[digit][(key >> (digit * kDigitBits)) & (kBuckets - 1)];
    }
  });
  radixSort(parallel, items, keys, scratch, chunkSize < n ? nullptr : &counted, keepKeys);
  return true;
}

}  // namespace

void sortByCentroid(bool parallel, std::span<uint32_t> items, std::span<const nvcluster_Vec3f> centroids, uint32_t axis,
                    SortScratch& scratch)
{
  const size_t n = items.size();
  // The radix sort is stable: items come in ascending, so equal keys stay in
  // index order.
  if(!radixSortByCoordinate(parallel, items, centroids, axis, scratch, true))
  {
    std::sort(items.begin(), items.end(), CentroidLess{centroids, axis});
    return;
  }
  std::span<const uint32_t> keys(scratch.keys.data(), n);

  // Runs of equal keys, in parallel: each chunk moves its start forward to a
  // run boundary, so every run belongs to exactly one chunk.
  auto runBoundaryAtOrAfter = [&](size_t k) {
    while(k > 0 && k < n && keys[k] == keys[k - 1])
      ++k;
    return std::min(k, n);
  };
  forEachRange(parallel, n, sortChunkSize(parallel, n), [&](ChunkRange chunk) {
    sortRuns(items, keys, centroids, axis, runBoundaryAtOrAfter(chunk.begin), runBoundaryAtOrAfter(chunk.end));
  });
}

void resortByCentroid(bool parallel, std::span<uint32_t> items, std::span<const nvcluster_Vec3f> centroids,
                      uint32_t axis, SortScratch& scratch)
{
  if(!radixSortByCoordinate(parallel, items, centroids, axis, scratch, false))
  {
    // Small: the input order is the tie order, so a stable sort on the
    // coordinate alone (-0 equal to +0) does the same.
    std::stable_sort(items.begin(), items.end(), [&](uint32_t a, uint32_t b) {
      return coordinate(centroids, a, axis) < coordinate(centroids, b, axis);
    });
  }
}

void presortSegments(bool parallel, const SortedLists& lists, std::span<const nvcluster_Vec3f> centroids,
                     std::span<const nvcluster_Range> segments)
{
  // Items outside every segment keep their place.
  const size_t n = centroids.size();
  forEachRange(parallel, n, kPartitionChunk, [&](ChunkRange chunk) {
    for(size_t k = chunk.begin; k < chunk.end; ++k)
      lists[0][k] = uint32_t(k);
  });
  auto sortSegment = [&](bool parallelSort, const nvcluster_Range& range, SortScratch& scratch) {
    std::span<uint32_t> x(lists[0] + range.offset, range.count), y(lists[1] + range.offset, range.count),
        z(lists[2] + range.offset, range.count);
    sortByCentroid(parallelSort, x, centroids, 0, scratch);
    std::copy(x.begin(), x.end(), z.begin());
    resortByCentroid(parallelSort, z, centroids, 2, scratch);
    std::copy(z.begin(), z.end(), y.begin());
    resortByCentroid(parallelSort, y, centroids, 1, scratch);
  };
  // Items outside every segment: the same in every list.
  std::memcpy(lists[1], lists[0], n * sizeof(uint32_t));
  std::memcpy(lists[2], lists[0], n * sizeof(uint32_t));
  // Large segments one at a time with a parallel sort inside; small ones in
  // parallel with each other.
  std::vector<uint32_t> small, large;
  for(uint32_t s = 0; s < segments.size(); ++s)
    (segments[s].count >= kParallelMinItems ? large : small).push_back(s);
  SortScratch sortScratch;  // reused by the large segments, stays at one segment's size
  for(uint32_t s : large)
    sortSegment(parallel, segments[s], sortScratch);
  constexpr size_t kSegmentsPerTask = 64;
  forEachRange(parallel, small.size(), kSegmentsPerTask, [&](ChunkRange chunk) {
    SortScratch localScratch;
    for(size_t k = chunk.begin; k < chunk.end; ++k)
      sortSegment(false, segments[small[k]], localScratch);
  });
}

}  // namespace nvcluster
