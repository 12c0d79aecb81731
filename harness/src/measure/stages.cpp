#include "measure/stages.hpp"

#include "base/interrupt.hpp"
#include "base/progress.hpp"
#include "base/thread_limit.hpp"
#include "cluster/clu_file.hpp"
#include "cluster/cluster_table.hpp"
#include "measure/timing_protocol.hpp"
#include "trace/ray_queries.hpp"
#include "trace/structures.hpp"
#include "trace/traceable_scene.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;

// A small untimed trace first: thread start-up and Embree's lazy set-up
// must not land in the first measured view.
void warmUp(const TraceTarget& target, const PreparedScene& scene, const TraceSettings& trace)
{
  TraceSettings small = trace;
  small.width = std::min(trace.width, 64u), small.height = std::min(trace.height, 48u), small.pixelTimes = false;
  traceView(target, scene.views[0], 0, scene.bounds, small);
}

// Per-pixel times in a pass of their own, so the counter does not slow the
// measured rays.
std::vector<float> pixelTimes(const TraceTarget& target, const PreparedScene& scene, const TraceSettings& trace,
                              uint32_t view)
{
  TraceSettings timed = trace;
  timed.pixelTimes    = true;
  return traceView(target, scene.views[view], view, scene.bounds, timed).cycles;
}

void addAgreement(Agreement& total, const Agreement& a)
{
  total.rays += a.rays, total.agreeing += a.agreeing, total.ties += a.ties, total.edgeCracks += a.edgeCracks;
}

// Every view of a method traced through the two-level structure (timed) and
// the counting one (visits), with the agreement of both with flat.
struct MethodTraces
{
  RayTotals                     totals;
  Agreement                     twoLevel, counting;
  uint64_t                      primaryVisits = 0, aoVisits = 0, primaryRays = 0, aoRays = 0;
  uint64_t                      primaryPierced = 0, aoPierced = 0;
  TraversalCounts               primaryCost, aoCost;
  ClusterRayCounts              perCluster;
  std::optional<MethodPictures> pictures;
};

uint64_t sum(const std::vector<uint32_t>& values)
{
  uint64_t total = 0;
  for(uint32_t x : values)
    total += x;
  return total;
}

double perRay(uint64_t total, uint64_t rays)
{
  return rays ? double(total) / double(rays) : 0.0;
}

// Per pixel the mean of an AO count over the pixel's AO rays.
std::vector<float> perAoRay(const std::vector<uint32_t>& sums, uint32_t aoSamples)
{
  std::vector<float> mean(sums.size(), 0.0f);
  if(aoSamples > 0)
    for(size_t p = 0; p < sums.size(); ++p)
      mean[p] = float(sums[p]) / float(aoSamples);
  return mean;
}

// `cluster`: each triangle's cluster, as traceMethod made it for the pierce counts.
ViewPictures viewPictures(const ClusteredStructures& structures, const std::vector<uint32_t>& cluster,
                          const PreparedScene& scene, const TraceSettings& trace, uint32_t view,
                          const TracedView& traced, const VisitView& visits, const PiercedView& pierced)
{
  ViewPictures picture;
  for(const Hit& h : traced.primary.hits)
    picture.clusterOfPixel.push_back(h.triangle == kNoHit ? ~0u : cluster[h.triangle]);
  picture.ao     = traced.ao;
  picture.cycles = pixelTimes(structures.twoLevelTarget(), scene, trace, view);
  picture.visits.assign(visits.primaryVisits.begin(), visits.primaryVisits.end());
  picture.pierced.assign(pierced.primary.begin(), pierced.primary.end());
  picture.aoVisits  = perAoRay(visits.aoVisits, trace.aoSamples);
  picture.aoPierced = perAoRay(pierced.ao, trace.aoSamples);
  return picture;
}

