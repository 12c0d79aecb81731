#include "trace/reference_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace clusterlab {
namespace {

constexpr uint32_t kBins = 16;
// Beyond this depth nodes are halved in item order: binned SAH may peel one
// item per level from exponentially spaced boxes, and the traversal's stack
// (reference_bvh.hpp) must stay bounded: 48 + log2(2^32) < 128.
constexpr uint32_t kMaxSahDepth = 48;

nvcluster_AABB emptyBox()
{
  return {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
}

void grow(nvcluster_AABB& box, const nvcluster_AABB& other)
{
  for(int a = 0; a < 3; ++a)
  {
    box.bboxMin[a] = std::min(box.bboxMin[a], other.bboxMin[a]);
    box.bboxMax[a] = std::max(box.bboxMax[a], other.bboxMax[a]);
  }
}

// Half the surface area, in double: the SAH compares sums of products.
double halfArea(const nvcluster_AABB& b)
{
  const double x = double(b.bboxMax[0]) - b.bboxMin[0], y = double(b.bboxMax[1]) - b.bboxMin[1],
               z = double(b.bboxMax[2]) - b.bboxMin[2];
  return x * y + y * z + z * x;
}

float centre(const nvcluster_AABB& b, int axis)
{
  return 0.5f * (b.bboxMin[axis] + b.bboxMax[axis]);
}

class Builder
{
public:
  Builder(std::span<const nvcluster_AABB> boxes, uint32_t leafSize, ReferenceBvh& bvh)
      : m_boxes(boxes), m_leafSize(std::max(leafSize, 1u)), m_bvh(bvh)
  {
  }

  // The tree over items [begin, end) of m_bvh.items; returns its root.
  uint32_t build(uint32_t begin, uint32_t end)
  {
    const uint32_t root = newNode(begin, end);
    struct Work
    {
      uint32_t node, depth;
    };
    std::vector<Work> work{{root, 0}};
    while(!work.empty())
    {
      const Work w = work.back();
      work.pop_back();
      const uint32_t b = m_bvh.nodes[w.node].begin, e = m_bvh.nodes[w.node].end;
      if(e - b <= m_leafSize)
        continue;
      const uint32_t middle = split(b, e, w.depth);
      const uint32_t left   = newNode(b, middle);
      newNode(middle, e);
      m_bvh.nodes[w.node].left = left;
      work.push_back({left + 1, w.depth + 1});
      work.push_back({left, w.depth + 1});
    }
    return root;
  }

private:
  uint32_t newNode(uint32_t begin, uint32_t end)
  {
    ReferenceBvh::Node node;
    node.box   = emptyBox();
    node.begin = begin, node.end = end;
    for(uint32_t p = begin; p < end; ++p)
      grow(node.box, m_boxes[m_bvh.items[p]]);
    m_bvh.nodes.push_back(node);
    return uint32_t(m_bvh.nodes.size() - 1);
  }

  // Reorders items [b, e) into two non-empty sides; returns where the right one starts.
  uint32_t split(uint32_t b, uint32_t e, uint32_t depth)
  {
    const uint32_t halfway = b + (e - b) / 2;
    if(depth >= kMaxSahDepth)
      return halfway;
    float lo[3]{INFINITY, INFINITY, INFINITY}, hi[3]{-INFINITY, -INFINITY, -INFINITY};
    for(uint32_t p = b; p < e; ++p)
      for(int a = 0; a < 3; ++a)
      {
        const float c = centre(m_boxes[m_bvh.items[p]], a);
        lo[a] = std::min(lo[a], c), hi[a] = std::max(hi[a], c);
      }
    int axis = 0;
    for(int a = 1; a < 3; ++a)
      if(hi[a] - lo[a] > hi[axis] - lo[axis])
        axis = a;
    const float extent = hi[axis] - lo[axis];
    if(!(extent > 0.0f) || !std::isfinite(extent))
      return halfway;
    const float scale = float(kBins) / extent;
    const auto  binOf = [&](uint32_t item) {
      const float offset = (centre(m_boxes[item], axis) - lo[axis]) * scale;
      // Clamped before the conversion: the last centroid may round to
      // kBins, and a NaN (never from a checked mesh) must not reach it.
      return offset > 0.0f ? uint32_t(std::min(offset, float(kBins - 1))) : 0u;
    };
    uint32_t       count[kBins]{};
    nvcluster_AABB box[kBins];
    std::fill(std::begin(box), std::end(box), emptyBox());
    for(uint32_t p = b; p < e; ++p)
    {
      const uint32_t item = m_bvh.items[p], bin = binOf(item);
      ++count[bin];
      grow(box[bin], m_boxes[item]);
    }
    // Suffix areas and counts, then the left sweep: the cheapest plane, the
    // first of equals.
    double         rightArea[kBins]{};
    uint32_t       rightCount[kBins]{};
    nvcluster_AABB right = emptyBox();
    uint32_t       n     = 0;
    for(uint32_t i = kBins; i-- > 1;)
    {
      grow(right, box[i]);
      n += count[i];
      rightArea[i] = n ? halfArea(right) : 0.0, rightCount[i] = n;
    }
    nvcluster_AABB left      = emptyBox();
    uint32_t       leftCount = 0, best = kBins;
    double         bestCost = INFINITY;
    for(uint32_t i = 0; i + 1 < kBins; ++i)
    {
      grow(left, box[i]);
      leftCount += count[i];
      if(leftCount == 0 || rightCount[i + 1] == 0)
        continue;
      const double cost = halfArea(left) * leftCount + rightArea[i + 1] * rightCount[i + 1];
      if(cost < bestCost)
        bestCost = cost, best = i;
    }
    if(best == kBins)
      return halfway;
    // A stable partition: bins up to `best` first, each side in item order.
    m_scratch.clear();
    uint32_t out = b;
    for(uint32_t p = b; p < e; ++p)
    {
      const uint32_t item = m_bvh.items[p];
      if(binOf(item) <= best)
        m_bvh.items[out++] = item;
      else
        m_scratch.push_back(item);
    }
    std::copy(m_scratch.begin(), m_scratch.end(), m_bvh.items.begin() + out);
    return out;
  }

  std::span<const nvcluster_AABB> m_boxes;
  uint32_t                        m_leafSize;
  ReferenceBvh&                   m_bvh;
  std::vector<uint32_t>           m_scratch;
};

}  // namespace

ReferenceBvh buildReferenceBvh(std::span<const nvcluster_AABB> boxes, std::span<const nvcluster_Range> groups,
                               std::span<const uint32_t> groupItems, uint32_t leafSize)
{
  ReferenceBvh bvh;
  bvh.items.reserve(groupItems.size());
  Builder builder(boxes, leafSize, bvh);
  for(const nvcluster_Range& g : groups)
  {
    const uint32_t begin = uint32_t(bvh.items.size());
    bvh.items.insert(bvh.items.end(), groupItems.begin() + g.offset, groupItems.begin() + g.offset + g.count);
    bvh.roots.push_back(builder.build(begin, uint32_t(bvh.items.size())));
  }
  bvh.positionOf.assign(boxes.size(), kNoItem);
  for(uint32_t p = 0; p < bvh.items.size(); ++p)
    bvh.positionOf[bvh.items[p]] = p;
  return bvh;
}

ReferenceBvh buildReferenceBvh(std::span<const nvcluster_AABB> boxes, uint32_t leafSize)
{
  std::vector<uint32_t> all(boxes.size());
  const nvcluster_Range whole{0, uint32_t(boxes.size())};
  std::iota(all.begin(), all.end(), 0u);
  return buildReferenceBvh(boxes, std::span<const nvcluster_Range>(&whole, 1), all, leafSize);
}

}  // namespace clusterlab
