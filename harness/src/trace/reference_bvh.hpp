// The reference BVHs of the exact traversal cost: our own, built the same
// way on every machine from the float boxes, so that what an ideal
// traversal of each level enters is a count, not a timing, and the same at
// every ISA and thread count (Embree's own BVHs differ from ISA to ISA).
//
// Builder: binary (width 2), top-down, binned SAH on the longest axis of the
// node's centroid bounds, 16 bins (the usual binned build, after Wald,
// "On fast construction of SAH-based bounding volume hierarchies", 2007);
// a node becomes a leaf when it holds at most `leafSize` items, and never
// earlier, so the leaf size is a fixed width like a hardware leaf's. When
// the bins cannot separate the items (every centroid in one bin), the node
// is halved in item order. Items keep their input order within each side
// (a stable partition), so the tree depends only on the boxes and their
// order. The flat structure and every cluster's bottom level use leaves of
// 4 triangles (Embree's Triangle4), the top level leaves of 1 instance.
//
// A forest: one tree per group of items (the flat structure is one group;
// the bottom levels are one tree per cluster), in one node array.
//
//               node (box, items [begin, end))
//              /                         \   .
//   left = node.left              right = node.left + 1
//
// Every node covers a contiguous run of `items`, so whether a node holds a
// given item is a range test on the item's position.
#pragma once

#include "trace/pierce.hpp"

#include <nvcluster/nvcluster.h>

#include <cstdint>
#include <span>
#include <vector>

namespace clusterlab {

struct ReferenceBvh
{
  static constexpr uint32_t kLeaf = 0xffffffffu;
  struct Node
  {
    nvcluster_AABB box;
    uint32_t       begin = 0, end = 0;  // positions in items
    uint32_t       left = kLeaf;        // the right child is left + 1
  };
  std::vector<Node>     nodes;
  std::vector<uint32_t> items;       // item indices, leaf by leaf
  std::vector<uint32_t> positionOf;  // positionOf[item]: where it is in items
  std::vector<uint32_t> roots;       // one per group
};

// One tree over each group: group g holds groupItems[ranges[g].offset ..
// + count]; boxes are indexed by item. Every item in at most one group.
ReferenceBvh buildReferenceBvh(std::span<const nvcluster_AABB> boxes, std::span<const nvcluster_Range> groups,
                               std::span<const uint32_t> groupItems, uint32_t leafSize);
// One tree over all of `boxes`.
ReferenceBvh buildReferenceBvh(std::span<const nvcluster_AABB> boxes, uint32_t leafSize);

// What an ideal traversal of one tree enters for one ray: a node is entered
// when its parent was and the ray's tested segment pierces its box
// (pierce.hpp's convention), or when it holds the item the ray ends on (a
// traversal that finds the hit must enter every node on its path, even
// where the margin before the hit stops the segment short of the box).
// Order-independent: every such node, whatever the traversal order.
struct EnteredCounts
{
  uint64_t nodes  = 0;  // entered, leaves included
  uint64_t leaves = 0;  // of those
  uint64_t items  = 0;  // in the entered leaves: what is tested
};
inline constexpr uint32_t kNoItem = 0xffffffffu;

// Calls onItem(item) for every item of every entered leaf.
template <class OnItem>
void enterTree(const ReferenceBvh& bvh, uint32_t tree, const Segment& segment, uint32_t hitItem, EnteredCounts& counts,
               OnItem&& onItem)
{
  const uint32_t hitAt = hitItem == kNoItem ? kNoItem : bvh.positionOf[hitItem];
  uint32_t       stack[128];  // the depth is at most log2 of 2^32 items times a small factor
  uint32_t       top = 0;
  stack[top++]       = bvh.roots[tree];
  while(top > 0)
  {
    const ReferenceBvh::Node& node   = bvh.nodes[stack[--top]];
    const bool                onPath = hitAt >= node.begin && hitAt < node.end;
    if(!onPath && !pierces(segment, node.box))
      continue;
    ++counts.nodes;
    if(node.left == ReferenceBvh::kLeaf)
    {
      ++counts.leaves;
      counts.items += node.end - node.begin;
      for(uint32_t p = node.begin; p < node.end; ++p)
        onItem(bvh.items[p]);
      continue;
    }
    stack[top++] = node.left + 1;
    stack[top++] = node.left;
  }
}

}  // namespace clusterlab
