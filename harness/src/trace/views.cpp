#include "trace/views.hpp"

#include "base/vec3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace clusterlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The camera axes of a view direction (from the eye towards the scene),
// with +y up, as CameraRays works them out.
struct Axes
{
  Vec3 forward, right, up;
};
Axes axesOf(const Vec3& forward)
{
  const Vec3 f = normalize(forward), r = normalize(cross(f, {0, 1, 0}));
  return {f, r, cross(r, f)};
}

// Every point's coordinates along the axes, relative to `centre`, in double:
// x right, y up, z forward.
struct Projected
{
  double x, y, z;
};
Projected project(const Vec3& p, const Axes& a, const double centre[3])
{
  const double o[3]{double(p[0]) - centre[0], double(p[1]) - centre[1], double(p[2]) - centre[2]};
  auto         along = [&](const Vec3& axis) { return o[0] * axis[0] + o[1] * axis[1] + o[2] * axis[2]; };
  return {along(a.right), along(a.up), along(a.forward)};
}

// The smallest distance from `centre` back along the forward axis at which
// every point is in front of the eye and inside the view: a point at
// (x, y, z) needs d + z >= |x| / tanH and >= |y| / tanV, and d + z above a
// sliver of the depth so that no point sits on the eye.
double fittingDistance(const std::vector<Vec3>& points, const Axes& a, const double centre[3], double tanH, double tanV)
{
  double zLo = 0, zHi = 0;
  for(const Vec3& p : points)
  {
    const Projected q = project(p, a, centre);
    zLo = std::min(zLo, q.z), zHi = std::max(zHi, q.z);
  }
  const double near     = 1e-3 * std::max(zHi - zLo, 1e-30);
  double       distance = 0;
  for(const Vec3& p : points)
  {
    const Projected q = project(p, a, centre);
    distance          = std::max({distance, std::fabs(q.x) / tanH - q.z, std::fabs(q.y) / tanV - q.z, near - q.z});
  }
  return distance;
}

// One view: centred on the points' extent across the view, then moved across
// so that the points' extent on the image (in perspective) is centred too,
// and backed off until every point fits.
Camera frameView(const std::vector<Vec3>& points, const Vec3& towardsEye, float aspect)
{
  constexpr float yfov = 0.7f;
  const double    tanV = std::tan(double(yfov) / 2), tanH = tanV * double(aspect);
  const Axes      axes = axesOf({-towardsEye[0], -towardsEye[1], -towardsEye[2]});
  // The middle of the extent along each axis (orthographic centring).
  double       lo[3]{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3]{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  const double origin[3]{0, 0, 0};
  for(const Vec3& p : points)
  {
    const Projected q = project(p, axes, origin);
    const double    c[3]{q.x, q.y, q.z};
    for(int k = 0; k < 3; ++k)
      lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
  }
  double along[3];
  for(int k = 0; k < 3; ++k)
    along[k] = (lo[k] + hi[k]) / 2;
  auto centreAt = [&](double centre[3]) {
    for(size_t a = 0; a < 3; ++a)
      centre[a] = along[0] * axes.right[a] + along[1] * axes.up[a] + along[2] * axes.forward[a];
  };
  double centre[3];
  centreAt(centre);
  double distance = fittingDistance(points, axes, centre, tanH, tanV);
  // Perspective shifts the image of the near side outwards: move across by
  // the middle of the points' image extent, at the centre's depth, and fit
  // again; three rounds centre the image to within a few percent.
  for(int round = 0; round < 3; ++round)
  {
    double sLo[2]{HUGE_VAL, HUGE_VAL}, sHi[2]{-HUGE_VAL, -HUGE_VAL};
    for(const Vec3& p : points)
    {
      const Projected q = project(p, axes, centre);
      const double    s[2]{q.x / ((distance + q.z) * tanH), q.y / ((distance + q.z) * tanV)};
      for(int k = 0; k < 2; ++k)
        sLo[k] = std::min(sLo[k], s[k]), sHi[k] = std::max(sHi[k], s[k]);
    }
    along[0] += (sLo[0] + sHi[0]) / 2 * distance * tanH;
    along[1] += (sLo[1] + sHi[1]) / 2 * distance * tanV;
    centreAt(centre);
    distance = fittingDistance(points, axes, centre, tanH, tanV);
  }
  distance *= 1.05;

  Camera c;
  c.yfov = yfov;
  c.up   = {0, 1, 0};
  for(size_t a = 0; a < 3; ++a)
  {
    c.target[a]   = float(centre[a]);
    c.position[a] = float(centre[a] - double(axes.forward[a]) * distance);
  }
  return c;
}

}  // namespace

