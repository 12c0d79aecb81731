// The automatic views (framed on the vertices) and the cameras as --camera
// and run.json give them.
#include "trace/views.hpp"

#include "scene/scene_lookup.hpp"
#include "scene/shared_scenes.hpp"
#include "test_support.hpp"
#include "trace/embree_device.hpp"
#include "trace/structures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

using namespace clusterlab;

namespace {

// Where `p` lands on the image of `c` at `aspect`: x and y in [-1, 1] when
// inside, with the camera basis CameraRays uses; depth along the view.
struct ImagePoint
{
  float x, y, depth;
};
ImagePoint onImage(const Camera& c, float aspect, const Vec3& p)
{
  auto normalize = [](Vec3 v) {
    const float l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return Vec3{v[0] / l, v[1] / l, v[2] / l};
  };
  auto cross = [](const Vec3& a, const Vec3& d) {
    return Vec3{a[1] * d[2] - a[2] * d[1], a[2] * d[0] - a[0] * d[2], a[0] * d[1] - a[1] * d[0]};
  };
  const Vec3  f = normalize(c.forward()), r = normalize(cross(f, c.up)), u = cross(r, f);
  const Vec3  o{p[0] - c.position[0], p[1] - c.position[1], p[2] - c.position[2]};
  auto        dot  = [&](const Vec3& a) { return a[0] * o[0] + a[1] * o[1] + a[2] * o[2]; };
  const float tanV = std::tan(c.yfov / 2), tanH = tanV * aspect;
  const float depth = dot(f);
  return {dot(r) / (depth * tanH), dot(u) / (depth * tanV), depth};
}

// The points' extent on the image: [lo, hi] in x and y.
struct ImageExtent
{
  float xLo = 1e30f, xHi = -1e30f, yLo = 1e30f, yHi = -1e30f;
  float largest() const { return std::max({-xLo, xHi, -yLo, yHi}); }
};
ImageExtent extentOn(const Camera& c, float aspect, const std::vector<Vec3>& points)
{
  ImageExtent e;
  for(const Vec3& p : points)
  {
    const ImagePoint q = onImage(c, aspect, p);
    EXPECT_GT(q.depth, 0.0f);
    e.xLo = std::min(e.xLo, q.x), e.xHi = std::max(e.xHi, q.x);
    e.yLo = std::min(e.yLo, q.y), e.yHi = std::max(e.yHi, q.y);
  }
  return e;
}

// A thin strip along the diagonal x = z, 100 long and 1 wide, at y in [0, 1].
std::vector<Vec3> diagonalStrip()
{
  std::vector<Vec3> points;
  for(int i = 0; i <= 100; ++i)
    for(float side : {0.0f, 1.0f})
      for(float y : {0.0f, 1.0f})
        points.push_back({float(i) + side, y, float(i)});
  return points;
}

// A flat square terrain, 100 x 100 at height 0 on the plane across `up`, as
// a 20 x 20 grid of quads.
TriangleMesh flatTerrain(UpAxis up)
{
  TriangleMesh mesh;
  for(int j = 0; j <= 20; ++j)
    for(int i = 0; i <= 20; ++i)
    {
      const float a = 5.0f * float(i), b = 5.0f * float(j);
      mesh.positions.push_back(up == UpAxis::y ? Vec3{a, 0, b} : up == UpAxis::z ? Vec3{a, b, 0} : Vec3{0, a, b});
    }
  for(uint32_t j = 0; j < 20; ++j)
    for(uint32_t i = 0; i < 20; ++i)
    {
      const uint32_t k = j * 21 + i;
      mesh.triangles.push_back({k, k + 1, k + 22});
      mesh.triangles.push_back({k, k + 22, k + 21});
    }
  return mesh;
}

// The share of each view's primary rays that hit, traced through Embree.
std::vector<double> tracedHitFractions(const TriangleMesh& mesh, const std::vector<Camera>& views)
{
  EmbreeDevice        device(1);
  const FlatStructure flat(device, mesh);
  TraceSettings       s = test::smallTrace(128);
  s.aoSamples           = 0;
  std::vector<double> fractions;
  for(const Camera& camera : views)
  {
    const TracedView traced = traceView(flat.target(), camera, 0, meshBounds(mesh), s);
    size_t           hits   = 0;
    for(const Hit& h : traced.primary.hits)
      hits += h.triangle != kNoHit ? 1 : 0;
    fractions.push_back(double(hits) / double(traced.primary.hits.size()));
  }
  return fractions;
}

// The cosine between a view's up vector and its direction, and the up
// vector's length.
double upCosine(const Camera& c)
{
  const Vec3 f = normalize(c.forward());
  return double(dot(f, c.up)) / std::sqrt(double(dot(c.up, c.up)));
}

}  // namespace