// The timed repeats of one method (timing_protocol.hpp). The two-level
// structure's first pass over every view is kept: the hit check, the AO
// mean and the pictures read it.
struct TimedRepeats
{
  TimedSamples            samples;
  std::vector<TracedView> firstPass;
  RayTotals               firstTotals;
};

// The repeats' rule: `repeats` at least; with --repeat-until on, more until
// the default estimator's intervals of both ray kinds are narrow enough, at
// most maxRepeats and repeatSeconds.
struct RepeatRule
{
  uint32_t repeats = 1, maxRepeats = 1;
  double   until = 0.0, seconds = 0.0;
};

RepeatRule repeatRule(const RunOptions& o)
{
  if(o.repeatUntil <= 0)
    return {o.repeats, o.repeats, 0.0, 0.0};
  return {o.repeats, std::max(o.repeats, o.maxRepeats), o.repeatUntil, o.repeatSeconds};
}

TimedRepeats timeRepeats(const TraceTarget& flat, const TraceTarget& twoLevel, const PreparedScene& scene,
                         const std::string& name, const TraceSettings& trace, const RepeatRule& rule)
{
  warmUp(flat, scene, trace);
  warmUp(twoLevel, scene, trace);
  TimedRepeats  out;
  TimedSamples& s = out.samples;
  s.loadBefore    = currentLoad();
  out.firstPass.resize(scene.views.size());
  TracedView        scratch;
  const auto        start  = std::chrono::steady_clock::now();
  const std::string of     = rule.until > 0 ? " (at most " + std::to_string(rule.maxRepeats) +
                                              ", until the intervals "
                                                  "are narrow enough)"
                                            : "/" + std::to_string(rule.repeats);
  const auto        trace1 = [&](uint32_t target, uint32_t r) {
    checkInterrupt();
    const bool isFlat = target == 0;
    progress(name + ": timing repeat " + std::to_string(r + 1) + of + (isFlat ? ", flat" : ", two-level"));
    RayTotals    totals;
    TimedPasses& primary = isFlat ? s.primaryFlat : s.primaryTwoLevel;
    TimedPasses& ao      = isFlat ? s.aoFlat : s.aoTwoLevel;
    for(TimedPasses* p : {&primary, &ao})
      p->tileWall.emplace_back(), p->tileCpu.emplace_back();
    for(uint32_t v = 0; v < scene.views.size(); ++v)
    {
      TracedView& view = !isFlat && r == 0 ? out.firstPass[v] : scratch;
      traceView(isFlat ? flat : twoLevel, scene.views[v], v, scene.bounds, trace, view);
      totals.add(view);
      const auto append = [](std::vector<double>& to, const std::vector<double>& from) {
        to.insert(to.end(), from.begin(), from.end());
      };
      append(primary.tileWall.back(), view.times.primaryTiles.wall);
      append(primary.tileCpu.back(), view.times.primaryTiles.cpu);
      append(ao.tileWall.back(), view.times.aoTiles.wall);
      append(ao.tileCpu.back(), view.times.aoTiles.cpu);
    }
    primary.rays.push_back(double(totals.primaryRays));
    primary.wallSeconds.push_back(totals.primarySeconds);
    ao.rays.push_back(double(totals.aoRays));
    ao.wallSeconds.push_back(totals.aoSeconds);
    (isFlat ? s.primaryMraysFlat : s.primaryMraysTwoLevel).push_back(totals.primaryMrays());
    (isFlat ? s.aoMraysFlat : s.aoMraysTwoLevel).push_back(totals.aoMrays());
    if(!isFlat && r == 0)
      out.firstTotals = totals;
  };
  const auto enough = [&](uint32_t made) {
    if(made < rule.repeats)
      return false;
    if(rule.until <= 0)
      return true;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return seconds >= rule.seconds ||
           (intervalWithin(kDefaultTimingEstimator, s.primaryFlat, s.primaryTwoLevel, rule.until) &&
            intervalWithin(kDefaultTimingEstimator, s.aoFlat, s.aoTwoLevel, rule.until));
  };
  const uint32_t repeats = forEachTimedTraceUntil(2, rule.maxRepeats, trace1, enough);
  s.loadAfter            = currentLoad();
  for(uint32_t r = 0; r < repeats; ++r)
  {
    s.primaryRatio.push_back(throughputRatio(s.primaryMraysTwoLevel[r], s.primaryMraysFlat[r]));
    s.aoRatio.push_back(throughputRatio(s.aoMraysTwoLevel[r], s.aoMraysFlat[r]));
  }
  return out;
}

