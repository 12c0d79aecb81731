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
// with `worldUp` up, as CameraRays works them out.
struct Axes
{
  Vec3 forward, right, up;
};
Axes axesOf(const Vec3& forward, const Vec3& worldUp)
{
  const Vec3 f = normalize(forward), r = normalize(cross(f, worldUp));
  return {f, r, cross(r, f)};
}

// A direction of the y-up frame in the scene's frame: a rotation that takes
// +y to the scene's up axis (z-up: +z to -y; x-up: +x to -y).
Vec3 fromYUp(const Vec3& v, UpAxis up)
{
  switch(up)
  {
  case UpAxis::x:
    return {v[1], -v[0], v[2]};
  case UpAxis::z:
    return {v[0], -v[2], v[1]};
  default:
    return v;
  }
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
Camera frameView(const std::vector<Vec3>& points, const Vec3& towardsEye, float aspect, const Vec3& worldUp)
{
  constexpr float yfov = 0.7f;
  const double    tanV = std::tan(double(yfov) / 2), tanH = tanV * double(aspect);
  const Axes      axes = axesOf({-towardsEye[0], -towardsEye[1], -towardsEye[2]}, worldUp);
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
  c.up   = axes.up;  // orthogonal to the view direction: the same rays, and safe to paste elsewhere
  for(size_t a = 0; a < 3; ++a)
  {
    c.target[a]   = float(centre[a]);
    c.position[a] = float(centre[a] - double(axes.forward[a]) * distance);
  }
  return c;
}

// Directions from the scene towards the eye in the y-up frame: oblique,
// front, top (a hair off the axis, so that "up" on the image is defined).
constexpr const char* kViewNames[3]{"oblique", "front", "top"};
const Vec3            kEyes[3]{{0.8f, 0.65f, 1.0f}, {0, 0, 1}, {0.0f, 1.0f, 0.001f}};

// `towardsEye` turned about the up axis' horizon to `elevation` (radians
// above it), keeping its azimuth (a top view: the front's).
Vec3 atElevation(const Vec3& towardsEye, const Vec3& up, const Vec3& front, double elevation)
{
  const float height = dot(towardsEye, up);
  Vec3        level{towardsEye[0] - height * up[0], towardsEye[1] - height * up[1], towardsEye[2] - height * up[2]};
  if(dot(level, level) < 1e-6f)
    level = front;
  level           = normalize(level);
  const float cos = float(std::cos(elevation)), sin = float(std::sin(elevation));
  return normalize({cos * level[0] + sin * up[0], cos * level[1] + sin * up[1], cos * level[2] + sin * up[2]});
}

}  // namespace

std::optional<UpAxis> parseUpAxis(const std::string& text)
{
  if(text == "x")
    return UpAxis::x;
  if(text == "y")
    return UpAxis::y;
  if(text == "z")
    return UpAxis::z;
  return std::nullopt;
}

const char* upAxisName(UpAxis axis)
{
  return axis == UpAxis::x ? "x" : axis == UpAxis::z ? "z" : "y";
}

std::vector<Camera> automaticViews(const std::vector<Vec3>& points, uint32_t count, float aspect, UpAxis up)
{
  std::vector<Camera> views;
  if(points.empty())
    return views;
  const Vec3 worldUp = fromYUp({0, 1, 0}, up);
  for(uint32_t v = 0; v < std::min(count, 3u); ++v)
    views.push_back(frameView(points, normalize(fromYUp(kEyes[v], up)), aspect, worldUp));
  return views;
}

