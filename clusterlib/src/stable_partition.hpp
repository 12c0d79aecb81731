// The stable partition that keeps a node's three sorted lists sorted after a
// split: left items first, each side in its input order.
#pragma once

#include <cstdint>
#include <span>

namespace nvcluster {

// Reorders `items` so that the left ones, those with sides[item] == leftMark
// (0 or 1), come first, both groups keeping their order; `temp` is scratch of
// items.size(). With `parallel`, chunks count their left items, then scatter
// at prefix-summed offsets: the same result as the sequential pass. Returns
// the number of left items. Sequentially, the side marked 1 is copied through
// temp, so marking the smaller side copies less.
uint32_t stablePartition(bool parallel, std::span<uint32_t> items, const uint8_t* sides, uint8_t leftMark,
                         std::span<uint32_t> temp);

// The positions [begin, end) of `items` that stablePartition() would move:
// the left items before begin and the right items from end on are already
// where it puts them. A split that peels a few items off a large node moves
// only the part of each list between its first right and its last left item,
// so partitioning just that part, and keeping the stored block unions of the
// rest (sweep_plan.hpp), makes a peel cheaper when its items are not spread
// over the whole list. The scans read only the unmoved items.
struct MovedRange
{
  uint32_t begin;
  uint32_t end;
};
MovedRange movedRange(std::span<const uint32_t> items, const uint8_t* sides, uint8_t leftMark);

}  // namespace nvcluster
