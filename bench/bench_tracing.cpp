// Traversal and structure-build benchmarks, on the code the harness runs.
//
//   HarnessOverhead: flat-BVH primary rays through the harness (traceView)
//     against a minimal loop over the same rays written directly against
//     Embree, alternating in one run; counter harness_over_direct is their
//     throughput ratio. HarnessPrimary and DirectPrimary time each alone.
//   FlatBuild, TwoLevelBuild: the flat build of a mesh and the two-level
//     build of the same triangles in about 10,000 clusters (bottom levels in
//     parallel; counters bottom_s and top_s).
//   Traversal/flat|two_level: primary and AO rays (4 per hit) through the
//     flat structure and through the two-level one of clusterlib's clusters
//     at [32,128]; counters primary_Mrays_per_s, ao_Mrays_per_s and, for
//     two-level, Embree's cluster visits per primary and per AO ray
//     (visits_per_primary_ray, visits_per_ao_ray; counted once, untimed).
// Arguments: --triangles=N (default 1000000), --size=W (image width, 4:3).
#include "base/timing.hpp"
#include "bench_flags.hpp"
#include "cluster/methods.hpp"
#include "trace/ray_queries.hpp"
#include "trace/tracing.hpp"
#include "trace/views.hpp"

#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>

using namespace clusterlab;

