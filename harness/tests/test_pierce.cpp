// The exact traversal metric: the slab test's known answers and convention,
// the accelerated count against testing every box, the lower bound of
// Embree's visits ray by ray, and the same fields at every ISA Embree can
// be forced to.
#include "cluster/cluster_metrics.hpp"
#include "measure/stages.hpp"
#include "test_support.hpp"
#include "trace/exact_counts.hpp"
#include "trace/pierce.hpp"
#include "trace/ray_queries.hpp"
#include "trace/tracing.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

using namespace clusterlab;
using namespace clusterlab::test;
namespace fs = std::filesystem;

namespace {

nvcluster_AABB box(float x0, float y0, float z0, float x1, float y1, float z1)
{
  nvcluster_AABB b;
  b.bboxMin[0] = x0, b.bboxMin[1] = y0, b.bboxMin[2] = z0;
  b.bboxMax[0] = x1, b.bboxMax[1] = y1, b.bboxMax[2] = z1;
  return b;
}

Segment segment(std::array<float, 3> o, std::array<float, 3> d, float tnear, float tend)
{
  Segment s;
  for(int a = 0; a < 3; ++a)
    s.origin[a] = o[size_t(a)], s.direction[a] = d[size_t(a)];
  s.tnear = tnear, s.tend = tend;
  return s;
}

// Both counts of one ray: every box tested, and the pierce structure's.
std::pair<uint32_t, uint32_t> bothCounts(const std::vector<nvcluster_AABB>& boxes, std::array<float, 3> o,
                                         std::array<float, 3> d, float end, uint32_t hitBox)
{
  EmbreeDevice    device(1);
  PierceStructure structure(device, boxes);
  const RayCount  ray = rayCount(o.data(), d.data(), 0.0f, end, hitBox, 10.0f);
  return {countPiercedBruteForce(ray, boxes), structure.count(ray)};
}

}  // namespace

TEST(Pierce, TwoBoxesInARowHittingTheFarOneCountTwo)
{
  // Along +x from x = -1: box 0 at x in [0, 1], box 1 at [2, 3]; the ray hits
  // a triangle of box 1 on its near face, x = 2 (t = 3).
  const std::vector<nvcluster_AABB> boxes{box(0, 0, 0, 1, 1, 1), box(2, 0, 0, 3, 1, 1)};
  const auto [brute, fast] = bothCounts(boxes, {-1, 0.5f, 0.5f}, {1, 0, 0}, 3.0f, 1);
  EXPECT_EQ(brute, 2u);
  EXPECT_EQ(fast, 2u);
  // Hitting inside box 1 (t = 3.5) counts the same two boxes.
  EXPECT_EQ(bothCounts(boxes, {-1, 0.5f, 0.5f}, {1, 0, 0}, 3.5f, 1).second, 2u);
}

TEST(Pierce, ABoxBehindTheHitCountsNothing)
{
  // The hit is in box 0 (t = 1.5); box 1 starts at t = 4.
  const std::vector<nvcluster_AABB> boxes{box(0, 0, 0, 1, 1, 1), box(3, 0, 0, 4, 1, 1)};
  EXPECT_FALSE(pierces(segment({-1, 0.5f, 0.5f}, {1, 0, 0}, 0, 1.5f), boxes[1]));
  const auto [brute, fast] = bothCounts(boxes, {-1, 0.5f, 0.5f}, {1, 0, 0}, 1.5f, 0);
  EXPECT_EQ(brute, 1u);
  EXPECT_EQ(fast, 1u);
  // A miss (no hit, the ray's whole length) pierces both.
  EXPECT_EQ(bothCounts(boxes, {-1, 0.5f, 0.5f}, {1, 0, 0}, kHuge, kNoBox).second, 2u);
}