TEST(Views, UpIsOrthogonalToTheViewDirectionForEveryUpAxis)
{
  Bounds box;
  box.lo = {-3, 0, 1};
  box.hi = {5, 2, 4};
  std::vector<Vec3> corners;
  for(int k = 0; k < 8; ++k)
    corners.push_back({k & 1 ? box.hi[0] : box.lo[0], k & 2 ? box.hi[1] : box.lo[1], k & 4 ? box.hi[2] : box.lo[2]});
  for(UpAxis up : {UpAxis::x, UpAxis::y, UpAxis::z})
  {
    const std::vector<Camera> views = automaticViews(corners, 3, 4.0f / 3.0f, up);
    ASSERT_EQ(views.size(), 3u);
    for(const Camera& c : views)
    {
      EXPECT_LT(std::fabs(upCosine(c)), 1e-6) << upAxisName(up);
      EXPECT_NEAR(std::sqrt(double(dot(c.up, c.up))), 1.0, 1e-6) << upAxisName(up);
    }
    // The top view looks down the up axis; the front one across it.
    const size_t axis    = up == UpAxis::x ? 0 : up == UpAxis::y ? 1 : 2;
    const Vec3   topDown = normalize(views[2].forward()), front = normalize(views[1].forward());
    EXPECT_LT(topDown[axis], -0.999f) << upAxisName(up);
    EXPECT_NEAR(front[axis], 0.0f, 1e-6f) << upAxisName(up);
    EXPECT_GT(views[1].up[axis], 0.999f) << upAxisName(up);
  }
  EXPECT_FALSE(parseUpAxis("Y").has_value());
  EXPECT_FALSE(parseUpAxis("").has_value());
  EXPECT_EQ(parseUpAxis("z"), UpAxis::z);
}

TEST(Views, AFlatTerrainIsNeverSeenEdgeOn)
{
  for(UpAxis up : {UpAxis::x, UpAxis::y, UpAxis::z})
  {
    const TriangleMesh mesh = flatTerrain(up);
    // Edge-on from the front: the terrain is a line through the image.
    const Camera edgeOn = automaticViews(referencedPositions(mesh), 3, 4.0f / 3.0f, up)[1];
    EXPECT_LT(tracedHitFractions(mesh, {edgeOn})[0], 0.02) << upAxisName(up);
    EXPECT_LT(imageCoverage(mesh, edgeOn, 4.0f / 3.0f), 0.02f) << upAxisName(up);
    std::vector<std::string>  notes;
    const std::vector<Camera> views = meshViews(mesh, 3, 4.0f / 3.0f, up, notes);
    ASSERT_EQ(views.size(), 3u);
    const std::vector<double> traced = tracedHitFractions(mesh, views);
    for(size_t v = 0; v < views.size(); ++v)
    {
      EXPECT_GE(traced[v], 0.10) << upAxisName(up) << " view " << v + 1;
      // The estimate that chose the view follows the traced rays.
      EXPECT_NEAR(imageCoverage(mesh, views[v], 4.0f / 3.0f), traced[v], 0.05) << upAxisName(up) << " view " << v + 1;
      EXPECT_LT(std::fabs(upCosine(views[v])), 1e-6) << upAxisName(up) << " view " << v + 1;
    }
    // One line, for the front view only.
    ASSERT_EQ(notes.size(), 1u) << upAxisName(up);
    EXPECT_NE(notes[0].find("automatic view 2 (front)"), std::string::npos) << notes[0];
    EXPECT_NE(notes[0].find(std::string("(up ") + upAxisName(up) + ")"), std::string::npos) << notes[0];
  }
}

TEST(Views, SharedScenesAreNeverSeenEdgeOn)
{
  int tried = 0;
  for(const char* name :
      {"bunny", "fg_terrain_reykjavik", "kicad_samtec_fmc", "q3_oa_minia", "q3_oacmpctf3", "torcs_forza"})
  {
    const std::string path = sharedScenePath(name);
    if(path.empty())
      continue;
    ++tried;
    const TriangleMesh        mesh = loadScene(path, 0).mesh;
    std::vector<std::string>  notes;
    const std::vector<Camera> views  = meshViews(mesh, 3, 4.0f / 3.0f, UpAxis::y, notes);
    const std::vector<double> traced = tracedHitFractions(mesh, views);
    for(size_t v = 0; v < views.size(); ++v)
    {
      std::printf("%s view %zu: %.1f%% of primary rays hit\n", name, v + 1, 100.0 * traced[v]);
      EXPECT_GE(traced[v], 0.10) << name << " view " << v + 1;
      EXPECT_LT(std::fabs(upCosine(views[v])), 1e-6) << name << " view " << v + 1;
    }
    for(const std::string& note : notes)
      std::printf("%s: %s\n", name, note.c_str());
  }
  if(tried == 0)
    GTEST_SKIP() << "no shared scene in ../shared/scenes";
}

