#include "trace/traceable_scene.hpp"

#include "trace/views.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace clusterlab {
namespace {

std::string format(float value)
{
  std::ostringstream s;
  s.precision(3);
  s << value;
  return s.str();
}

bool beyondLimit(const Vec3& p)
{
  return std::fabs(p[0]) > kMaxTraceCoordinate || std::fabs(p[1]) > kMaxTraceCoordinate ||
         std::fabs(p[2]) > kMaxTraceCoordinate;
}

// "(x, y, z)"; a stream rather than string sums, which GCC 12 warns about
// falsely (-Wrestrict) when inlined.
std::string where(const Vec3& p)
{
  std::ostringstream s;
  s.precision(3);
  s << '(' << p[0] << ", " << p[1] << ", " << p[2] << ')';
  return s.str();
}

// Twice the triangle's area is |(b - a) x (c - a)|, in double so that no
// small triangle of a large scene counts as degenerate by rounding.
bool hasArea(const TriangleMesh& mesh, const Tri& t)
{
  const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
  double      u[3], v[3];
  for(size_t k = 0; k < 3; ++k)
    u[k] = double(b[k]) - double(a[k]), v[k] = double(c[k]) - double(a[k]);
  return u[1] * v[2] - u[2] * v[1] != 0.0 || u[2] * v[0] - u[0] * v[2] != 0.0 || u[0] * v[1] - u[1] * v[0] != 0.0;
}

bool finite(const Vec3& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Empty when every ray from the camera has a finite origin within the limit
// and a finite direction; otherwise what is wrong, as a phrase.
std::string cameraProblem(const Camera& c)
{
  if(!finite(c.position) || beyondLimit(c.position))
    return " lies at " + where(c.position) + ", beyond +-" + format(kMaxTraceCoordinate) +
           ", where Embree cannot trace";
  const Vec3 forward   = c.forward();
  const bool noForward = forward[0] == 0.0f && forward[1] == 0.0f && forward[2] == 0.0f;
  if(!finite(c.target) || !finite(forward) || !finite(c.up) || noForward || !std::isfinite(c.yfov) || c.yfov <= 0.0f ||
     c.yfov >= 3.14159265f)
    return " has no usable direction or field of view";
  return "";
}

// --camera's cameras, else the file's (all of them) unless --views asks for
// automatic views, else the automatic views.
void chooseViews(const LoadedScene& scene, const ViewRequest& request, TraceableScene& out)
{
  if(!request.cameras.empty())
    out.views = request.cameras, out.cameraSource = "command line";
  else if(!scene.cameras.empty() && !request.automaticGiven)
    out.views = scene.cameras, out.cameraSource = "gltf";
  else
  {
    out.views        = meshViews(scene.mesh, request.automaticViews, request.aspect, request.up, out.notes);
    out.cameraSource = "automatic";
  }
}

}  // namespace

TraceableScene traceableScene(const LoadedScene& scene, const ViewRequest& request)
{
  const std::string   name = scene.source == "built-in" ? scene.name : scene.source;
  const TriangleMesh& mesh = scene.mesh;
  const auto          fail = [&](const std::string& reason) { throw std::runtime_error(name + ": " + reason); };
  Bounds              b;
  bool                anyArea = false;
  for(const Tri& t : mesh.triangles)
  {
    for(uint32_t v : t)
    {
      const Vec3& p = mesh.positions[v];
      if(beyondLimit(p))
        fail("a vertex lies at " + where(p) + ", beyond +-" + format(kMaxTraceCoordinate) +
             ", where Embree cannot trace");
      for(size_t a = 0; a < 3; ++a)
        b.lo[a] = std::min(b.lo[a], p[a]), b.hi[a] = std::max(b.hi[a], p[a]);
    }
    anyArea = anyArea || hasArea(mesh, t);
  }
  if(mesh.triangles.empty())
    fail("no triangles to trace");
  if(b.lo == b.hi)
    fail("every triangle lies at the one point " + where(b.lo) + ": the scene has zero extent");
  if(!anyArea)
    fail("every triangle has zero area: there is no surface to trace");
  TraceableScene traceable{b, {}, "", {}};
  chooseViews(scene, request, traceable);
  const std::string what = traceable.cameraSource == "automatic" ? "an automatic view"
                           : traceable.cameraSource == "gltf"    ? "a camera of the file"
                                                                 : "a --camera";
  for(const Camera& c : traceable.views)
    if(const std::string problem = cameraProblem(c); !problem.empty())
      fail(what + problem);
  return traceable;
}

}  // namespace clusterlab