// The deterministic counts of every view (visits, pierced boxes) and the hit
// checks, from the timed repeats' first pass.
MethodTraces traceMethod(const ClusteredStructures& structures, const PierceStructure& pierce,
                         const TwoLevelReference& costReference, const PreparedScene& scene, const FlatReference& flat,
                         const std::string& name, const TraceSettings& trace, bool pictures, const TimedRepeats& timed)
{
  MethodTraces   result;
  const uint32_t viewCount = uint32_t(scene.views.size());
  result.totals            = timed.firstTotals;
  result.perCluster        = ClusterRayCounts(structures.clustering().ranges.size());
  for(uint32_t v = 0; v < viewCount; ++v)
  {
    checkInterrupt();
    const TracedView& traced = timed.firstPass[v];
    progress(name + ": counting cluster visits, view " + std::to_string(v + 1) + "/" + std::to_string(viewCount));
    const VisitView visits = countVisits(structures, scene.views[v], v, scene.bounds, trace, &result.perCluster);
    // A millionth of the scene's diagonal: a few float steps of its
    // coordinates, far below a pixel's footprint.
    const EdgeTest onEdge = primaryEdgeTest(scene.loaded.mesh, scene.views[v], trace.width, trace.height,
                                            1e-6 * double(scene.bounds.diagonal()));
    addAgreement(result.twoLevel, compareHits(flat.views[v].primary, traced.primary, onEdge));
    addAgreement(result.counting, compareHits(flat.views[v].primary, visits.primary, onEdge));
    progress(name + ": counting pierced cluster boxes and the traversal cost, view " + std::to_string(v + 1));
    const ClusteredView exact   = countClusteredView(pierce, costReference, flat.views[v].primary, flat.exact[v],
                                                     scene.bounds, trace, &result.perCluster);
    const PiercedView&  pierced = exact.pierced;
    result.primaryCost.add(exact.cost.primary);
    result.aoCost.add(exact.cost.ao);
    result.primaryVisits += sum(visits.primaryVisits);
    result.aoVisits += sum(visits.aoVisits);
    result.primaryPierced += sum(pierced.primary);
    result.aoPierced += sum(pierced.ao);
    result.primaryRays += visits.primaryVisits.size();
    result.aoRays += visits.aoRays;
    if(pictures)
    {
      if(!result.pictures)
        result.pictures.emplace();
      result.pictures->views.push_back(
          viewPictures(structures, costReference.clusterOfTriangle, scene, trace, v, traced, visits, pierced));
    }
  }
  if(!result.twoLevel.consistent() || !result.counting.consistent())
    throw std::runtime_error("hit check failed for '" + name + "': two-level agrees with flat on " +
                             std::to_string(result.twoLevel.agreeing) + " of " + std::to_string(result.twoLevel.rays) +
                             " primary rays (" + std::to_string(result.twoLevel.edgeCracks) +
                             " more through edge cracks), counting on " + std::to_string(result.counting.agreeing) +
                             " (" + std::to_string(result.counting.edgeCracks) + ")");
  return result;
}

}  // namespace

PreparedScene prepareScene(const RunOptions& options)
{
  PreparedScene scene;
  scene.loaded = loadScene(options.scene, options.triangles);
  checkInterrupt();
  scene.items              = triangleItems(scene.loaded.mesh);
  TraceableScene traceable = traceableScene(scene.loaded, options.viewRequest());
  scene.bounds             = traceable.bounds;
  scene.views              = std::move(traceable.views);
  scene.cameraSource       = std::move(traceable.cameraSource);
  for(std::string& note : traceable.notes)
    scene.loaded.warnings.push_back(std::move(note));
  return scene;
}