TEST(Pierce, TouchingDoesNotCountByTheConvention)
{
  const nvcluster_AABB unit = box(0, 0, 0, 1, 1, 1);
  // Grazing the edge y = 1, z = 1 along x: touching is not piercing...
  EXPECT_FALSE(pierces(segment({-1, 1, 1}, {1, 0, 0}, 0, 10), unit));
  // ... nor grazing the face y = 1; one float step inside it is.
  EXPECT_FALSE(pierces(segment({-1, 1, 0.5f}, {1, 0, 0}, 0, 10), unit));
  EXPECT_TRUE(pierces(segment({-1, std::nextafter(1.0f, 0.0f), 0.5f}, {1, 0, 0}, 0, 10), unit));
  // Through a corner diagonally (the segment meets the box in one point).
  EXPECT_FALSE(pierces(segment({2, 0, 0.5f}, {-1, 1, 0}, 0, 10), unit));
  EXPECT_TRUE(pierces(segment({1.9f, 0, 0.5f}, {-1, 1, 0}, 0, 10), unit));
  // A segment that ends exactly on the near face, or starts on the far one.
  EXPECT_FALSE(pierces(segment({-1, 0.5f, 0.5f}, {1, 0, 0}, 0, 1), unit));
  EXPECT_TRUE(pierces(segment({-1, 0.5f, 0.5f}, {1, 0, 0}, 0, std::nextafter(1.0f, 2.0f)), unit));
  EXPECT_FALSE(pierces(segment({-1, 0.5f, 0.5f}, {1, 0, 0}, 2, 5), unit));
  // The accelerated count follows the same convention, for the grazing ray and
  // a ray just inside the edge (Embree gets padded boxes).
  EXPECT_EQ(bothCounts({unit}, {-1, 1, 1}, {1, 0, 0}, kHuge, kNoBox).second, 0u);
  EXPECT_EQ(
      bothCounts({unit}, {-1, std::nextafter(1.0f, 0.0f), std::nextafter(1.0f, 0.0f)}, {1, 0, 0}, kHuge, kNoBox).second,
      1u);
}

TEST(Pierce, DegenerateAndEmptyBoxes)
{
  // A planar box (zero thickness in z) is pierced where a ray crosses it
  // inside its rectangle, not on the rectangle's edge...
  const nvcluster_AABB flat = box(0, 0, 0, 1, 1, 0);
  EXPECT_TRUE(pierces(segment({0.5f, 0.5f, 1}, {0, 0, -1}, 0, 10), flat));
  EXPECT_FALSE(pierces(segment({1, 0.5f, 1}, {0, 0, -1}, 0, 10), flat));
  EXPECT_FALSE(pierces(segment({1.5f, 0.5f, 1}, {0, 0, -1}, 0, 10), flat));
  // ... also when the segment ends on the plane (the closed axis),
  EXPECT_TRUE(pierces(segment({0.5f, 0.5f, 1}, {0, 0, -1}, 0, 1), flat));
  // and by a ray in its plane (direction 0 across it) through its inside,
  EXPECT_TRUE(pierces(segment({-1, 0.5f, 0}, {1, 0, 0}, 0, 10), flat));
  EXPECT_FALSE(pierces(segment({-1, 0.5f, 1e-7f}, {1, 0, 0}, 0, 10), flat));
  EXPECT_FALSE(pierces(segment({-1, 1, 0}, {1, 0, 0}, 0, 10), flat));
  // a point box where the segment passes through the point.
  EXPECT_TRUE(pierces(segment({0, 0, -1}, {0, 0, 1}, 0, 10), box(0, 0, 0, 0, 0, 0)));
  // Never: an inverted box, an empty segment.
  EXPECT_FALSE(pierces(segment({-1, 0.5f, 0.5f}, {1, 0, 0}, 0, 10), box(1, 0, 0, 0, 1, 1)));
  EXPECT_FALSE(pierces(segment({-1, 0.5f, 0.5f}, {1, 0, 0}, 3, 2), box(0, 0, 0, 1, 1, 1)));
  EXPECT_FALSE(pierces(segment({-1, 0.5f, 0.5f}, {1, 0, 0}, 0, 10), nvcluster_AABB{}));
}

TEST(Pierce, TheHitsOwnBoxCountsOnceAndCoplanarBoxesAtTheHitNot)
{
  // Two overlapping planar boxes in z = 0; a ray down -z hits a triangle of
  // box 0 at t = 1. The hit's box counts once; box 1, whose face holds the
  // hit too, is inside the margin and does not (it could not hold a closer
  // hit, and its count would hang on the hit distance's last bit).
  const std::vector<nvcluster_AABB> boxes{box(0, 0, 0, 1, 1, 0), box(0.5f, 0, 0, 2, 1, 0)};
  for(float end : {std::nextafter(1.0f, 0.0f), 1.0f, std::nextafter(1.0f, 2.0f)})
  {
    const auto [brute, fast] = bothCounts(boxes, {0.75f, 0.5f, 1}, {0, 0, -1}, end, 0);
    EXPECT_EQ(brute, 1u) << end;
    EXPECT_EQ(fast, 1u) << end;
  }
  // A box in front of the hit by more than the margin counts.
  const std::vector<nvcluster_AABB> stacked{box(0, 0, 0, 1, 1, 0), box(0, 0, 0.01f, 1, 1, 0.01f)};
  EXPECT_EQ(bothCounts(stacked, {0.5f, 0.5f, 1}, {0, 0, -1}, 1.0f, 0).first, 2u);
}

