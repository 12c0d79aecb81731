// A sweep's grid: the cross product of the knob lists, scene by scene and
// method by method, with the points a method cannot tell apart (knobs it
// ignores) counted once. The order, and so every point's index and shard,
// depends only on the lists: the same on every machine.
#pragma once

#include "cluster/methods.hpp"
#include "measure/run_options.hpp"
#include "records/grid_lists.hpp"
#include "records/knob_lists.hpp"
#include "records/record_key.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace clusterlab {

struct SweepPoint
{
  size_t                  index = 0;  // in the grid's order
  std::string             scene;      // as given: a built-in name or a path
  std::string             sceneName;  // as the results name it
  const ClusteringMethod* method = nullptr;
  ClusterSettings         settings;
  std::string             key;   // scene name, method and config: what identifies a point's record
  NamedClusters           file;  // a --clusters point ("file" method): its name and path
};

// The most points a grid may have unless --max-points raises it: counted
// from the list lengths before anything is allocated (10^8 points would
// exhaust memory; 10^6 would start a run of weeks without a word). A
// sharded grid on a real cluster may pass a larger limit.
inline constexpr uint64_t kDefaultMaxGridPoints = 100000;

// How many points the lists describe before points a method cannot tell
// apart are counted once: the product of the list lengths (saturating at
// UINT64_MAX) plus one point per scene and --clusters file.
uint64_t gridPointBound(const KnobLists& lists);

// The grid's order: scenes, methods, max size, min size, underfill, overlap,
// presplit, max vertices, underfill vertices, adjacency (the last varies
// fastest); after each scene's methods, one point per --clusters file.
// Throws std::runtime_error for an unknown method or adjacency, and, before
// allocating, for a grid whose bound exceeds `maxPoints` (the message starts
// with `origin`).
std::vector<SweepPoint> expandGrid(const KnobLists& lists, uint64_t maxPoints = kDefaultMaxGridPoints,
                                   const std::string& origin = "the grid");

// "i/n" of --shard; throws std::runtime_error unless 0 <= i < n.
struct Shard
{
  size_t index = 0, count = 1;
  bool   holds(size_t pointIndex) const { return pointIndex % count == index; }
};
Shard parseShard(const std::string& text);

// What makes two sweeps the same grid: the lists and every setting that
// changes a point's deterministic figures (scene size, image, views, AO,
// packets, Embree's configuration). Not the threads, which change only
// timing.
nlohmann::json gridJson(const KnobLists& lists, const RunOptions& options);

// The options of one point: `base` with the point's scene, method and
// settings.
RunOptions pointOptions(const RunOptions& base, const SweepPoint& point);

// Checks every point as `clusterlab run` would check it, before any work;
// throws std::runtime_error naming the first invalid point and why. Returns
// the points' warnings, each once.
std::vector<std::string> validateGrid(const std::vector<SweepPoint>& points, const RunOptions& base);

}  // namespace clusterlab