std::vector<Camera> automaticViews(const std::vector<Vec3>& points, uint32_t count, float aspect)
{
  // Directions from the scene towards the eye: oblique, front, top.
  const Vec3          eyes[3]{normalize({0.8f, 0.65f, 1.0f}), {0, 0, 1}, normalize({0.0f, 1.0f, 0.001f})};
  std::vector<Camera> views;
  if(points.empty())
    return views;
  for(uint32_t v = 0; v < std::min(count, 3u); ++v)
    views.push_back(frameView(points, eyes[v], aspect));
  return views;
}

std::vector<Camera> automaticViews(const Bounds& bounds, uint32_t count, float aspect)
{
  std::vector<Vec3> corners;
  for(int corner = 0; corner < 8; ++corner)
    corners.push_back({(corner & 1) ? bounds.hi[0] : bounds.lo[0], (corner & 2) ? bounds.hi[1] : bounds.lo[1],
                       (corner & 4) ? bounds.hi[2] : bounds.lo[2]});
  return automaticViews(corners, count, aspect);
}

std::vector<Vec3> referencedPositions(const TriangleMesh& mesh)
{
  std::vector<bool> seen(mesh.positions.size(), false);
  std::vector<Vec3> points;
  for(const Tri& t : mesh.triangles)
    for(uint32_t v : t)
      if(v < seen.size() && !seen[v])
      {
        seen[v] = true;
        points.push_back(mesh.positions[v]);
      }
  return points;
}

double degrees(float radians)
{
  return double(radians) * (180.0 / kPi);
}

float radiansFromDegrees(double degrees)
{
  return float(degrees * (kPi / 180.0));
}

Camera parseCamera(const std::string& text)
{
  const std::string   usage = "--camera '" + text + "': expected ex,ey,ez,tx,ty,tz,ux,uy,uz,fovy_deg";
  std::vector<double> values;
  for(size_t start = 0; start <= text.size();)
  {
    const size_t      comma = std::min(text.find(',', start), text.size());
    const std::string item  = text.substr(start, comma - start);
    char*             end   = nullptr;
    const double      value = std::strtod(item.c_str(), &end);
    if(item.find_first_not_of(' ') == std::string::npos || end != item.c_str() + item.size())
      throw std::runtime_error(usage + " ('" + item + "' is not a number)");
    if(!std::isfinite(value) || std::fabs(value) > 1e18)
      throw std::runtime_error(usage + " ('" + item + "' is not a finite coordinate within +-1e18)");
    values.push_back(value);
    start = comma + 1;
  }
  if(values.size() != 10)
    throw std::runtime_error(usage + " (10 numbers, " + std::to_string(values.size()) + " given)");
  Camera c;
  for(size_t a = 0; a < 3; ++a)
  {
    c.position[a] = float(values[a]);
    c.target[a]   = float(values[3 + a]);
    c.up[a]       = float(values[6 + a]);
  }
  if(!(values[9] > 0 && values[9] < 180))
    throw std::runtime_error(usage + " (the field of view must lie between 0 and 180 degrees)");
  c.yfov = radiansFromDegrees(values[9]);
  if(c.position == c.target)
    throw std::runtime_error(usage + " (the eye and the target are the same point)");
  if(cross(c.forward(), c.up) == Vec3{0, 0, 0})
    throw std::runtime_error(usage + " (the up vector is zero or along the view direction)");
  return c;
}

std::string cameraText(const Camera& c)
{
  // 9 significant digits give a float back exactly; 17 a double.
  std::string text;
  char        number[40];
  for(const Vec3* v : {&c.position, &c.target, &c.up})
    for(float x : *v)
    {
      std::snprintf(number, sizeof(number), "%.9g,", double(x));
      text += number;
    }
  std::snprintf(number, sizeof(number), "%.17g", degrees(c.yfov));
  return text + number;
}

}  // namespace clusterlab
