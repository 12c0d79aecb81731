#include "run.hpp"

#include "environment.hpp"
#include "images.hpp"
#include "metrics.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Progress on a terminal, quiet in logs and CI.
void progress(const std::string& message)
{
  static const bool terminal = isatty(STDERR_FILENO) != 0;
  if(terminal)
    std::fprintf(stderr, "\r\033[K  %s", message.c_str());
}
void progressDone()
{
  static const bool terminal = isatty(STDERR_FILENO) != 0;
  if(terminal)
    std::fprintf(stderr, "\r\033[K");
}

std::string timestamp()
{
  const std::time_t now = std::time(nullptr);
  char              s[32];
  std::strftime(s, sizeof(s), "%Y%m%d-%H%M%S", std::localtime(&now));
  return s;
}

struct ViewTotals
{
  double   primarySeconds = 0, aoSeconds = 0;
  uint64_t primaryRays = 0, aoRays = 0;
  double   aoSum    = 0;
  uint64_t aoPixels = 0;

  void add(const TracedView& v)
  {
    primarySeconds += v.times.primarySeconds;
    aoSeconds += v.times.aoSeconds;
    primaryRays += v.times.primaryRays;
    aoRays += v.times.aoRays;
    for(size_t p = 0; p < v.primary.hits.size(); ++p)
      if(v.primary.hits[p].triangle != kNoHit)
        aoSum += v.ao.empty() ? 1.0 : v.ao[p], ++aoPixels;
  }
  double primaryMrays() const { return primarySeconds > 0 ? double(primaryRays) / primarySeconds * 1e-6 : 0.0; }
  double aoMrays() const { return aoSeconds > 0 ? double(aoRays) / aoSeconds * 1e-6 : 0.0; }
  double meanAo() const { return aoPixels ? aoSum / double(aoPixels) : 0.0; }
};

// What view 0 of a method looks like, kept until every method ran so that
// heatmaps share one scale.
struct MethodPictures
{
  std::string           name;
  std::string           caption;
  std::vector<uint32_t> clusterOfPixel;
  std::vector<float>    ao;
  std::vector<float>    visits;  // primary visits per pixel
  std::vector<float>    cycles;
};

json boundsJson(const Bounds& b)
{
  return {{"min", {b.lo[0], b.lo[1], b.lo[2]}}, {"max", {b.hi[0], b.hi[1], b.hi[2]}}};
}

json configJson(const std::string& method, const ClusterSettings& s)
{
  if(method == "flat")
    return json::object();
  json c{{"max_size", s.maxSize}};
  if(method == "clusterlib")
  {
    c["min_size"]                = s.minSize;
    c["cost_underfill"]          = s.underfill;
    c["cost_overlap"]            = s.overlap;
    c["presplit_threshold"]      = s.presplit;
    c["max_vertices"]            = s.maxVertices;
    c["cost_underfill_vertices"] = s.underfillVertices;
    c["adjacency"]               = s.adjacency;
  }
  if(method == "meshopt")
    c["max_vertices"] = s.maxVertices == 0 ? 255 : s.maxVertices;
  if(method == "file")
    c = json::object();
  return c;
}

}  // namespace

LoadedScene loadScene(const std::string& scene, uint32_t triangles)
{
  LoadedScene loaded;
  for(const BuiltinScene& b : builtinScenes())
    if(scene == b.name)
    {
      loaded.name   = b.name;
      loaded.source = "built-in";
      loaded.mesh   = b.make(triangles);
      return loaded;
    }
  if(!fs::exists(scene))
    throw std::runtime_error("no built-in scene or file named '" + scene + "' (clusterlab scenes lists the built-ins)");
  std::string              error;
  std::vector<std::string> warnings;
  if(!loadGltf(scene, loaded.mesh, error, &loaded.cameras, &warnings))
    throw std::runtime_error(error);
  for(const std::string& w : warnings)
    std::fprintf(stderr, "clusterlab: warning: %s\n", w.c_str());
  if(loaded.mesh.triangles.empty())
    throw std::runtime_error(scene + ": no triangles to trace");
  loaded.name   = fs::path(scene).stem().string();
  loaded.source = scene;
  return loaded;
}