TEST(Views, AutomaticViewsFitTheBox)
{
  // The cube [-1, 1]^3 seen from the front (view 1: looking down -z). The
  // nearest face, at z = 1, binds: its corners at (+-1, +-1) need the eye at
  // 1 + 1 / tan(fov / 2) on the axis (vertically, tan(0.35) = 0.365 is the
  // tighter at aspect 4:3), then 5% of margin. The extent is symmetric, so
  // the view looks at the centre.
  Bounds cube;
  cube.lo                         = {-1, -1, -1};
  cube.hi                         = {1, 1, 1};
  const std::vector<Camera> views = automaticViews(cube, 3, 4.0f / 3.0f);
  ASSERT_EQ(views.size(), 3u);
  const Camera& front    = views[1];
  const double  distance = 1.05 * (1.0 + 1.0 / std::tan(0.35));
  EXPECT_NEAR(front.position[0], 0.0, 1e-5);
  EXPECT_NEAR(front.position[1], 0.0, 1e-5);
  EXPECT_NEAR(front.position[2], distance, 1e-4);
  EXPECT_NEAR(front.target[0], 0.0, 1e-6);
  EXPECT_NEAR(front.target[1], 0.0, 1e-6);
  EXPECT_NEAR(front.target[2], 0.0, 1e-6);
  EXPECT_FLOAT_EQ(front.yfov, 0.7f);
  // A tall image (aspect 1/4): now the horizontal half-width binds, with
  // tan(0.35) / 4 in place of tan(0.35).
  const Camera tall = automaticViews(cube, 2, 0.25f)[1];
  EXPECT_NEAR(tall.position[2], 1.05 * (1.0 + 4.0 / std::tan(0.35)), 1e-3);
  // At most three views, whatever is asked.
  EXPECT_EQ(automaticViews(cube, 7).size(), 3u);
  EXPECT_TRUE(automaticViews(cube, 0).empty());
  EXPECT_TRUE(automaticViews(std::vector<Vec3>{}, 3).empty());
}

TEST(Views, EveryPointIsInsideEveryViewAndOneNearAnEdge)
{
  const float             aspect = 16.0f / 9.0f;
  const std::vector<Vec3> points = diagonalStrip();
  for(const Camera& c : automaticViews(points, 3, aspect))
  {
    const ImageExtent e = extentOn(c, aspect, points);
    EXPECT_GE(e.xLo, -1.0f);
    EXPECT_LE(e.xHi, 1.0f);
    EXPECT_GE(e.yLo, -1.0f);
    EXPECT_LE(e.yHi, 1.0f);
    EXPECT_GT(e.largest(), 0.9f);  // fitted, not merely inside: the 5% margin, in perspective
  }
}

TEST(Views, AThinSceneFillsMoreOfTheImageThanItsBox)
{
  // The strip along the box's diagonal: the box's corners (0, 0, 100) and
  // (101, 1, 0), where nothing is, no longer push the eye back, and the view
  // is centred on the points' image, not the box's (oblique: 0.616 of the
  // image's area against 0.356; front: 0.085 against 0.035).
  const float             aspect = 4.0f / 3.0f;
  const std::vector<Vec3> points = diagonalStrip();
  Bounds                  box;
  box.lo = {0, 0, 0};
  box.hi = {101, 1, 100};
  for(uint32_t v = 0; v < 3; ++v)
  {
    const ImageExtent byPoints   = extentOn(automaticViews(points, 3, aspect)[v], aspect, points);
    const ImageExtent byBox      = extentOn(automaticViews(box, 3, aspect)[v], aspect, points);
    const float       pointsArea = (byPoints.xHi - byPoints.xLo) * (byPoints.yHi - byPoints.yLo);
    const float       boxArea    = (byBox.xHi - byBox.xLo) * (byBox.yHi - byBox.yLo);
    std::printf("view %u: image area of the points %.3f framed on them, %.3f on the box\n", v, pointsArea, boxArea);
    // From the top the box's corners are the strip's own: no worse there.
    EXPECT_GT(pointsArea, boxArea * (v < 2 ? 1.1f : 0.99f)) << "view " << v;
    EXPECT_NEAR(byPoints.xLo + byPoints.xHi, 0.0f, 0.05f) << "view " << v;  // centred across
  }
}

