#include "stable_partition.hpp"

#include "debug_assert.hpp"
#include "node.hpp"
#include "parallel.hpp"

#include <cstring>
#include <vector>

namespace nvcluster {
namespace {

// 1 for a left item. The mark is a template argument so that the partition's
// loops are the same instructions for either mark.
template <uint8_t LeftMark> uint32_t isLeft(uint8_t side)
{
  return LeftMark == 1 ? side : 1u - side;
}

template <uint8_t LeftMark>
uint32_t partition(bool parallel, std::span<uint32_t> itemSpan, const uint8_t* sides, std::span<uint32_t> tempSpan)
{
  uint32_t*      items = itemSpan.data();
  uint32_t*      temp  = tempSpan.data();
  const uint32_t n     = uint32_t(itemSpan.size());
  NVCLUSTER_ASSERT(tempSpan.size() >= itemSpan.size());
  if(!parallel)
  {
    // Branch-free: which side an item goes to is data, not a branch to
    // predict, so both writes happen and only the counters decide which one
    // stays. The marked side (1) goes through temp and the other is written
    // in place: forwards for left items (item k goes to left <= k), backwards
    // for right ones (to right - 1 >= k). The prefetching part is a loop of
    // its own, without a bound check per item.
    if constexpr(LeftMark == 0)
    {
      uint32_t   left = 0, right = 0, k = 0;
      const auto place = [&](uint32_t item) {
        const uint32_t side = isLeft<LeftMark>(sides[item]);
        items[left]         = item;
        temp[right]         = item;
        left += side;
        right += 1 - side;
      };
      for(; k + 64 < n; ++k)
      {
        __builtin_prefetch(&sides[items[k + 64]]);
        place(items[k]);
      }
      for(; k < n; ++k)
        place(items[k]);
      NVCLUSTER_ASSERT(left + right == n);
      std::memcpy(items + left, temp, right * sizeof(uint32_t));
      return left;
    }
    else
    {
      // rightBegin: where the right items placed so far begin; temp holds the
      // left items seen so far, last first.
      uint32_t   left = 0, rightBegin = n, k = n;
      const auto place = [&](uint32_t item) {
        const uint32_t side   = isLeft<LeftMark>(sides[item]);
        items[rightBegin - 1] = item;
        temp[left]            = item;
        left += side;
        rightBegin -= 1 - side;
      };
      for(; k > 64; --k)
      {
        __builtin_prefetch(&sides[items[k - 1 - 64]]);
        place(items[k - 1]);
      }
      for(; k > 0; --k)
        place(items[k - 1]);
      NVCLUSTER_ASSERT(left == rightBegin);
      for(uint32_t j = 0; j < left; ++j)
        items[j] = temp[left - 1 - j];
      return left;
    }
  }
  const size_t          chunkCount = chunkCountOf(n, kPartitionChunk);
  std::vector<uint32_t> leftCounts(chunkCount + 1, 0);
  forEachRange(true, n, kPartitionChunk, [&](ChunkRange chunk) {
    uint32_t count = 0;
    for(size_t k = chunk.begin; k < chunk.end; ++k)
      count += isLeft<LeftMark>(sides[items[k]]);
    leftCounts[chunk.index + 1] = count;
  });
  for(size_t c = 0; c < chunkCount; ++c)
    leftCounts[c + 1] += leftCounts[c];
  const uint32_t totalLeft = leftCounts[chunkCount];
  forEachRange(true, n, kPartitionChunk, [&](ChunkRange chunk) {
    const uint32_t begin = uint32_t(chunk.begin), end = uint32_t(chunk.end);
    uint32_t       left  = leftCounts[chunk.index];
    uint32_t       right = totalLeft + (begin - leftCounts[chunk.index]);
    for(uint32_t k = begin; k < end; ++k)
    {
      if(k + 64 < end)
        __builtin_prefetch(&sides[items[k + 64]]);
      const uint32_t item       = items[k];
      const uint32_t side       = isLeft<LeftMark>(sides[item]);
      temp[side ? left : right] = item;  // a select, not a branch
      left += side;
      right += 1 - side;
    }
    // Each chunk fills exactly its share of both sides.
    NVCLUSTER_ASSERT(left == leftCounts[chunk.index + 1] && right == totalLeft + (end - leftCounts[chunk.index + 1]));
  });
  forEachRange(true, n, kPartitionChunk, [&](ChunkRange chunk) {
    std::memcpy(items + chunk.begin, temp + chunk.begin, (chunk.end - chunk.begin) * sizeof(uint32_t));
  });
  return totalLeft;
}

}  // namespace

uint32_t stablePartition(bool parallel, std::span<uint32_t> items, const uint8_t* sides, uint8_t leftMark,
                         std::span<uint32_t> temp)
{
  NVCLUSTER_ASSERT(leftMark <= 1);
  return leftMark == 1 ? partition<1>(parallel, items, sides, temp) : partition<0>(parallel, items, sides, temp);
}

MovedRange movedRange(std::span<const uint32_t> items, const uint8_t* sides, uint8_t leftMark)
{
  const uint32_t n     = uint32_t(items.size());
  uint32_t       begin = 0, end = n;
  while(begin < n && sides[items[begin]] == leftMark)
    ++begin;
  while(end > begin && sides[items[end - 1]] != leftMark)
    --end;
  return MovedRange{begin, end};
}

}  // namespace nvcluster
