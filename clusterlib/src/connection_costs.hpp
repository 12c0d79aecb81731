// The costs that connections add to a node's split positions (the ratio cut
// of weighted connections, the vertex underfill under a vertex limit) and the
// unique-vertex count of a node, both of which need to know, for a neighbour,
// whether it is in the node and where.
//
// Each item has a position record: its position in each sorted list and the
// stamp of the node that wrote them. A node takes a new stamp and writes its
// items' records before reading its connections; a neighbour whose record
// carries another stamp is outside the node. Nodes being split at the same
// time on other threads write the records of their own items, which this node
// may read and rejects by their stamp, so records are read and written through
// relaxed atomics. (With kept deltas and no vertex underfill a node writes
// only the stamps: what it needs of a neighbour is whether it is in the node
// and, for the crossing check, whether it comes before or after the item,
// which the presort's order of their centroids tells.) Per-position costs
// are kept per axis, indexed like the lists, so nodes never share any of them.
//
// The ratio cut needs, per item and axis, its delta: the weight of its
// connections to items after it in the node's list minus those before it. A
// child's lists keep its parent's order, so a child item's delta is its
// parent's minus the connections that now cross to the sibling. When every
// delta is exact in float (integer weights, at most 2^24 per item), the
// deltas are kept per item as integers: a split subtracts its crossing
// connections (removeCrossingDeltas()) and a child reads them instead of
// recounting every connection; its cut is then summed in float in position
// order, as the recount does. Otherwise each node recounts its deltas, in
// the order whose float rounding is the reference.
//
// A connection can only cross a cut if its ends are on either side of the
// cut's plane, so only items whose centroid is within the longest connection
// (along the cut axis) of the plane read their connections when a split
// takes the crossing ones out (CutReach).
#pragma once

#include "connectivity.hpp"
#include "cost_model.hpp"
#include "node.hpp"

#include <nvcluster/nvcluster.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace nvcluster {

class ConnectionCosts
{
public:
  // vertexUnderfill: the vertex-underfill model's parameters when it replaces
  // the item underfill (a vertex limit with costUnderfillVertices != 0 and
  // vertex bits), else none.
  ConnectionCosts(bool parallel, const Connections& connections, std::span<const nvcluster_Vec3f> centroids,
                  uint32_t itemVertexCount, std::optional<VertexUnderfillConfig> vertexUnderfill);

  // Whether compute() has anything to add: weights or the vertex underfill.
  bool addsCosts() const { return m_addsCosts; }
  bool replacesItemUnderfill() const { return m_vertexUnderfill.has_value(); }

  // The per-position costs of every axis of `node`: the ratio cut when there
  // are weights, plus the vertex underfill when it is on. Needs addsCosts().
  // inheritsDeltas: the node's item deltas were left by its parent's
  // removeCrossingDeltas().
  void compute(bool parallel, const Node& node, const SortedLists& lists, bool inheritsDeltas);
  // Whether compute() keeps item deltas that removeCrossingDeltas() updates.
  bool keepsItemDeltas() const { return !m_itemDeltas[0].empty(); }
  // After compute() of `node`, while its split before `position` of the
  // sorted list along `axis` is applied: takes the connections between its
  // two sides (sides[item] differs; every item of the node has 0 or 1) out
  // of the deltas of the items at positions [begin, end) of that list, so
  // that each child's are its own. Needs keepsItemDeltas().
  void removeCrossingDeltas(bool parallel, const Node& node, const SortedLists& lists, uint32_t axis, uint32_t position,
                            const uint8_t* sides, uint32_t begin, uint32_t end);
  // After compute(): the node's costs along `axis`, per position.
  const float* costs(uint32_t axis, const Node& node) const { return m_costs[axis].data() + node.begin; }

  // Unique vertices of the node in the order of `list` (the list of one axis):
  // each item adds the vertices it shares with no item before it. Stops
  // counting once past stopAbove.
  uint32_t countUniqueVertices(const Node& node, const SortedLists& lists, uint32_t axis, uint32_t stopAbove);

private:
  struct PositionRecord
  {
    uint32_t position[3];
    uint32_t stamp;
  };

  // How far, along each axis, a connection reaches from its item's centroid
  // to its target's: the largest target - item and item - target
  // differences over all connections, computed in double, and a margin that
  // covers the rounding of those and of the thresholds made from them.
  struct CutReach
  {
    std::array<double, 3> forward{};   // max(target - item)
    std::array<double, 3> backward{};  // max(item - target)
    double                margin = 0.0;
  };

  static bool     deltasAreExact(const Connections& connections);
  static CutReach measureCutReach(bool parallel, const Connections& connections,
                                  std::span<const nvcluster_Vec3f> centroids);
  uint32_t        newStamp() { return m_nextStamp.fetch_add(1, std::memory_order_relaxed); }
  void            writePositions(const Node& node, const uint32_t* list, uint32_t axis, uint32_t stamp);
  // The hot loops read records through a local pointer, so these take it;
  // defined here so that they inline into those loops.
  static bool isInNode(const PositionRecord* records, uint32_t item, uint32_t stamp)
  {
    return std::atomic_ref<const uint32_t>(records[item].stamp).load(std::memory_order_relaxed) == stamp;
  }
  // The position of `item` relative to the node along `axis`; only for items
  // in the node.
  static uint32_t positionOf(const PositionRecord* records, uint32_t item, uint32_t axis, const Node& node)
  {
    return std::atomic_ref<const uint32_t>(records[item].position[axis]).load(std::memory_order_relaxed) - node.begin;
  }
  // The position relative to the node, or kInvalid when the item is not in it.
  static uint32_t positionInNode(const PositionRecord* records, const Node& node, uint32_t axis, uint32_t item,
                                 uint32_t stamp)
  {
    return isInNode(records, item, stamp) ? positionOf(records, item, axis, node) : kInvalid;
  }
  void computeRatioCut(bool parallel, const Node& node, const uint32_t* listX, uint32_t stamp);
  void computeItemDeltas(bool parallel, const Node& node, const uint32_t* listX, uint32_t stamp);
  template <typename Delta, typename Store>
  void sumItemDeltas(bool parallel, const Node& node, const uint32_t* listX, uint32_t stamp, const Store& store) const;
  void ratioCutFromItemDeltas(bool parallel, const Node& node, const SortedLists& lists, uint32_t stamp);
  void addVertexUnderfill(const Node& node, uint32_t axis, const uint32_t* list, uint32_t stamp);

  Connections                          m_connections;
  std::span<const nvcluster_Vec3f>     m_centroids;
  uint32_t                             m_itemVertexCount;
  std::optional<VertexUnderfillConfig> m_vertexUnderfill;
  bool                                 m_addsCosts;
  std::vector<PositionRecord>          m_records;  // per item, when there are connections
  std::atomic<uint32_t>                m_nextStamp{1};
  std::vector<float>                   m_costs[3];       // per position of each axis's list
  std::vector<int32_t>                 m_itemDeltas[3];  // per item, when the weights' sums are exact
  CutReach                             m_cutReach;       // with the item deltas
};

}  // namespace nvcluster