TEST(Views, ReferencedPositionsSkipUnusedVertices)
{
  TriangleMesh mesh;
  mesh.positions                 = {{0, 0, 0}, {9, 9, 9}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles                 = {{0, 2, 3}, {3, 2, 0}};
  const std::vector<Vec3> points = referencedPositions(mesh);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0], (Vec3{0, 0, 0}));
  EXPECT_EQ(points[1], (Vec3{1, 0, 0}));
  EXPECT_EQ(points[2], (Vec3{0, 1, 0}));
}

TEST(Views, CameraTextGivesTheSameFloatsBack)
{
  Bounds b;
  b.lo = {-3.3f, 0.1f, 7.0f};
  b.hi = {12.7f, 5.5f, 9.25f};
  for(const Camera& c : automaticViews(b, 3))
  {
    const Camera back = parseCamera(cameraText(c));
    EXPECT_EQ(back.position, c.position);
    EXPECT_EQ(back.target, c.target);
    EXPECT_EQ(back.up, c.up);
    EXPECT_EQ(back.yfov, c.yfov);
  }
  const Camera c = parseCamera("0,0,5, 0,0,0, 0,1,0, 90");
  EXPECT_EQ(c.position, (Vec3{0, 0, 5}));
  EXPECT_NEAR(c.yfov, 3.14159265f / 2, 1e-6f);
}

// The frame comes from the up vector's direction alone: a tiny one (1e-30,
// valid) once gave another frame (hit fraction 0.625 against 0.337).
TEST(Views, AnUpVectorOfAnyLengthGivesTheFrameOfItsUnitVector)
{
  const Camera unit = parseCamera("0,0,5, 0,0,0, 0,1,0, 45");
  for(const char* text : {"0,0,5, 0,0,0, 0,1e-30,0, 45", "0,0,5, 0,0,0, 0,7,0, 45", "0,0,5, 0,0,0, 0,1e18,0, 45"})
    EXPECT_EQ(parseCamera(text).up, unit.up) << text;
  const Camera tilted = parseCamera("0,0,5, 0,0,0, 1e-30,2e-30,0, 45");
  EXPECT_NEAR(tilted.up[0], 1.0 / std::sqrt(5.0), 1e-7);
  EXPECT_NEAR(tilted.up[1], 2.0 / std::sqrt(5.0), 1e-7);
}

TEST(Views, BadCamerasAreRefusedWithTheirReason)
{
  auto refusal = [](const std::string& text) {
    try
    {
      parseCamera(text);
      return std::string();
    }
    catch(const std::runtime_error& e)
    {
      return std::string(e.what());
    }
  };
  const std::string usage = ": expected ex,ey,ez,tx,ty,tz,ux,uy,uz,fovy_deg";
  EXPECT_EQ(refusal("1,2,3"), "--camera '1,2,3'" + usage + " (10 numbers, 3 given)");
  EXPECT_EQ(refusal("0,0,5,0,0,0,0,1,0,90,"), "--camera '0,0,5,0,0,0,0,1,0,90,'" + usage + " ('' is not a number)");
  EXPECT_EQ(refusal(""), "--camera ''" + usage + " ('' is not a number)");
  EXPECT_EQ(refusal("0,0,5,0,0,x,0,1,0,90"), "--camera '0,0,5,0,0,x,0,1,0,90'" + usage + " ('x' is not a number)");
  EXPECT_EQ(refusal("0,0,nan,0,0,0,0,1,0,90"),
            "--camera '0,0,nan,0,0,0,0,1,0,90'" + usage + " ('nan' is not a finite coordinate within +-1e18)");
  EXPECT_EQ(refusal("0,0,5e19,0,0,0,0,1,0,90"),
            "--camera '0,0,5e19,0,0,0,0,1,0,90'" + usage + " ('5e19' is not a finite coordinate within +-1e18)");
  EXPECT_EQ(refusal("0,0,5,0,0,0,0,1,0,180"),
            "--camera '0,0,5,0,0,0,0,1,0,180'" + usage + " (the field of view must lie between 0 and 180 degrees)");
  EXPECT_EQ(refusal("1,1,1,1,1,1,0,1,0,60"),
            "--camera '1,1,1,1,1,1,0,1,0,60'" + usage + " (the eye and the target are the same point)");
  EXPECT_EQ(refusal("0,5,0,0,0,0,0,1,0,60"),
            "--camera '0,5,0,0,0,0,0,1,0,60'" + usage + " (the up vector is zero or along the view direction)");
}
