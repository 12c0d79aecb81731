#include "trace/hit_agreement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clusterlab {

Agreement compareHits(const PrimaryFrame& reference, const PrimaryFrame& other, const EdgeTest& onEdge)
{
  Agreement a;
  for(size_t k = 0; k < reference.hits.size() && k < other.hits.size(); ++k)
  {
    const Hit& r = reference.hits[k];
    const Hit& o = other.hits[k];
    ++a.rays;
    const bool rMiss = r.triangle == kNoHit, oMiss = o.triangle == kNoHit;
    if(rMiss && oMiss)
      ++a.agreeing;
    else if(!rMiss && !oMiss && std::fabs(r.t - o.t) <= 1e-4f * std::max(r.t, o.t))
    {
      ++a.agreeing;
      a.ties += r.triangle != o.triangle ? 1 : 0;
    }
    // The structure that went further passed the nearer hit's triangle.
    else if(onEdge && onEdge(uint32_t(k), oMiss || (!rMiss && r.t < o.t) ? r.triangle : o.triangle))
      ++a.edgeCracks;
  }
  return a;
}

double distanceFromBoundary(const TriangleMesh& mesh, uint32_t triangle, const double point[3])
{
  const Tri& tri     = mesh.triangles[triangle];
  double     nearest = std::numeric_limits<double>::infinity();
  for(size_t e = 0; e < 3; ++e)
  {
    const Vec3& a = mesh.positions[tri[e]];
    const Vec3& b = mesh.positions[tri[(e + 1) % 3]];
    double      ab[3], ap[3], abab = 0, apab = 0;
    for(size_t j = 0; j < 3; ++j)
    {
      ab[j] = double(b[j]) - a[j], ap[j] = point[j] - a[j];
      abab += ab[j] * ab[j], apab += ap[j] * ab[j];
    }
    // The nearest point of the edge segment is a + s (b - a), s in [0, 1].
    const double along   = abab > 0 ? std::clamp(apab / abab, 0.0, 1.0) : 0.0;
    double       squared = 0;
    for(size_t j = 0; j < 3; ++j)
      squared += (ap[j] - along * ab[j]) * (ap[j] - along * ab[j]);
    nearest = std::min(nearest, std::sqrt(squared));
  }
  return nearest;
}

EdgeTest primaryEdgeTest(const TriangleMesh& mesh, const Camera& camera, uint32_t width, uint32_t height,
                         double tolerance)
{
  return [&mesh, rays = CameraRays(camera, width, height), width, tolerance](uint32_t pixel, uint32_t triangle) {
    float d[3];
    rays.direction(pixel % width, pixel / width, d);
    const HitFrame frame = exactHitFrame(mesh, triangle, rays.origin(), d);
    double         point[3];
    for(size_t j = 0; j < 3; ++j)
      point[j] = double(rays.origin()[j]) + double(frame.t) * d[j];
    return distanceFromBoundary(mesh, triangle, point) <= tolerance;
  };
}

}  // namespace clusterlab
