// The per-axis presort of item centroids.
#pragma once

#include "node.hpp"

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <span>
#include <vector>

namespace nvcluster {

// Scratch reused across the sorts of one build.
struct SortScratch
{
  std::vector<uint32_t> keys;
  std::vector<uint32_t> keysTemp;
  std::vector<uint32_t> itemsTemp;
};

// Sorts `items` (item indices) by centroid along `axis`, with lexicographic keys
// (axis, axis + 1, axis + 2, all mod 3) and the item index last, so the order is
// total and the same in every mode. `items` must come in ascending order (as
// the identity of a segment does): X sorts by (x, y, z, index), Y by
// (y, z, x, index), Z by (z, x, y, index). -0 and +0 compare equal.
void sortByCentroid(bool parallel, std::span<uint32_t> items, std::span<const nvcluster_Vec3f> centroids, uint32_t axis,
                    SortScratch& scratch);

// Whether item a comes before item b in that order along `axis`: in every
// sorted list, and so in every node's range of it, since stable partitions
// keep the order.
inline bool centroidPrecedes(std::span<const nvcluster_Vec3f> centroids, uint32_t a, uint32_t b, uint32_t axis)
{
  for(uint32_t k = 0; k < 3; ++k)
  {
    const uint32_t axisK = (axis + k) % 3;
    const float    ca = (&centroids[a].x)[axisK], cb = (&centroids[b].x)[axisK];
    if(ca < cb)
      return true;
    if(cb < ca)
      return false;
  }
  return a < b;
}

// Sorts `items` along `axis` by that coordinate alone, keeping the input order
// among equal coordinates. Given the list sorted along axis + 1 (mod 3), that
// order is (axis + 1, axis + 2, index) among items of equal `axis`, so the
// result is the full lexicographic order of sortByCentroid() for `axis`,
// without its tie fixing: X sorted fully gives Z, and Z gives Y.
void resortByCentroid(bool parallel, std::span<uint32_t> items, std::span<const nvcluster_Vec3f> centroids,
                      uint32_t axis, SortScratch& scratch);

// Fills the three lists for a build: every item outside the segments at its
// own index in all three, each segment's range sorted along x, y and z. X is
// sorted fully; Z is X re-sorted stably by z, and Y is Z re-sorted stably by
// y (see resortByCentroid()), which spares two of the three tie fixings.
void presortSegments(bool parallel, const SortedLists& lists, std::span<const nvcluster_Vec3f> centroids,
                     std::span<const nvcluster_Range> segments);

}  // namespace nvcluster
