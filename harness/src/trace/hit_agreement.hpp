// Whether two structures' primary rays hit alike: the agreement every
// two-level structure must reach against the flat one, and the edge test that
// tells a crack on a shared edge from a wrong answer.
#pragma once

#include "scene/mesh.hpp"
#include "trace/rays.hpp"

#include <cstdint>
#include <functional>

namespace clusterlab {

// Hits agree when both miss, or both hit at distances within a relative
// 1e-4; a different triangle at the same distance is a tie (shared edge or
// duplicated surface). A ray on which one structure goes further than the
// other (misses, or hits something behind) is an edge crack, not a wrong
// answer, when the nearer hit lies on its triangle's boundary (`onEdge`):
// Embree's triangle test rounds by the leaf layout it stores (each layout
// precomputes edges its own way), so a ray grazing an edge can pass between
// two triangles in one structure and not in another.
// fraction() counts only agreeing rays.
struct Agreement
{
  uint64_t rays = 0, agreeing = 0, ties = 0, edgeCracks = 0;
  double   fraction() const { return rays ? double(agreeing) / double(rays) : 1.0; }
  // Every ray agrees or is an edge crack.
  bool consistent() const { return agreeing + edgeCracks == rays; }
};
// Whether pixel `pixel`'s primary ray meets mesh triangle `triangle` on its
// boundary; empty: never (every hit/miss disagreement is a disagreement).
using EdgeTest = std::function<bool(uint32_t pixel, uint32_t triangle)>;
Agreement compareHits(const PrimaryFrame& reference, const PrimaryFrame& other, const EdgeTest& onEdge = {});

// The edge test of a view's primary rays: the ray meets the triangle's plane
// (in double, as exactHitFrame) within `tolerance`, in scene units, of the
// triangle's boundary.
EdgeTest primaryEdgeTest(const TriangleMesh& mesh, const Camera& camera, uint32_t width, uint32_t height,
                         double tolerance);
// The distance of `point` from the boundary of mesh triangle `triangle`: from
// the nearest point of its three edges.
double distanceFromBoundary(const TriangleMesh& mesh, uint32_t triangle, const double point[3]);

}  // namespace clusterlab