FlatReference measureFlat(EmbreeDevice& device, const PreparedScene& scene, const TraceSettings& trace, bool pictures)
{
  progress("building the flat structure");
  const auto    shared    = std::make_shared<const FlatStructure>(device, scene.loaded.mesh);
  const auto&   structure = *shared;
  FlatReference flat;
  flat.structure     = shared;
  flat.figures.build = structure.stats();
  progress("flat SAH cost");
  flat.figures.sahCost = flatSahCost(scene.items);
  progress("flat reference BVH");
  const ReferenceBvh costBvh = flatReferenceBvh(scene.items.boxes);
  warmUp(structure.target(), scene, trace);
  for(uint32_t v = 0; v < scene.views.size(); ++v)
  {
    checkInterrupt();
    progress("tracing view " + std::to_string(v + 1) + "/" + std::to_string(scene.views.size()) + " (flat)");
    flat.views.push_back(traceView(structure.target(), scene.views[v], v, scene.bounds, trace));
    flat.figures.totals.add(flat.views.back());
    progress("exact frames and AO ray ends, view " + std::to_string(v + 1) + " (flat)");
    flat.exact.push_back(
        flatView(structure, scene.loaded.mesh, scene.views[v], v, scene.bounds, trace, flat.views[v].primary));
    progress("counting the traversal cost, view " + std::to_string(v + 1) + " (flat)");
    const ViewCost cost = countFlatCost(costBvh, flat.views[v].primary, flat.exact[v], scene.bounds, trace);
    flat.figures.primaryCost.add(cost.primary);
    flat.figures.aoCost.add(cost.ao);
    if(pictures)
      flat.views[v].cycles = pixelTimes(structure.target(), scene, trace, v);
  }
  return flat;
}

