// The split cost model of nv_cluster_builder, as pure functions.
//
// A node of n items, sorted along one axis, is cut at position i: items [0, i)
// go left, [i, n) go right, 1 <= i <= n - 1. Ca = minClusterSize,
// Cb = maxClusterSize. The cost of a candidate is
//
//   cost = halfArea(L) * i + halfArea(R) * (n - i)                 SAH, unnormalised
//        + halfArea(node) * (u(i) + u(n - i)) * costUnderfill      missing items
//        + halfArea(L intersect R) * n * costOverlap              overlap
//
// with u(m) = ceil(m / Cb) * Cb - m, the items missing to fill the last cluster.
// The SAH term is MacDonald and Booth, "Heuristics for ray tracing using space
// subdivision", The Visual Computer 1990; the other terms are nv_cluster_builder's.
// Kept separate from the bisection so that tests can call it with numbers worked
// out by hand.
#pragma once

#include <cstdint>

namespace nvcluster {

struct Aabb
{
  float lo[3];
  float hi[3];
};

// The empty box: the identity of unite().
inline constexpr Aabb kEmptyAabb{{3.402823466e+38f, 3.402823466e+38f, 3.402823466e+38f},
                                 {-3.402823466e+38f, -3.402823466e+38f, -3.402823466e+38f}};

inline Aabb unite(const Aabb& a, const Aabb& b)
{
  Aabb r;
  for(int k = 0; k < 3; ++k)
  {
    r.lo[k] = b.lo[k] < a.lo[k] ? b.lo[k] : a.lo[k];
    r.hi[k] = b.hi[k] > a.hi[k] ? b.hi[k] : a.hi[k];
  }
  return r;
}

// Half the surface area: sx * (sy + sz) + sy * sz. Negative sizes are not
// clamped, as in the reference; only non-empty boxes are measured.
inline float halfArea(const Aabb& b)
{
  const float sx = b.hi[0] - b.lo[0];
  const float sy = b.hi[1] - b.lo[1];
  const float sz = b.hi[2] - b.lo[2];
  return sx * (sy + sz) + sy * sz;
}

// The reference's intersection: min = max of mins, max = min + max(0, min of
// maxes - min). Boxes disjoint on exactly one axis give a flat box whose half
// area is still the face area of their projections: separated boxes pay too.
inline Aabb overlapBox(const Aabb& a, const Aabb& b)
{
  Aabb r;
  for(int k = 0; k < 3; ++k)
  {
    r.lo[k]           = a.lo[k] > b.lo[k] ? a.lo[k] : b.lo[k];
    const float hiMin = a.hi[k] < b.hi[k] ? a.hi[k] : b.hi[k];
    const float size  = hiMin - r.lo[k];
    r.hi[k]           = r.lo[k] + (size > 0.0f ? size : 0.0f);
  }
  return r;
}

// Items missing to fill the last of ceil(m / maxSize) clusters.
inline uint32_t underfillItems(uint32_t m, uint32_t maxSize)
{
  const uint32_t rem = m % maxSize;
  return rem == 0 ? 0 : maxSize - rem;
}

// True when m items can be cut into pieces of sizes in [minSize, maxSize]:
// floor(m / minSize) pieces of minSize can absorb the remainder, each taking
// at most maxSize - minSize more. m = 0 is trivially cuttable.
inline bool canCutIntoClusters(uint32_t m, uint32_t minSize, uint32_t maxSize)
{
  const uint64_t range = uint64_t(maxSize - minSize);
  return uint64_t(m % minSize) <= uint64_t(m / minSize) * range;
}

// The first pass admits a split only when both sides can be cut; when no split
// of a node is admissible, the relaxed pass admits one side.
inline bool isAdmissibleSplit(uint32_t i, uint32_t n, uint32_t minSize, uint32_t maxSize, bool relaxed)
{
  const bool left  = canCutIntoClusters(i, minSize, maxSize);
  const bool right = canCutIntoClusters(n - i, minSize, maxSize);
  return relaxed ? (left || right) : (left && right);
}

// The cost of cutting n items at i, given the children's boxes and the node's
// half area. The operation order is fixed: the same inputs give the same bits.
inline float splitCost(uint32_t i, uint32_t n, const Aabb& left, const Aabb& right, float nodeHalfArea,
                       uint32_t underfill, float costUnderfill, float costOverlap)
{
  float cost = halfArea(left) * float(i) + halfArea(right) * float(n - i);
  cost += nodeHalfArea * float(underfill) * costUnderfill;
  cost += halfArea(overlapBox(left, right)) * float(n) * costOverlap;
  return cost;
}

}  // namespace nvcluster
