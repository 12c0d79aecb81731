// The stable partition that keeps a node's lists sorted, and the part of a
// list it moves (a split that peels a few items off a node partitions only
// that part).
#include "../src/stable_partition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using nvcluster::MovedRange;
using nvcluster::movedRange;
using nvcluster::stablePartition;

TEST(StablePartition, WorkedByHand)
{
  // Items 0..7; sides: 1 (left) for 1, 4 and 6.
  const std::vector<uint8_t> sides{0, 1, 0, 0, 1, 0, 1, 0};
  std::vector<uint32_t>      items{7, 6, 5, 4, 3, 2, 1, 0};
  std::vector<uint32_t>      temp(items.size());
  EXPECT_EQ(stablePartition(false, items, sides.data(), 1, temp), 3u);
  EXPECT_EQ(items, (std::vector<uint32_t>{6, 4, 1, 7, 5, 3, 2, 0}));
}

TEST(StablePartition, MovedRangeWorkedByHand)
{
  const std::vector<uint8_t> sides{1, 1, 0, 1, 0, 0};
  // Left, left, right, left, right, right: the first two and the last two stay.
  const std::vector<uint32_t> items{0, 1, 2, 3, 4, 5};
  const MovedRange            range = movedRange(items, sides.data(), 1);
  EXPECT_EQ(range.begin, 2u);
  EXPECT_EQ(range.end, 4u);
  // Already partitioned: nothing moves.
  const std::vector<uint32_t> sorted{0, 1, 3, 2, 4, 5};
  const MovedRange            none = movedRange(sorted, sides.data(), 1);
  EXPECT_EQ(none.begin, none.end);
  EXPECT_EQ(none.begin, 3u);
  // All on one side.
  const std::vector<uint32_t> rights{2, 4, 5};
  EXPECT_EQ(movedRange(rights, sides.data(), 1).begin, 0u);
  EXPECT_EQ(movedRange(rights, sides.data(), 1).end, 0u);
  const std::vector<uint32_t> lefts{0, 1, 3};
  EXPECT_EQ(movedRange(lefts, sides.data(), 1).begin, 3u);
  EXPECT_EQ(movedRange(lefts, sides.data(), 1).end, 3u);
}

// Partitioning only the moved part gives the whole list's partition, for
// peels at either end and balanced splits, sequentially and in parallel,
// with the left items marked 1 or 0.
TEST(StablePartition, PartitioningTheMovedRangeIsTheWholePartition)
{
  std::mt19937 random(7);
  for(const uint32_t n : {1u, 2u, 64u, 1000u, 70000u})
    for(const double leftShare : {0.001, 0.02, 0.5, 0.98, 0.999})
      for(const bool parallel : {false, true})
        for(const uint8_t leftMark : {uint8_t(0), uint8_t(1)})
        {
          std::vector<uint8_t> sides(n);
          // Left items clustered towards the front, with some spread, as a
          // peel along another axis leaves them.
          std::bernoulli_distribution spread(0.05);
          uint32_t                    left = 0;
          for(uint32_t i = 0; i < n; ++i)
          {
            const bool isLeft = (double(i) < leftShare * double(n)) != spread(random);
            sides[i]          = isLeft ? leftMark : uint8_t(1 - leftMark);
            left += isLeft ? 1 : 0;
          }
          std::vector<uint32_t> items(n);
          for(uint32_t i = 0; i < n; ++i)
            items[i] = i;
          std::shuffle(items.begin() + n / 2, items.end(), random);
          std::vector<uint32_t> whole = items, part = items, temp(n);
          ASSERT_EQ(stablePartition(parallel, whole, sides.data(), leftMark, temp), left);
          const MovedRange range = movedRange(part, sides.data(), leftMark);
          ASSERT_LE(range.begin, range.end);
          const uint32_t moved = range.end - range.begin;
          ASSERT_EQ(range.begin + stablePartition(parallel, {part.data() + range.begin, moved}, sides.data(), leftMark,
                                                  {temp.data(), moved}),
                    left);
          EXPECT_EQ(part, whole) << "n " << n << " left share " << leftShare << " parallel " << parallel
                                 << " left mark " << int(leftMark);
        }
}

}  // namespace