MethodResult measureMethod(EmbreeDevice& device, const PreparedScene& scene, const FlatReference& flat,
                           const ClusteringMethod& method, const RunOptions& options, const NamedClusters* file)
{
  if(method.readsClusters && file == nullptr)
    throw std::logic_error("measureMethod: a clustering read from a file needs the file");
  const std::string name = method.readsClusters ? file->name : method.name;
  MethodResult      result;
  result.method   = name;
  result.config   = method.config(options.cluster);
  result.twoLevel = flat.figures.totals;
  if(method.make == nullptr)
    return result;  // flat, the reference itself: no clusters, and so no visits
  const std::string noFile;
  if(method.readsClusters)
  {
    result.source = file->path;
    result.config = {{"clusters_hash", cluFileHash(file->path)}};
  }
  const TriangleMesh& mesh = scene.loaded.mesh;
  progress(name + ": clustering");
  ClusterFigures    figures;
  const MethodInput input{mesh, scene.items, options.cluster, method.readsClusters ? file->path : noFile, true};
  Clustering        clustering = makeClustering(method, input, figures.clusteringSeconds);
  result.timing.clusteringSeconds.push_back(figures.clusteringSeconds);
  for(uint32_t r = 1; r < options.repeats; ++r)
  {
    // Only timed: the clustering is deterministic (test_determinism).
    checkInterrupt();
    progress(name + ": clustering, repeat " + std::to_string(r + 1) + "/" + std::to_string(options.repeats));
    double seconds = 0.0;
    makeClustering(method, input, seconds);
    result.timing.clusteringSeconds.push_back(seconds);
  }
  figures.clusteringSeconds = spreadOf(result.timing.clusteringSeconds).median;
  validateClustering(clustering, scene.triangleCount(), method.limits(options.cluster).triangles);
  checkInterrupt();  // before the builds, the longest steps without a safe point
  if(!options.exportClusters.empty())
    writeClu((fs::path(options.exportClusters) / (name + ".clu")).string(), clustering);
  progress(name + ": metrics");
  figures.metrics = clusterMetrics(mesh, scene.items, clustering, options.cluster.maxSize, flat.figures.sahCost);
  progress(name + ": building " + std::to_string(clustering.ranges.size()) + " bottom-level scenes");
  const ClusteredStructures structures(device, mesh, std::make_shared<const Clustering>(std::move(clustering)), true);
  const std::vector<nvcluster_AABB> boxes = clusterBoxes(scene.items, structures.clustering());
  const PierceStructure             pierce(device, boxes);
  progress(name + ": reference BVHs of the two levels");
  const TwoLevelReference costReference =
      twoLevelReference(scene.items.boxes, boxes, structures.clustering().ranges, structures.clustering().items);
  TimedRepeats timed = timeRepeats(flat.structure->target(), structures.twoLevelTarget(), scene, name, options.trace,
                                   repeatRule(options));
  MethodTraces traces =
      traceMethod(structures, pierce, costReference, scene, flat, name, options.trace, options.images, timed);
  figures.primaryCost             = traces.primaryCost;
  figures.aoCost                  = traces.aoCost;
  timed.samples.clusteringSeconds = std::move(result.timing.clusteringSeconds);
  result.timing                   = std::move(timed.samples);
  figures.visitsPerPrimaryRay     = perRay(traces.primaryVisits, traces.primaryRays);
  figures.visitsPerAoRay          = perRay(traces.aoVisits, traces.aoRays);
  figures.piercedPerPrimaryRay    = perRay(traces.primaryPierced, traces.primaryRays);
  figures.piercedPerAoRay         = perRay(traces.aoPierced, traces.aoRays);
  figures.agreement               = traces.twoLevel;
  figures.bottom                  = structures.bottomStats();
  figures.top                     = structures.topStats();
  figures.countingTop             = structures.countingStats();
  result.twoLevel                 = traces.totals;
  result.clusters                 = std::move(figures);
  result.pictures                 = std::move(traces.pictures);
  ClusterTable& table             = result.clusterTable;
  for(const nvcluster_Range& r : structures.clustering().ranges)
    table.triangles.push_back(r.count);
  table.vertices = result.clusters->metrics.uniqueVertices;
  table.boxes    = boxes;
  table.rays     = std::move(traces.perCluster);
  return result;
}

RunRecord assembleRecord(const RunOptions& options, const PreparedScene& scene, const FlatReference& flat,
                         std::vector<MethodResult> methods)
{
  RunRecord r;
  r.commandLine    = options.commandLine;
  r.environment    = currentEnvironment(options.embreeConfig);
  r.embreeConfig   = options.embreeConfig;
  r.trace          = options.trace;
  r.repeats        = options.repeats;
  r.repeatUntil    = options.repeatUntil;
  r.maxRepeats     = options.maxRepeats;
  r.repeatSeconds  = options.repeatSeconds;
  r.upAxis         = upAxisName(options.up);
  r.threads        = usedThreads();
  r.sceneName      = scene.loaded.name;
  r.sceneSource    = scene.loaded.source;
  r.cameraSource   = scene.cameraSource;
  r.triangles      = scene.triangleCount();
  r.triangleBudget = scene.loaded.source == "built-in" ? options.triangles : 0;
  r.vertices       = scene.loaded.mesh.positions.size();
  r.views          = scene.views.size();
  r.cameras        = scene.views;
  for(const TracedView& view : flat.views)
  {
    const auto hits = std::count_if(view.primary.hits.begin(), view.primary.hits.end(),
                                    [](const Hit& h) { return h.triangle != kNoHit; });
    r.hitFractions.push_back(view.primary.hits.empty() ? 0.0 : double(hits) / double(view.primary.hits.size()));
  }
  r.bounds  = scene.bounds;
  r.flat    = flat.figures;
  r.methods = std::move(methods);
  return r;
}

}  // namespace clusterlab