TEST(Pierce, StructureCountsWhatTestingEveryBoxCounts)
{
  // Random segments through a clustering's boxes, hits and misses.
  const TriangleMesh mesh                     = makeSpheres(20000);
  const ClusterItems items                    = triangleItems(mesh);
  const Bounds       bounds                   = meshBounds(mesh);
  double             seconds                  = 0;
  const Clustering   clustering               = makeClustering("morton", mesh, items, ClusterSettings{}, true, seconds);
  const std::vector<nvcluster_AABB>     boxes = clusterBoxes(items, clustering);
  EmbreeDevice                          device(2);
  const PierceStructure                 structure(device, boxes);
  std::mt19937                          random(12);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  uint64_t                              total = 0;
  for(int k = 0; k < 2000; ++k)
  {
    float o[3], d[3];
    for(size_t a = 0; a < 3; ++a)
    {
      o[a] = bounds.lo[a] + (bounds.hi[a] - bounds.lo[a]) * (unit(random) * 1.4f - 0.2f);
      d[a] = unit(random) - 0.5f;
    }
    const uint32_t hitBox = k % 2 ? uint32_t(k) % uint32_t(boxes.size()) : kNoBox;
    const float    end    = k % 2 ? bounds.diagonal() * unit(random) : kHuge;
    const RayCount ray    = rayCount(o, d, 0.0f, end, hitBox, bounds.diagonal());
    const uint32_t brute  = countPiercedBruteForce(ray, boxes);
    ASSERT_EQ(structure.count(ray), brute) << k;
    total += brute;
  }
  EXPECT_GT(total, 2000u);  // the rays do cross boxes
}

namespace {

std::vector<std::string> supportedIsas();

// Every primary ray of every view: the exact count is at most Embree's visit
// count (a correct closest-hit traversal enters every box the segment up to
// the hit pierces). Returns the per-ray means of both, primary and AO.
// A built-in or shared scene at 20,000 triangles (built-ins), three views at
// 64x48 with 4 AO rays: small enough to check every ray.
RunOptions smallPierceRun(const std::string& sceneName)
{
  RunOptions o;
  o.scene     = sceneName;
  o.triangles = 20000;
  o.trace     = smallTrace(64);
  o.views     = 3;
  return o;
}

struct MeanCounts
{
  double visitsPrimary = 0, piercedPrimary = 0, visitsAo = 0, piercedAo = 0;
};
MeanCounts checkLowerBound(const std::string& sceneName, const std::string& method, const std::string& isa)
{
  const RunOptions    o     = smallPierceRun(sceneName);
  const PreparedScene scene = prepareScene(o);
  EmbreeDevice        device(0, "isa=" + isa);
  const FlatReference flat       = measureFlat(device, scene, o.trace, false);
  double              seconds    = 0;
  const auto          clustering = std::make_shared<const Clustering>(
      makeClustering(method, scene.loaded.mesh, scene.items, o.cluster, true, seconds));
  const ClusteredStructures         structures(device, scene.loaded.mesh, clustering, true);
  const std::vector<nvcluster_AABB> boxes = clusterBoxes(scene.items, *clustering);
  const PierceStructure             pierce(device, boxes);
  const TwoLevelReference           reference =
      twoLevelReference(scene.items.boxes, boxes, clustering->ranges, clustering->items);
  uint64_t   rays = 0, aoRays = 0, violations = 0;
  MeanCounts sums;
  for(uint32_t v = 0; v < scene.views.size(); ++v)
  {
    const VisitView   visits = countVisits(structures, scene.views[v], v, scene.bounds, o.trace);
    const PiercedView pierced =
        countClusteredView(pierce, reference, flat.views[v].primary, flat.exact[v], scene.bounds, o.trace).pierced;
    for(size_t p = 0; p < pierced.primary.size(); ++p)
    {
      if(pierced.primary[p] > visits.primaryVisits[p] && ++violations <= 5)
        ADD_FAILURE() << sceneName << " " << method << " isa=" << isa << " view " << v << " pixel " << p << ": pierced "
                      << pierced.primary[p] << " > visits " << visits.primaryVisits[p];
      sums.visitsPrimary += visits.primaryVisits[p], sums.piercedPrimary += pierced.primary[p];
      sums.visitsAo += visits.aoVisits[p], sums.piercedAo += pierced.ao[p];
    }
    rays += pierced.primary.size(), aoRays += pierced.aoRays;
    EXPECT_EQ(pierced.aoRays, visits.aoRays);
  }
  EXPECT_EQ(violations, 0u) << sceneName << " " << method << " isa=" << isa;
  EXPECT_GT(sums.piercedPrimary, 0.0);
  return {sums.visitsPrimary / double(rays), sums.piercedPrimary / double(rays), sums.visitsAo / double(aoRays),
          sums.piercedAo / double(aoRays)};
}

void reportMeans(const std::string& what, const MeanCounts& m)
{
  std::printf("  %-28s primary: visits %.4f pierced %.4f   AO: visits %.4f pierced %.4f\n", what.c_str(),
              m.visitsPrimary, m.piercedPrimary, m.visitsAo, m.piercedAo);
}

}  // namespace