float imageCoverage(const TriangleMesh& mesh, const Camera& camera, float aspect)
{
  const Vec3   f = normalize(camera.forward()), r = normalize(cross(f, camera.up)), u = cross(r, f);
  const double tanV = std::tan(double(camera.yfov) / 2), tanH = tanV * double(aspect);
  // Each vertex on the grid: x right, y down, in cells; z its depth.
  struct OnGrid
  {
    double x, y, z;
  };
  const auto onGrid = [&](const Vec3& p) {
    const Vec3   o{p[0] - camera.position[0], p[1] - camera.position[1], p[2] - camera.position[2]};
    const double z = double(dot(o, f));
    return OnGrid{(double(dot(o, r)) / (z * tanH) + 1.0) / 2.0 * kCoverageWidth,
                  (1.0 - double(dot(o, u)) / (z * tanV)) / 2.0 * kCoverageHeight, z};
  };
  // Per cell the share covered, at most 1 once summed.
  std::vector<double> covered(size_t(kCoverageWidth) * kCoverageHeight, 0.0);
  for(const Tri& t : mesh.triangles)
  {
    const OnGrid a = onGrid(mesh.positions[t[0]]), b = onGrid(mesh.positions[t[1]]), c = onGrid(mesh.positions[t[2]]);
    if(!(a.z > 0 && b.z > 0 && c.z > 0))
      continue;  // behind or at the eye: an automatic view has every vertex in front
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if(area == 0 || !std::isfinite(area))
      continue;
    const int x0 = std::max(0, int(std::ceil(std::min({a.x, b.x, c.x}) - 0.5)));
    const int x1 = std::min(int(kCoverageWidth) - 1, int(std::floor(std::max({a.x, b.x, c.x}) - 0.5)));
    const int y0 = std::max(0, int(std::ceil(std::min({a.y, b.y, c.y}) - 0.5)));
    const int y1 = std::min(int(kCoverageHeight) - 1, int(std::floor(std::max({a.y, b.y, c.y}) - 0.5)));
    if(x0 > x1 || y0 > y1)
    {
      // Between the cell centres: a triangle smaller than a cell (a dense
      // mesh is all such) adds its area to the cell it lies in, or a mesh of
      // a million triangles would cover nothing, and a scatter of specks
      // would cover every cell it touches.
      const double cx = (a.x + b.x + c.x) / 3, cy = (a.y + b.y + c.y) / 3;
      if(cx >= 0 && cy >= 0 && cx < kCoverageWidth && cy < kCoverageHeight)
        covered[size_t(cy) * kCoverageWidth + size_t(cx)] += std::fabs(area) / 2;
      continue;
    }
    for(int y = y0; y <= y1; ++y)
      for(int x = x0; x <= x1; ++x)
      {
        const double px = x + 0.5, py = y + 0.5;
        const double e0 = (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
        const double e1 = (c.x - b.x) * (py - b.y) - (c.y - b.y) * (px - b.x);
        const double e2 = (a.x - c.x) * (py - c.y) - (a.y - c.y) * (px - c.x);
        if((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))
          covered[size_t(y) * kCoverageWidth + size_t(x)] = 1.0;
      }
  }
  double total = 0;
  for(double share : covered)
    total += std::min(share, 1.0);
  return float(total / double(covered.size()));
}

std::vector<Camera> meshViews(const TriangleMesh& mesh, uint32_t count, float aspect, UpAxis up,
                              std::vector<std::string>& notes)
{
  const std::vector<Vec3> points  = referencedPositions(mesh);
  std::vector<Camera>     views   = automaticViews(points, count, aspect, up);
  const Vec3              worldUp = fromYUp({0, 1, 0}, up), front = fromYUp(kEyes[1], up);
  for(size_t v = 0; v < views.size(); ++v)
  {
    const float before = imageCoverage(mesh, views[v], aspect);
    if(before >= kMinCoverage)
      continue;
    const Vec3 eye = normalize(fromYUp(kEyes[v], up));
    Camera     best;
    float      bestCoverage = -1.0f;
    double     bestDegrees  = 0;
    // Side views rise from the horizon; a top view comes down from above.
    const double steps[3]{30, 45, 60}, stepsDown[3]{60, 45, 30};
    for(const double elevation : dot(eye, worldUp) > 0.9f ? stepsDown : steps)
    {
      const Camera turned =
          frameView(points, atElevation(eye, worldUp, front, elevation * kPi / 180.0), aspect, worldUp);
      const float coverage = imageCoverage(mesh, turned, aspect);
      if(coverage > bestCoverage)
        best = turned, bestCoverage = coverage, bestDegrees = elevation;
      // The estimate is within a few percent of the traced share: stop
      // early only with room to spare, else take the best of the three.
      if(coverage >= 1.5f * kMinCoverage)
        break;
    }
    char line[200];
    if(bestCoverage < kMinCoverage)
    {
      // A sparse scene (scattered objects, a thin wire) that no elevation
      // shows much more of: keep the usual view rather than trade it for a
      // few pixels.
      std::snprintf(line, sizeof(line),
                    "automatic view %zu (%s) shows the scene on %.1f%% of its pixels, and no elevation of 30 to 60 "
                    "degrees (up %s) shows it on %.0f%%; kept",
                    v + 1, kViewNames[v], 100.0 * double(before), upAxisName(up), 100.0 * double(kMinCoverage));
      notes.push_back(line);
      continue;
    }
    std::snprintf(line, sizeof(line),
                  "automatic view %zu (%s) would show the scene on %.1f%% of its pixels; turned to %.0f degrees above "
                  "the horizon (up %s): %.1f%%",
                  v + 1, kViewNames[v], 100.0 * double(before), bestDegrees, upAxisName(up),
                  100.0 * double(bestCoverage));
    notes.push_back(line);
    views[v] = best;
  }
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
  // The up vector as its unit vector, normalised in double: any length that
  // is not zero gives the same frame (one of 1e-30 underflowed in the float
  // products that build the frame and turned it). One that is a unit vector
  // in float already (every recorded camera's) is kept bit for bit, so that
  // a replay traces the same rays.
  const double length = std::sqrt(values[6] * values[6] + values[7] * values[7] + values[8] * values[8]);
  if(!(length > 0.0) || !std::isfinite(length))
    throw std::runtime_error(usage + " (the up vector is zero or along the view direction)");
  const double upLength = std::fabs(length - 1.0) < 1e-6 ? 1.0 : length;
  Camera       c;
  for(size_t a = 0; a < 3; ++a)
  {
    c.position[a] = float(values[a]);
    c.target[a]   = float(values[3 + a]);
    c.up[a]       = float(values[6 + a] / upLength);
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
