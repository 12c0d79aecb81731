// The stable partition that keeps a node's three sorted lists sorted after a
// split: left items first, each side in its input order.
#pragma once

#include <cstdint>
#include <span>

namespace nvcluster {

// Reorders `items` so that those with sides[item] == 1 come first, both groups
// keeping their order; `temp` is scratch of items.size(). With `parallel`,
// chunks count their left items, then scatter at prefix-summed offsets: the
// same result as the sequential pass. Returns the number of left items.
uint32_t stablePartition(bool parallel, std::span<uint32_t> items, const uint8_t* sides, std::span<uint32_t> temp);

}  // namespace nvcluster