TEST(Pierce, ExactCountIsALowerBoundOfEmbreesVisitsRayByRay)
{
  // For AO rays (any hit ends an occlusion query) no such bound holds: their
  // means are printed, not compared.
  for(const std::string& isa : supportedIsas())
    for(const char* scene : {"city", "foliage", "terrain"})
      for(const char* method : {"clusterlib", "random"})
        reportMeans(std::string(scene) + " " + method + " " + isa, checkLowerBound(scene, method, isa));
}

TEST(Pierce, ExactCountIsALowerBoundOnASharedScene)
{
  const std::string path = sharedScenePath("bunny");
  if(path.empty())
    GTEST_SKIP() << "no ../shared/scenes/bunny.glb";
  for(const std::string& isa : supportedIsas())
    for(const char* method : {"clusterlib", "morton"})
      reportMeans(std::string("bunny ") + method + " " + isa, checkLowerBound(path, method, isa));
}

namespace {

// The CPU flags of /proc/cpuinfo's first processor.
std::set<std::string> cpuFlags()
{
  std::ifstream         cpuinfo("/proc/cpuinfo");
  std::set<std::string> flags;
  for(std::string line; std::getline(cpuinfo, line);)
    if(line.rfind("flags", 0) == 0)
    {
      std::istringstream words(line.substr(line.find(':') + 1));
      for(std::string w; words >> w;)
        flags.insert(w);
      break;
    }
  return flags;
}

// The ISAs Embree can be forced to on this CPU, each with the flags it needs
// (Embree's AVX-512 target is Skylake's: F, DQ, CD, BW and VL).
std::vector<std::string> supportedIsas()
{
  const std::set<std::string>                            flags = cpuFlags();
  const std::pair<const char*, std::vector<const char*>> needs[]{
      {"sse4.2", {"sse4_2"}},
      {"avx2", {"avx2", "fma", "bmi2"}},
      {"avx512", {"avx512f", "avx512dq", "avx512cd", "avx512bw", "avx512vl"}}};
  std::vector<std::string> isas;
  for(const auto& [isa, required] : needs)
  {
    bool all = true;
    for(const char* f : required)
      all = all && flags.count(f);
    if(all)
      isas.push_back(isa);
    else
      std::printf("  skipping isa=%s: this CPU lacks its flags\n", isa);
  }
  return isas;
}

// run.json without what may differ between ISAs: times, throughput, memory,
// the environment, the command and settings.embree_config, and Embree's own
// visit counts (the point of the exact ones).
nlohmann::json deterministicFields(const nlohmann::json& v)
{
  if(v.is_array())
  {
    nlohmann::json out = nlohmann::json::array();
    for(const auto& x : v)
      out.push_back(deterministicFields(x));
    return out;
  }
  if(!v.is_object())
    return v;
  nlohmann::json out = nlohmann::json::object();
  for(const auto& [key, x] : v.items())
  {
    bool drop = key.find("seconds") != std::string::npos || key.find("mrays") != std::string::npos ||
                key.find("bytes") != std::string::npos;
    for(const char* k :
        {"environment", "command_line", "version", "primary_ratio", "ao_ratio", "images", "source", "embree_config",
         "visits_per_primary_ray", "visits_per_ao_ray", "spread", "estimators", "load"})
      drop = drop || key == k;
    if(!drop)
      out[key] = deterministicFields(x);
  }
  return out;
}

void expectSameAtEveryIsa(const std::string& scene, const std::string& name)
{
  const std::vector<std::string> isas = supportedIsas();
  if(isas.size() < 2)
    GTEST_SKIP() << "fewer than two of sse4.2, avx2, avx512 on this CPU";
  nlohmann::json reference;
  for(const std::string& isa : isas)
  {
    RunOptions o;
    o.scene        = scene;
    o.triangles    = 20000;
    o.methods      = {"clusterlib", "morton", "random"};
    o.trace        = smallTrace(64);
    o.views        = 3;
    o.images       = false;
    o.embreeConfig = "isa=" + isa;
    o.out          = scratch("isa_" + name + "_" + isa).string();
    ASSERT_NO_THROW(runClusterlab(o));
    std::ifstream in(fs::path(o.out) / "run.json");
    const auto    run = nlohmann::json::parse(in);
    EXPECT_EQ(run["environment"]["embree_isa"], isa);
    EXPECT_EQ(run["settings"]["embree_config"], o.embreeConfig);
    for(const auto& m : run["methods"])
      std::printf("  %-8s isa=%-6s %-10s visits/P %.4f pierced/P %.4f visits/AO %.4f pierced/AO %.4f\n", name.c_str(),
                  isa.c_str(), m["method"].get<std::string>().c_str(), m["visits_per_primary_ray"].get<double>(),
                  m["pierced_per_primary_ray"].get<double>(), m["visits_per_ao_ray"].get<double>(),
                  m["pierced_per_ao_ray"].get<double>());
    const nlohmann::json fields = deterministicFields(run);
    ASSERT_TRUE(fields["methods"][0].contains("pierced_per_primary_ray"));
    if(reference.is_null())
      reference = fields;
    else
      EXPECT_EQ(fields.dump(1), reference.dump(1)) << "isa=" << isa << " against isa=" << isas[0];
  }
}

}  // namespace

