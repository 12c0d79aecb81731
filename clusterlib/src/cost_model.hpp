// The split cost model of nv_cluster_builder, as pure functions (see
// doc/algorithm.md for where each term comes from and why it is there).
//
// A node of n items, sorted along one axis, is cut at position i: items [0, i)
// go left, [i, n) go right, 1 <= i <= n - 1. Ca = minClusterSize,
// Cb = maxClusterSize. The cost of a candidate is
//
//   cost = halfArea(L) * i + halfArea(R) * (n - i)                 SAH, unnormalised
//        + halfArea(node) * (u(i) + u(n - i)) * costUnderfill      missing items
//        + halfArea(L intersect R) * n * costOverlap              overlap
//        + ratioCutCost(cut(i), i, n)                              with connection weights
//
// with u(m) = ceil(m / Cb) * Cb - m, the items missing to fill the last cluster.
// Under a vertex limit with costUnderfillVertices != 0 the missing-items term
// is replaced by halfArea(node) times sideUnderfillCost() of each side.
// The SAH term is MacDonald and Booth, "Heuristics for ray tracing using space
// subdivision", The Visual Computer 1990; the ratio cut is Wei and Cheng,
// "Towards efficient hierarchical designs by ratio cut partitioning", ICCAD
// 1989; the other terms are nv_cluster_builder's.
// Kept separate from the bisection so that tests can call it with numbers worked
// out by hand.
#pragma once

#include <cstdint>
#include <span>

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

// Per position i of a node: kNotAdmissible when the split is not admissible,
// else the underfill u(i) + u(n - i) in items.
inline constexpr int32_t kNotAdmissible = -1;

// Fills table[i] for every position i in [0, n) of a node of n items:
// kNotAdmissible at i = 0 (no split) and where isAdmissibleSplit() is false,
// else underfillItems(i, maxSize) + underfillItems(n - i, maxSize). Computed
// without a division per position, and the periodic middle copied.
void fillUnderfillTable(std::span<int32_t> table, uint32_t minSize, uint32_t maxSize, bool relaxed);

// The ratio-cut term of a split at i of n items when connections of total
// weight `cut` cross it: cut * (1 / i + 1 / (n - i)) * n^2, which is
// cut * n^3 / (i * (n - i)): cheapest for a light cut near the middle.
inline float ratioCutCost(float cut, uint32_t i, uint32_t n)
{
  const float scale = float(n) * float(n);
  return (cut / float(i) + cut / float(n - i)) * scale;
}

// The vertex-underfill model of nv_cluster_builder: a side is assumed to be a
// regular triangle grid of V unique vertices with a vertices on the cut.
// guessVertexClusters() is how many clusters of at most maxVertices vertices
// it needs; verticesPerCluster() the vertices of each of `clusters` clusters.
float guessVertexClusters(float vertices, float cutVertices, float maxVertices);
float verticesPerCluster(float vertices, float cutVertices, float clusters);

struct VertexUnderfillConfig
{
  uint32_t maxClusterSize;
  uint32_t maxClusterVertices;
  float    costUnderfill;
  float    costUnderfillVertices;
};

// The underfill cost of one side of m items and `uniqueVertices` vertices, in
// units of the node's half area: item-limited sides cost their missing items
// at costUnderfill, vertex-limited ones their missing vertices at
// costUnderfillVertices.
float sideUnderfillCost(uint32_t m, uint32_t uniqueVertices, float averageCutVertices, const VertexUnderfillConfig& c);

}  // namespace nvcluster