namespace {

uint32_t g_triangles = 1'000'000;
uint32_t g_width     = 1024;

struct Fixture
{
  TriangleMesh                   mesh;
  Bounds                         bounds;
  Camera                         camera;
  std::unique_ptr<EmbreeDevice>  device;
  std::unique_ptr<FlatStructure> flat;
};

Fixture& fixture()
{
  static Fixture f = [] {
    Fixture x;
    x.mesh   = makeTerrain(g_triangles);
    x.bounds = meshBounds(x.mesh);
    x.camera = automaticViews(x.bounds, 1)[0];
    x.device = std::make_unique<EmbreeDevice>(0);
    x.flat   = std::make_unique<FlatStructure>(*x.device, x.mesh);
    return x;
  }();
  return f;
}

TraceSettings primaryOnly()
{
  TraceSettings s;
  s.width     = g_width;
  s.height    = g_width * 3 / 4;
  s.aoSamples = 0;
  return s;
}

void HarnessPrimary(benchmark::State& state)
{
  Fixture&            f = fixture();
  const TraceSettings s = primaryOnly();
  TracedView          v;
  for(auto _ : state)
  {
    traceView(f.flat->target(), f.camera, 0, f.bounds, s, v);
    benchmark::DoNotOptimize(v.primary.hits.data());
  }
  state.counters["Mrays_per_s"] =
      benchmark::Counter(double(s.width) * s.height * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

// The same rays, the same tiles, straight to rtcIntersect1.
void directTrace(Fixture& f, const TraceSettings& s, std::vector<float>& t)
{
  {
    const uint32_t   tilesX = (s.width + 15) / 16, tilesY = (s.height + 15) / 16;
    const CameraRays rays(f.camera, s.width, s.height);
    tbb::parallel_for(uint32_t(0), tilesX * tilesY, [&](uint32_t tile) {
      const uint32_t      x0 = (tile % tilesX) * 16, y0 = (tile / tilesX) * 16;
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      for(uint32_t y = y0; y < std::min(s.height, y0 + 16); ++y)
        for(uint32_t x = x0; x < std::min(s.width, x0 + 16); ++x)
        {
          float d[3];
          rays.direction(x, y, d);
          RTCRayHit rh{};
          rh.ray.org_x = f.camera.position[0], rh.ray.org_y = f.camera.position[1], rh.ray.org_z = f.camera.position[2];
          rh.ray.dir_x = d[0], rh.ray.dir_y = d[1], rh.ray.dir_z = d[2];
          rh.ray.tfar   = kHuge;
          rh.ray.mask   = 0xffffffffu;
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(f.flat->scene(), &context, &rh);
          t[size_t(y) * s.width + x] = rh.ray.tfar;
        }
    });
    benchmark::DoNotOptimize(t.data());
  }
}

void DirectPrimary(benchmark::State& state)
{
  Fixture&            f = fixture();
  const TraceSettings s = primaryOnly();
  std::vector<float>  t(size_t(s.width) * s.height);
  for(auto _ : state)
    directTrace(f, s, t);
  state.counters["Mrays_per_s"] =
      benchmark::Counter(double(s.width) * s.height * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

// Both loops alternately in every iteration, so that the machine's drift hits
// both alike: harness_over_direct is the harness's throughput over the
// direct loop's, measured in one run.
void HarnessOverhead(benchmark::State& state)
{
  Fixture&            f = fixture();
  const TraceSettings s = primaryOnly();
  std::vector<float>  t(size_t(s.width) * s.height);
  TracedView          v;
  double              harnessSeconds = 0, directSeconds = 0;
  bool                harnessFirst = true;  // alternated, so neither always runs on warm caches
  for(auto _ : state)
  {
    for(int pass = 0; pass < 2; ++pass)
    {
      const bool harness = (pass == 0) == harnessFirst;
      const auto start   = std::chrono::steady_clock::now();
      if(harness)
        traceView(f.flat->target(), f.camera, 0, f.bounds, s, v);
      else
        directTrace(f, s, t);
      (harness ? harnessSeconds : directSeconds) += secondsSince(start);
    }
    harnessFirst = !harnessFirst;
  }
  state.counters["harness_over_direct"] = directSeconds / harnessSeconds;
}

void FlatBuild(benchmark::State& state)
{
  Fixture& f = fixture();
  for(auto _ : state)
  {
    FlatStructure flat(*f.device, f.mesh);
    benchmark::DoNotOptimize(flat.scene());
  }
  state.counters["triangles"] = double(f.mesh.triangles.size());
}

void TwoLevelBuild(benchmark::State& state)
{
  Fixture&           f     = fixture();
  const ClusterItems items = triangleItems(f.mesh);
  ClusterSettings    settings;
  settings.maxSize = settings.minSize = uint32_t(f.mesh.triangles.size() / 10000);
  double     seconds                  = 0;
  const auto clustering =
      std::make_shared<const Clustering>(makeClustering("clusterlib", f.mesh, items, settings, true, seconds));
  for(auto _ : state)
  {
    ClusteredStructures s(*f.device, f.mesh, clustering, true);
    benchmark::DoNotOptimize(s.twoLevel());
    state.counters["bottom_s"] = s.bottomStats().seconds;
    state.counters["top_s"]    = s.topStats().seconds;
  }
  state.counters["clusters"] = double(clustering->ranges.size());
}

// The two-level structure of clusterlib's clusters at [32,128], made once.
const ClusteredStructures& clusteredFixture()
{
  static const std::unique_ptr<ClusteredStructures> structures = [] {
    Fixture&           f          = fixture();
    const ClusterItems items      = triangleItems(f.mesh);
    double             seconds    = 0;
    auto               clustering = std::make_shared<const Clustering>(
        makeClustering("clusterlib", f.mesh, items, ClusterSettings{}, true, seconds));
    return std::make_unique<ClusteredStructures>(*f.device, f.mesh, clustering, true);
  }();
  return *structures;
}

// state.range(0): 0 flat, 1 two-level.
void Traversal(benchmark::State& state)
{
  Fixture&      f          = fixture();
  const bool    twoLevel   = state.range(0) == 1;
  TraceSettings s          = primaryOnly();
  s.aoSamples              = 4;
  const TraceTarget target = twoLevel ? clusteredFixture().twoLevelTarget() : f.flat->target();
  TracedView        v;
  TraceTimes        total;
  for(auto _ : state)
  {
    traceView(target, f.camera, 0, f.bounds, s, v);
    total.primarySeconds += v.times.primarySeconds, total.aoSeconds += v.times.aoSeconds;
    total.primaryRays += v.times.primaryRays, total.aoRays += v.times.aoRays;
  }
  state.counters["primary_Mrays_per_s"] = double(total.primaryRays) / total.primarySeconds * 1e-6;
  state.counters["ao_Mrays_per_s"]      = double(total.aoRays) / total.aoSeconds * 1e-6;
  if(twoLevel)
  {
    const VisitView visits  = countVisits(clusteredFixture(), f.camera, 0, f.bounds, s);
    uint64_t        primary = 0, ao = 0;
    for(uint32_t x : visits.primaryVisits)
      primary += x;
    for(uint32_t x : visits.aoVisits)
      ao += x;
    state.counters["visits_per_primary_ray"] = double(primary) / double(visits.primaryVisits.size());
    state.counters["visits_per_ao_ray"]      = visits.aoRays ? double(ao) / double(visits.aoRays) : 0.0;
  }
}

}  // namespace

BENCHMARK(HarnessOverhead)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(4.0);
BENCHMARK(HarnessPrimary)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(DirectPrimary)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(FlatBuild)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(TwoLevelBuild)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(Traversal)->ArgName("two_level")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

int main(int argc, char** argv)
{
  std::string triangles = std::to_string(g_triangles), width = std::to_string(g_width);
  if(!bench::parseFlags(argc, argv, {{"--triangles=", &triangles}, {"--size=", &width}}))
    return 2;
  g_triangles = uint32_t(std::strtoul(triangles.c_str(), nullptr, 10));
  g_width     = uint32_t(std::strtoul(width.c_str(), nullptr, 10));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