TEST(Pierce, SameFieldsAtEveryIsaOnBuiltinScenes)
{
  // city: planar, axis-aligned clusters (boxes that hold the hit on a face);
  // terrain: the scene where a hit-point-based AO ray once flipped a count.
  for(const char* scene : {"city", "terrain"})
    expectSameAtEveryIsa(scene, scene);
}

TEST(Pierce, SameFieldsAtEveryIsaOnASharedScene)
{
  const std::string path = sharedScenePath("bunny");
  if(path.empty())
    GTEST_SKIP() << "no ../shared/scenes/bunny.glb";
  expectSameAtEveryIsa(path, "bunny");
}

TEST(Pierce, EmbreeProbeNamesTheIsaAndSurvivesARefusedConfiguration)
{
  const EmbreeChoice plain = probeEmbree("");
  EXPECT_NE(plain.isa, "unknown");
  EXPECT_NE(plain.kernel.find("Intersector1"), std::string::npos) << plain.kernel;
  // Embree falls back to SSE2 on a name it does not know; the probe says so.
  EXPECT_EQ(probeEmbree("isa=no-such-isa").isa, "sse2");
  // A configuration Embree refuses throws, and standard output is the
  // process's own again afterwards (same file), not the probe's capture.
  struct stat before
  {
  }, after{};
  ASSERT_EQ(fstat(STDOUT_FILENO, &before), 0);
  EXPECT_THROW(probeEmbree("verbose=x"), std::runtime_error);
  ASSERT_EQ(fstat(STDOUT_FILENO, &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino);
  EXPECT_EQ(before.st_dev, after.st_dev);
}

// The timed AO rays are the exact metric's rays: both start from the exact
// hit frame of the flat hit's triangle, so a pixel's timed AO fraction is the
// fraction of its aoEnds that reach the end of the segment unblocked. (With
// frames from Embree's distance and normal, as before, pixels differ.)
TEST(Pierce, TimedAoRaysAreTheExactRays)
{
  for(const char* sceneName : {"city", "foliage"})
  {
    const RunOptions    o     = smallPierceRun(sceneName);
    const PreparedScene scene = prepareScene(o);
    EmbreeDevice        device(0);
    const FlatReference flat      = measureFlat(device, scene, o.trace, false);
    const uint32_t      samples   = o.trace.aoSamples;
    uint64_t            hitPixels = 0, differing = 0;
    for(uint32_t v = 0; v < scene.views.size(); ++v)
      for(size_t p = 0; p < flat.views[v].primary.hits.size(); ++p)
      {
        if(flat.views[v].primary.hits[p].triangle == kNoHit)
          continue;
        ++hitPixels;
        uint32_t open = 0;
        for(uint32_t k = 0; k < samples; ++k)
          open += flat.exact[v].aoEnds[p * samples + k].triangle == kNoHit ? 1 : 0;
        if(flat.views[v].ao[p] != float(open) / float(samples) && ++differing <= 5)
          ADD_FAILURE() << sceneName << " view " << v << " pixel " << p << ": timed AO " << flat.views[v].ao[p]
                        << ", exact rays " << open << "/" << samples;
      }
    EXPECT_GT(hitPixels, 1000u) << sceneName;
    EXPECT_EQ(differing, 0u) << sceneName << ": of " << hitPixels << " hit pixels";
  }
}