std::string runClusterlab(const RunOptions& options)
{
  const auto          runStart      = std::chrono::steady_clock::now();
  LoadedScene         scene         = loadScene(options.scene, options.triangles);
  const TriangleMesh& mesh          = scene.mesh;
  const ClusterItems  items         = triangleItems(mesh);
  const Bounds        bounds        = meshBounds(mesh);
  const uint32_t      triangleCount = uint32_t(mesh.triangles.size());
  std::vector<Camera> views =
      scene.cameras.empty() ? automaticViews(bounds, options.views,
                                             float(options.trace.width) / float(std::max(1u, options.trace.height)))
                            : scene.cameras;
  if(views.size() > options.views)
    views.resize(std::max(1u, options.views));
  const TraceSettings& trace = options.trace;
  if(trace.width == 0 || trace.height == 0)
    throw std::runtime_error("--width and --height must be at least 1");

  const fs::path out =
      options.out.empty() ? fs::path("results/runs") / (scene.name + "-" + timestamp()) : fs::path(options.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if(ec)
    throw std::runtime_error(out.string() + ": cannot create the results folder: " + ec.message());
  if(!options.exportClusters.empty())
  {
    fs::create_directories(options.exportClusters, ec);
    if(ec)
      throw std::runtime_error(options.exportClusters + ": cannot create the folder: " + ec.message());
  }

  EmbreeDevice device(trace.threads);
  progress("building the flat structure");
  FlatStructure flat(device, mesh);
  progress("flat SAH cost");
  const double flatCost = flatSahCost(items);

  // A small untimed trace first: thread start-up and Embree's lazy set-up
  // must not land in the first measured view.
  TraceSettings warmUp = trace;
  warmUp.width = std::min(trace.width, 64u), warmUp.height = std::min(trace.height, 48u), warmUp.pixelTimes = false;
  traceView(flat.target(), views[0], 0, bounds, warmUp);

  std::vector<TracedView> flatViews;
  ViewTotals              flatTotals;
  for(uint32_t v = 0; v < views.size(); ++v)
  {
    progress("tracing view " + std::to_string(v + 1) + "/" + std::to_string(views.size()) + " (flat)");
    flatViews.push_back(traceView(flat.target(), views[v], v, bounds, trace));
    flatTotals.add(flatViews.back());
    if(v == 0 && options.images)
    {
      // Per-pixel times in a pass of their own, so the counter does not slow
      // the measured rays.
      TraceSettings timedTrace = trace;
      timedTrace.pixelTimes    = true;
      flatViews[0].cycles      = traceView(flat.target(), views[0], 0, bounds, timedTrace).cycles;
    }
  }

  json                        methods = json::array();
  std::vector<MethodPictures> pictures;
  std::vector<std::string>    runMethods = options.methods;
  if(!options.clustersFile.empty())
    runMethods = {"file"};
  for(const std::string& method : runMethods)
  {
    json m{{"method", method}, {"config", configJson(method, options.cluster)}};
    m["primary_mrays_flat"] = flatTotals.primaryMrays();
    m["ao_mrays_flat"]      = flatTotals.aoMrays();
    m["build"]              = {{"flat_seconds", flat.stats().seconds}, {"flat_bytes", flat.stats().bytes}};
    m["mean_ao_flat"]       = flatTotals.meanAo();
    if(method == "flat")
    {
      // The reference itself: no clusters, and so no visits.
      for(const char* k : {"cluster_count", "fill", "sa_ratio", "overlap_ratio", "sah_cost_ratio",
                           "visits_per_primary_ray", "visits_per_ao_ray", "clustering_seconds"})
        m[k] = nullptr;
      m["sah_cost_ratio"]          = 1.0;
      m["primary_mrays_two_level"] = flatTotals.primaryMrays();
      m["ao_mrays_two_level"]      = flatTotals.aoMrays();
      m["primary_ratio"]           = 1.0;
      m["ao_ratio"]                = 1.0;
      m["hit_agreement"]           = 1.0;
      m["mean_ao_two_level"]       = flatTotals.meanAo();
      methods.push_back(m);
      continue;
    }
    progress(method + ": clustering");
    double     clusteringSeconds = 0.0;
    Clustering clustering;
    if(method == "file")
    {
      clustering        = readClu(options.clustersFile, triangleCount);
      clustering.method = "file";
      m["source"]       = options.clustersFile;
    }
    else
      clustering = makeClustering(method, mesh, items, options.cluster, true, clusteringSeconds);
    validateClustering(clustering, triangleCount,
                       method == "file" ? 0 : (method == "meshopt" ? 512 : options.cluster.maxSize));
    if(!options.exportClusters.empty())
      writeClu((fs::path(options.exportClusters) / (method + ".clu")).string(), clustering);

    progress(method + ": metrics");
    const ClusterMetrics metrics = clusterMetrics(mesh, items, clustering, options.cluster.maxSize, flatCost);
    progress(method + ": building " + std::to_string(clustering.ranges.size()) + " bottom-level scenes");
    ClusteredStructures structures(device, mesh, clustering, true);

    traceView(structures.twoLevelTarget(), views[0], 0, bounds, warmUp);
    ViewTotals     twoLevelTotals;
    Agreement      twoLevelAgreement, countingAgreement;
    uint64_t       primaryVisits = 0, aoVisits = 0, primaryRays = 0, aoRays = 0;
    MethodPictures picture;
    for(uint32_t v = 0; v < views.size(); ++v)
    {
      progress(method + ": tracing view " + std::to_string(v + 1) + "/" + std::to_string(views.size()));
      TracedView traced = traceView(structures.twoLevelTarget(), views[v], v, bounds, trace);
      twoLevelTotals.add(traced);
      progress(method + ": counting cluster visits, view " + std::to_string(v + 1));
      VisitView       visits = countVisits(structures, views[v], v, bounds, trace);
      const Agreement a      = compareHits(flatViews[v].primary, traced.primary);
      const Agreement b      = compareHits(flatViews[v].primary, visits.primary);
      twoLevelAgreement.rays += a.rays, twoLevelAgreement.agreeing += a.agreeing, twoLevelAgreement.ties += a.ties;
      countingAgreement.rays += b.rays, countingAgreement.agreeing += b.agreeing, countingAgreement.ties += b.ties;
      for(uint32_t x : visits.primaryVisits)
        primaryVisits += x;
      for(uint32_t x : visits.aoVisits)
        aoVisits += x;
      primaryRays += visits.primaryVisits.size();
      aoRays += visits.aoRays;
      if(v == 0 && options.images)
      {
        TraceSettings timedTrace = trace;
        timedTrace.pixelTimes    = true;
        traced.cycles            = traceView(structures.twoLevelTarget(), views[0], 0, bounds, timedTrace).cycles;
        std::vector<uint32_t> clusterOfTriangle(triangleCount);
        for(uint32_t c = 0; c < clustering.ranges.size(); ++c)
          for(uint32_t k = 0; k < clustering.ranges[c].count; ++k)
            clusterOfTriangle[clustering.items[clustering.ranges[c].offset + k]] = c;
        picture.name = method;
        for(const Hit& h : traced.primary.hits)
          picture.clusterOfPixel.push_back(h.triangle == kNoHit ? ~0u : clusterOfTriangle[h.triangle]);
        picture.ao     = traced.ao;
        picture.cycles = traced.cycles;
        picture.visits.assign(visits.primaryVisits.begin(), visits.primaryVisits.end());
      }
    }
    if(twoLevelAgreement.agreeing != twoLevelAgreement.rays || countingAgreement.agreeing != countingAgreement.rays)
      throw std::runtime_error("hit check failed for '" + method + "': two-level agrees with flat on " +
                               std::to_string(twoLevelAgreement.agreeing) + " of " +
                               std::to_string(twoLevelAgreement.rays) + " primary rays, counting on " +
                               std::to_string(countingAgreement.agreeing));

    m["cluster_count"]           = metrics.basic.clusterCount;
    m["clustering_seconds"]      = clusteringSeconds;
    m["size_histogram"]          = metrics.sizeHistogram;
    m["fill"]                    = metrics.basic.fill;
    m["mean_unique_vertices"]    = metrics.meanUniqueVertices;
    m["max_unique_vertices"]     = metrics.maxUniqueVertices;
    m["sa_ratio"]                = metrics.basic.saRatio;
    m["overlap_ratio"]           = metrics.overlapRatio;
    m["sah_cost_ratio"]          = metrics.sahCostRatio;
    m["visits_per_primary_ray"]  = primaryRays ? double(primaryVisits) / double(primaryRays) : 0.0;
    m["visits_per_ao_ray"]       = aoRays ? double(aoVisits) / double(aoRays) : 0.0;
    m["primary_mrays_two_level"] = twoLevelTotals.primaryMrays();
    m["ao_mrays_two_level"]      = twoLevelTotals.aoMrays();
    m["primary_ratio"] =
        flatTotals.primaryMrays() > 0 ? twoLevelTotals.primaryMrays() / flatTotals.primaryMrays() : 0.0;
    m["ao_ratio"]                   = flatTotals.aoMrays() > 0 ? twoLevelTotals.aoMrays() / flatTotals.aoMrays() : 0.0;
    m["hit_agreement"]              = twoLevelAgreement.fraction();
    m["hit_ties"]                   = twoLevelAgreement.ties;
    m["mean_ao_two_level"]          = twoLevelTotals.meanAo();
    m["build"]["bottom_seconds"]    = structures.bottomStats().seconds;
    m["build"]["top_seconds"]       = structures.topStats().seconds;
    m["build"]["two_level_seconds"] = structures.bottomStats().seconds + structures.topStats().seconds;
    m["build"]["bottom_bytes"]      = structures.bottomStats().bytes;
    m["build"]["top_bytes"]         = structures.topStats().bytes;
    m["build"]["counting_top_seconds"] = structures.countingStats().seconds;
    char caption[256];
    std::snprintf(caption, sizeof(caption),
                  "%s\n%u clusters, fill %.2f\nSA ratio %.2f\nvisits/primary %.2f\ntwo-level/flat %.2f", method.c_str(),
                  metrics.basic.clusterCount, metrics.basic.fill, metrics.basic.saRatio,
                  double(m["visits_per_primary_ray"]), double(m["primary_ratio"]));
    picture.caption = caption;
    pictures.push_back(std::move(picture));
    methods.push_back(m);
  }

  // Images of view 0, heatmaps on one scale across methods.
  json imagesJson = json::object();
  if(options.images)
  {
    progress("writing images");
    const uint32_t w = trace.width, h = trace.height;
    // Without AO rays every hit is open.
    if(flatViews[0].ao.empty())
      flatViews[0].ao.assign(size_t(w) * h, 1.0f);
    for(MethodPictures& p : pictures)
      if(p.ao.empty())
        p.ao.assign(size_t(w) * h, 1.0f);
    std::vector<bool> hit(size_t(w) * h);
    for(size_t p = 0; p < hit.size(); ++p)
      hit[p] = flatViews[0].primary.hits[p].triangle != kNoHit;
    writePng((out / "ao.png").string(), aoImage(flatViews[0].ao, hit, w, h));
    imagesJson["ao"] = "ao.png";
    // Shared scales: the 99th percentile over all methods, so that a few
    // outliers (interrupted pixels, grazing rays) do not flatten the maps.
    auto percentile99 = [](std::vector<float> values) {
      if(values.empty())
        return 1.0f;
      std::nth_element(values.begin(), values.begin() + ptrdiff_t(values.size() * 99 / 100), values.end());
      return std::max(1.0f, values[values.size() * 99 / 100]);
    };
    std::vector<float> allVisits, allCycles(flatViews[0].cycles);
    for(const MethodPictures& p : pictures)
    {
      allVisits.insert(allVisits.end(), p.visits.begin(), p.visits.end());
      allCycles.insert(allCycles.end(), p.cycles.begin(), p.cycles.end());
    }
    const float maxVisits = percentile99(std::move(allVisits)), maxCycles = percentile99(std::move(allCycles));
    std::vector<SheetRow> rows;
    rows.push_back({"flat\n(no clusters)",
                    {aoImage(flatViews[0].ao, hit, w, h), Image(w, h + std::max(28u, h / 12), 0.08f),
                     heatmapImage(flatViews[0].cycles, w, h, maxCycles, "trace time (cycles)")}});
    writePng((out / "flat_time.png").string(), rows.back().images[2]);
    writeExr((out / "flat_time.exr").string(), flatViews[0].cycles, w, h);
    for(const MethodPictures& p : pictures)
    {
      const Image clusters = clusterImage(p.clusterOfPixel, p.ao, w, h);
      const Image visits   = heatmapImage(p.visits, w, h, maxVisits, "cluster visits per primary ray");
      const Image cycles   = heatmapImage(p.cycles, w, h, maxCycles, "trace time (cycles)");
      writePng((out / (p.name + "_clusters.png")).string(), clusters);
      writePng((out / (p.name + "_visits.png")).string(), visits);
      writePng((out / (p.name + "_time.png")).string(), cycles);
      writeExr((out / (p.name + "_visits.exr")).string(), p.visits, w, h);
      writeExr((out / (p.name + "_time.exr")).string(), p.cycles, w, h);
      imagesJson[p.name] = {{"clusters", p.name + "_clusters.png"},
                            {"visits", p.name + "_visits.png"},
                            {"time", p.name + "_time.png"},
                            {"visits_exr", p.name + "_visits.exr"},
                            {"time_exr", p.name + "_time.exr"}};
      rows.push_back({p.caption, {clusters, visits, cycles}});
    }
    writePng((out / "comparison.png").string(), comparisonSheet(rows, {"clusters", "cluster visits", "trace time"}));
    imagesJson["comparison"] = "comparison.png";
  }
  progressDone();

  const Environment env = currentEnvironment();
  json              run{{"schema_version", 1},
           {"tool", "clusterlab"},
           {"version", env.version},
           {"command_line", options.commandLine},
           {"environment",
                         {{"cpu", env.cpu},
                          {"hardware_threads", env.hardwareThreads},
                          {"threads", trace.threads},
                          {"embree_version", env.embree},
                          {"compiler", env.compiler},
                          {"git_commit", env.gitCommit}}},
           {"scene",
                         {{"name", scene.name},
                          {"source", scene.source},
                          {"triangles", triangleCount},
                          {"vertices", mesh.positions.size()},
                          {"bounds", boundsJson(bounds)}}},
           {"settings",
                         {{"width", trace.width},
                          {"height", trace.height},
                          {"views", views.size()},
                          {"camera_source", scene.cameras.empty() ? "automatic" : "gltf"},
                          {"ao_samples", trace.aoSamples},
                          {"ao_distance", trace.aoDistance},
                          {"packets", trace.packets}}},
           {"flat",
                         {{"build_seconds", flat.stats().seconds},
                          {"memory_bytes", flat.stats().bytes},
                          {"primary_mrays", flatTotals.primaryMrays()},
                          {"ao_mrays", flatTotals.aoMrays()},
                          {"sah_cost", flatCost},
                          {"mean_ao", flatTotals.meanAo()}}},
           {"methods", methods},
           {"images", imagesJson},
           {"total_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count()}};
  {
    std::ofstream file(out / "run.json");
    file << run.dump(2) << "\n";
    if(!file)
      throw std::runtime_error((out / "run.json").string() + ": cannot write");
  }

  // The table, on the terminal and in summary.txt.
  std::string table;
  char        line[512];
  std::snprintf(line, sizeof(line), "clusterlab: %s (%u triangles), %ux%u, %zu view(s), %u AO rays per hit\n",
                scene.name.c_str(), triangleCount, trace.width, trace.height, views.size(), trace.aoSamples);
  table += line;
  std::snprintf(line, sizeof(line), "%-11s %9s %6s %8s %8s %9s %9s %9s %9s\n", "method", "clusters", "fill", "SA-ratio",
                "SAH/flat", "visits/P", "visits/AO", "P 2L/flat", "AO 2L/flat");
  table += line;
  for(const json& m : methods)
  {
    auto value = [&](const char* key, const char* format) {
      char s[32];
      if(m[key].is_null())
        return std::string("-");
      std::snprintf(s, sizeof(s), format, m[key].get<double>());
      return std::string(s);
    };
    std::snprintf(line, sizeof(line), "%-11s %9s %6s %8s %8s %9s %9s %9s %9s\n", m["method"].get<std::string>().c_str(),
                  value("cluster_count", "%.0f").c_str(), value("fill", "%.3f").c_str(),
                  value("sa_ratio", "%.3f").c_str(), value("sah_cost_ratio", "%.3f").c_str(),
                  value("visits_per_primary_ray", "%.3f").c_str(), value("visits_per_ao_ray", "%.3f").c_str(),
                  value("primary_ratio", "%.3f").c_str(), value("ao_ratio", "%.3f").c_str());
    table += line;
  }
  std::snprintf(line, sizeof(line), "flat: %.2f M primary rays/s, %.2f M AO rays/s; total %.1f s\n",
                flatTotals.primaryMrays(), flatTotals.aoMrays(), double(run["total_seconds"]));
  table += line;
  std::fputs(table.c_str(), stdout);
  std::ofstream(out / "summary.txt") << table << "command: " << options.commandLine << "\n";
  return out.string();
}

}  // namespace clusterlab
