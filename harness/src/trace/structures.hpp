// The Embree layer's structures: a scene handle and the structures the
// harness traces.
//
//   flat        one scene holding every triangle;
//   two-level   one bottom-level scene per cluster, each attached to a top-level
//               scene as an instance with the identity transform (the GPU
//               cluster-acceleration-structure layout);
//   counting    the same bottom-level scenes under a top level of user
//               geometries, one per cluster with the cluster's box as bounds:
//               its callbacks count the visit and trace into the cluster's
//               scene, so a ray's visit count is the number of cluster boxes
//               it entered;
//   pierce      user geometries over the cluster boxes (our own float boxes)
//               whose callback only counts the boxes a fixed segment pierces
//               (pierce.hpp) and never shortens the ray, so the count does
//               not depend on Embree's order.
// Embree is called in trace/ only (embree_device, structures, ray_queries),
// with one exception:
// bench/bench_tracing.cpp traces the flat scene straight through
// rtcIntersect1 to measure what this layer costs. Lifetimes follow Embree's
// rules: geometries are committed, attached, then released (the scene keeps
// them); scenes are committed before they are traced.
#pragma once

#include "cluster/clustering.hpp"
#include "scene/mesh.hpp"
#include "trace/embree_device.hpp"
#include "trace/pierce.hpp"
#include "trace/trace_results.hpp"

#include <embree3/rtcore.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace clusterlab {

// Owns one scene reference: released when the handle goes.
class EmbreeScene
{
public:
  EmbreeScene() = default;
  explicit EmbreeScene(RTCScene scene) : m_scene(scene) {}
  ~EmbreeScene() { reset(); }
  EmbreeScene(EmbreeScene&& o) noexcept : m_scene(o.m_scene) { o.m_scene = nullptr; }
  EmbreeScene& operator=(EmbreeScene&& o) noexcept
  {
    reset();
    m_scene   = o.m_scene;
    o.m_scene = nullptr;
    return *this;
  }
  RTCScene handle() const { return m_scene; }
  void     reset()
  {
    if(m_scene)
      rtcReleaseScene(m_scene);
    m_scene = nullptr;
  }

private:
  RTCScene m_scene = nullptr;
};

enum class Structure
{
  flat,
  twoLevel,
  counting,
};

class ClusteredStructures;

// What a ray is traced against: a scene, which of the three structures it is,
// the mesh it was built from (hits name its triangles; AO rays start from
// them), and for the clustered ones the structures that map a hit back to its
// mesh triangle (null for flat).
struct TraceTarget
{
  RTCScene                   scene    = nullptr;
  Structure                  kind     = Structure::flat;
  const TriangleMesh*        mesh     = nullptr;
  const ClusteredStructures* clusters = nullptr;
};

class FlatStructure
{
public:
  FlatStructure(EmbreeDevice& device, const TriangleMesh& mesh);
  RTCScene          scene() const { return m_scene.handle(); }
  TraceTarget       target() const { return {scene(), Structure::flat, m_mesh, nullptr}; }
  const BuildStats& stats() const { return m_stats; }

private:
  const TriangleMesh* m_mesh;  // the caller's; it outlives the structure
  EmbreeScene         m_scene;
  BuildStats          m_stats;
};

// One more for entry `index` of a per-cluster tally that many threads add
// to; nothing without a tally. A relaxed atomic add: the tally is a sum, so
// its value does not depend on the order of the rays.
inline void tallyOne(uint64_t* tally, uint32_t index)
{
  if(tally)
    std::atomic_ref<uint64_t>(tally[index]).fetch_add(1, std::memory_order_relaxed);
}

// Per-ray data of the counting structure, carried in the intersect context:
// the ray's visits, and when `clusterVisits` is set each visit also counted
// at its cluster.
struct CountingContext
{
  RTCIntersectContext context;  // first: Embree passes this pointer back
  uint32_t            visits        = 0;
  uint64_t*           clusterVisits = nullptr;
};

// The two-level and counting structures of one clustering. They share
// ownership of the clustering (hits map back to mesh triangles through it),
// so it lives as long as they do whatever the caller keeps; a caller that
// builds many structures of one clustering shares one copy, not many.
class ClusteredStructures
{
public:
  ClusteredStructures(EmbreeDevice& device, const TriangleMesh& mesh, std::shared_ptr<const Clustering> clustering,
                      bool parallel);

  RTCScene          twoLevel() const { return m_twoLevel.handle(); }
  RTCScene          counting() const { return m_counting.handle(); }
  TraceTarget       twoLevelTarget() const { return {twoLevel(), Structure::twoLevel, m_mesh, this}; }
  TraceTarget       countingTarget() const { return {counting(), Structure::counting, m_mesh, this}; }
  const Clustering& clustering() const { return *m_clustering; }
  const BuildStats& bottomStats() const { return m_bottom; }
  const BuildStats& topStats() const { return m_top; }
  const BuildStats& countingStats() const { return m_countingTop; }
  // The mesh triangle of a hit in cluster `cluster` at local triangle `local`.
  uint32_t triangle(uint32_t cluster, uint32_t local) const
  {
    return m_clustering->items[m_clustering->ranges[cluster].offset + local];
  }

  // What the counting structure's callbacks need of cluster c.
  struct ClusterUserData
  {
    RTCScene  bottom;
    RTCBounds bounds;
  };

private:
  const TriangleMesh*               m_mesh;  // the caller's; it outlives the structures
  std::shared_ptr<const Clustering> m_clustering;
  std::vector<EmbreeScene>          m_bottomScenes;
  std::vector<ClusterUserData>      m_userData;
  EmbreeScene                       m_twoLevel;
  EmbreeScene                       m_counting;
  BuildStats                        m_bottom, m_top, m_countingTop;
};

// The pierce structure over a clustering's boxes: count(ray) is the ray's
// count (pierce.hpp), as countPiercedBruteForce gives it.
// Embree only proposes candidates: each box is given to it padded and the
// ray a little longer than the segment, and the callback decides with
// pierces() on the box itself, counts, and never reports a hit, so every
// candidate is tested once whatever the order.
class PierceStructure
{
public:
  PierceStructure(EmbreeDevice& device, std::vector<nvcluster_AABB> boxes);
  // With `perBox`, each box the count includes is also added there (one
  // entry per box, tallyOne).
  uint32_t          count(const RayCount& ray, uint64_t* perBox = nullptr) const;
  const BuildStats& stats() const { return m_stats; }

private:
  std::vector<nvcluster_AABB> m_boxes;
  EmbreeScene                 m_scene;
  BuildStats                  m_stats;
};

}  // namespace clusterlab
