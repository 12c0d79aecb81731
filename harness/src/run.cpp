#include "run.hpp"

#include "interrupt.hpp"
#include "pictures.hpp"
#include "report.hpp"
#include "results_folder.hpp"
#include "timing.hpp"
#include "traceable_scene.hpp"

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace clusterlab {
namespace {

namespace fs = std::filesystem;

// Progress on a terminal, quiet in logs and CI.
bool onTerminal()
{
  static const bool terminal = isatty(STDERR_FILENO) != 0;
  return terminal;
}
std::string& progressPrefix()
{
  static std::string prefix;
  return prefix;
}
void progress(const std::string& message)
{
  if(onTerminal())
    std::fprintf(stderr, "\r\033[K  %s%s", progressPrefix().c_str(), message.c_str());
}
void progressDone()
{
  if(onTerminal())
    std::fprintf(stderr, "\r\033[K");
}

// Throws "OPTION must be LO to HI (got VALUE)" unless lo <= value <= hi;
// NaN is outside every range.
template <class T> void requireRange(const char* option, T value, T lo, T hi)
{
  if(value >= lo && value <= hi)
    return;
  std::ostringstream message;
  message << option << " must be " << lo << " to " << hi << " (got " << value << ")";
  throw std::runtime_error(message.str());
}

template <class T> void requireAtLeast(const char* option, T value, T lo)
{
  if(value >= lo)
    return;
  std::ostringstream message;
  message << option << " must be at least " << lo << " (got " << value << ")";
  throw std::runtime_error(message.str());
}

// Embree's configuration syntax: KEY=VALUE tokens apart by commas or spaces.
// The thread count is --threads's (the run records it), so the string may
// not set it.
void checkEmbreeConfig(const std::string& config)
{
  if(config.size() > limits::kMaxEmbreeConfig)
    throw std::runtime_error("--embree-config is longer than " + std::to_string(limits::kMaxEmbreeConfig) +
                             " characters");
  std::string token;
  for(size_t k = 0; k <= config.size(); ++k)
  {
    const char c = k < config.size() ? config[k] : ',';
    if(c != ',' && c != ' ')
    {
      if(!std::isprint(static_cast<unsigned char>(c)))
        throw std::runtime_error("--embree-config holds a control character");
      token += c;
      continue;
    }
    const size_t equals = token.find('=');
    if(!token.empty() && (equals == 0 || equals == std::string::npos))
      throw std::runtime_error("--embree-config: '" + token + "' is not KEY=VALUE");
    if(token.substr(0, equals) == "threads")
      throw std::runtime_error("--embree-config may not set threads (use --threads)");
    token.clear();
  }
}

std::string gigabytes(uint64_t bytes)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f GB", double(bytes) / 1e9);
  return text;
}

const BuiltinScene* findBuiltinScene(const std::string& scene)
{
  for(const BuiltinScene& b : builtinScenes())
    if(scene == b.name)
      return &b;
  return nullptr;
}

bool isBuiltinScene(const std::string& scene)
{
  return findBuiltinScene(scene) != nullptr;
}

// The export folder, when it exists already, must take files.
void checkExportFolder(const std::string& folder)
{
  std::error_code ec;
  if(folder.empty() || !fs::exists(folder, ec))
    return;
  if(!fs::is_directory(folder, ec))
    throw std::runtime_error("--export-clusters " + folder + ": exists and is not a folder");
  if(::access(folder.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error("--export-clusters " + folder + ": the folder is not writable");
}

// The scene's name as loadScene gives it, before loading: the default
// results folder is named after it.
std::string sceneNameOf(const std::string& scene)
{
  return isBuiltinScene(scene) ? scene : fs::path(scene).stem().string();
}

// The export folder exists when this returns.
void prepareExportFolder(const RunOptions& options)
{
  if(options.exportClusters.empty())
    return;
  std::error_code ec;
  fs::create_directories(options.exportClusters, ec);
  if(ec)
    throw std::runtime_error(options.exportClusters + ": cannot create the folder: " + ec.message());
}

// Clears the progress line however the run ends.
struct ProgressLine
{
  ~ProgressLine() { progressDone(); }
};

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
std::vector<float> pixelTimes(const TraceTarget& target, const PreparedScene& scene, const TraceSettings& trace)
{
  TraceSettings timed = trace;
  timed.pixelTimes    = true;
  return traceView(target, scene.views[0], 0, scene.bounds, timed).cycles;
}

void addAgreement(Agreement& total, const Agreement& a)
{
  total.rays += a.rays, total.agreeing += a.agreeing, total.ties += a.ties;
}

// Every view of a method traced through the two-level structure (timed) and
// the counting one (visits), with the agreement of both with flat.
struct MethodTraces
{
  RayTotals                     totals;
  Agreement                     twoLevel, counting;
  uint64_t                      primaryVisits = 0, aoVisits = 0, primaryRays = 0, aoRays = 0;
  uint64_t                      primaryPierced = 0, aoPierced = 0;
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

// `cluster`: each triangle's cluster, as traceMethod made it for the pierce counts.
MethodPictures methodPictures(const ClusteredStructures& structures, const std::vector<uint32_t>& cluster,
                              const PreparedScene& scene, const TraceSettings& trace, const TracedView& traced,
                              const VisitView& visits, const PiercedView& pierced)
{
  MethodPictures picture;
  for(const Hit& h : traced.primary.hits)
    picture.clusterOfPixel.push_back(h.triangle == kNoHit ? ~0u : cluster[h.triangle]);
  picture.ao     = traced.ao;
  picture.cycles = pixelTimes(structures.twoLevelTarget(), scene, trace);
  picture.visits.assign(visits.primaryVisits.begin(), visits.primaryVisits.end());
  picture.pierced.assign(pierced.primary.begin(), pierced.primary.end());
  return picture;
}

MethodTraces traceMethod(const ClusteredStructures& structures, const PierceStructure& pierce,
                         const PreparedScene& scene, const FlatReference& flat, const std::string& name,
                         const TraceSettings& trace, bool pictures)
{
  warmUp(structures.twoLevelTarget(), scene, trace);
  MethodTraces                result;
  const uint32_t              viewCount = uint32_t(scene.views.size());
  const std::vector<uint32_t> cluster   = clusterOfTriangle(structures.clustering(), scene.triangleCount());
  for(uint32_t v = 0; v < viewCount; ++v)
  {
    checkInterrupt();
    progress(name + ": tracing view " + std::to_string(v + 1) + "/" + std::to_string(viewCount));
    const TracedView traced = traceView(structures.twoLevelTarget(), scene.views[v], v, scene.bounds, trace);
    result.totals.add(traced);
    progress(name + ": counting cluster visits, view " + std::to_string(v + 1));
    const VisitView visits = countVisits(structures, scene.views[v], v, scene.bounds, trace);
    addAgreement(result.twoLevel, compareHits(flat.views[v].primary, traced.primary));
    addAgreement(result.counting, compareHits(flat.views[v].primary, visits.primary));
    progress(name + ": counting pierced cluster boxes, view " + std::to_string(v + 1));
    const PiercedView pierced = countPierced(pierce, scene.loaded.mesh, cluster, scene.views[v], v, scene.bounds, trace,
                                             flat.views[v].primary, flat.aoEnds[v]);
    result.primaryVisits += sum(visits.primaryVisits);
    result.aoVisits += sum(visits.aoVisits);
    result.primaryPierced += sum(pierced.primary);
    result.aoPierced += sum(pierced.ao);
    result.primaryRays += visits.primaryVisits.size();
    result.aoRays += visits.aoRays;
    if(v == 0 && pictures)
      result.pictures = methodPictures(structures, cluster, scene, trace, traced, visits, pierced);
  }
  if(result.twoLevel.agreeing != result.twoLevel.rays || result.counting.agreeing != result.counting.rays)
    throw std::runtime_error("hit check failed for '" + name + "': two-level agrees with flat on " +
                             std::to_string(result.twoLevel.agreeing) + " of " + std::to_string(result.twoLevel.rays) +
                             " primary rays, counting on " + std::to_string(result.counting.agreeing));
  return result;
}

}  // namespace

void setProgressPrefix(const std::string& prefix)
{
  progressPrefix() = prefix;
}

ThreadLimit::ThreadLimit(int threads)
{
  if(threads > 0)
    m_control = std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));
}

// The views a run will trace, as far as the options tell (a glTF file's own
// cameras are known once it is loaded).
static uint64_t viewCount(const RunOptions& options)
{
  return options.cameras.empty() ? options.views : options.cameras.size();
}

uint64_t estimatedRunBytes(uint64_t triangles, const RunOptions& options)
{
  const TraceSettings& t      = options.trace;
  const uint64_t       pixels = uint64_t(t.width) * t.height;
  return triangles * memory::kBytesPerTriangle +
         pixels * (memory::kBytesPerPixel + memory::kBytesPerAoSample * uint64_t(t.aoSamples) * viewCount(options));
}

uint64_t physicalMemoryBytes()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? uint64_t(pages) * uint64_t(pageSize) : 0;
}

void checkMemoryEstimate(uint64_t triangles, const RunOptions& options, uint64_t physicalBytes)
{
  const uint64_t bytes = estimatedRunBytes(triangles, options);
  if(options.ignoreMemoryEstimate || physicalBytes == 0 || bytes <= physicalBytes)
    return;
  const TraceSettings& t = options.trace;
  throw std::runtime_error("the run needs about " + gigabytes(bytes) + " (" + std::to_string(triangles) +
                           " triangles, " + std::to_string(t.width) + "x" + std::to_string(t.height) + " pixels, " +
                           std::to_string(t.aoSamples) + " AO samples, " + std::to_string(viewCount(options)) +
                           " view(s)), more than this machine's " + gigabytes(physicalBytes) +
                           " of memory; --ignore-memory-estimate runs it anyway");
}

std::vector<const ClusteringMethod*> validateOptions(const RunOptions& options)
{
  std::vector<const ClusteringMethod*> methods;
  if(!options.clustersFile.empty())
  {
    if(!fs::is_regular_file(options.clustersFile))
      throw std::runtime_error("--clusters: no file named '" + options.clustersFile + "'");
    checkCluFile(options.clustersFile);
    methods.push_back(findMethod("file"));
  }
  else
    for(const std::string& name : options.methods)
    {
      const ClusteringMethod* method = findMethod(name);
      if(method == nullptr || method->readsClusters)
        throw std::runtime_error("unknown method '" + name + "' (" + listedMethodNames() + ")");
      if(std::find(methods.begin(), methods.end(), method) != methods.end())
        throw std::runtime_error("--method lists '" + name + "' twice");
      methods.push_back(method);
    }
  if(!options.clustersFile.empty() && options.methodsGiven)
    throw std::runtime_error("--method and --clusters exclude each other: --clusters measures the file's clustering");
  if(options.trianglesGiven && !isBuiltinScene(options.scene))
    std::fprintf(stderr, "clusterlab: warning: --triangles applies to built-in scenes only; %s has its own\n",
                 options.scene.c_str());
  if(methods.empty())
    throw std::runtime_error("--method lists no method");

  // Every number, for the command line and library callers alike (the
  // command line does not check them itself).
  const ClusterSettings& c = options.cluster;
  const TraceSettings&   t = options.trace;
  using namespace limits;
  requireRange("--triangles", options.triangles, kMinTriangles, kMaxTriangles);
  requireAtLeast("--min-size", c.minSize, 1u);
  requireAtLeast("--max-size", c.maxSize, 1u);
  if(c.minSize > c.maxSize)
    throw std::runtime_error("--min-size must not exceed --max-size");
  requireRange("--underfill", c.underfill, 0.0f, kMaxCostWeight);
  requireRange("--overlap", c.overlap, 0.0f, kMaxCostWeight);
  requireRange("--underfill-vertices", c.underfillVertices, 0.0f, kMaxCostWeight);
  if(c.maxVertices != 0 && c.maxVertices < 3)
    throw std::runtime_error("--max-vertices must be 0 (no limit) or at least 3, a triangle's vertices");
  requireRange("--width", t.width, 1u, kMaxImageSide);
  requireRange("--height", t.height, 1u, kMaxImageSide);
  requireRange("--views", options.views, 1u, kMaxViews);
  if(!options.cameras.empty() && options.viewsGiven)
    throw std::runtime_error("--camera and --views exclude each other: --camera gives the views");
  if(options.cameras.size() > kMaxCameras)
    throw std::runtime_error("--camera is given " + std::to_string(options.cameras.size()) + " times, at most " +
                             std::to_string(kMaxCameras));
  requireRange("--ao-samples", t.aoSamples, 0u, kMaxAoSamples);
  if(t.packets != 1 && t.packets != 4 && t.packets != 8 && t.packets != 16)
    throw std::runtime_error("--packets must be 1, 4, 8 or 16 (got " + std::to_string(t.packets) + ")");
  requireRange("--ao-distance", t.aoDistance, 0.0f, kMaxAoDistance);
  requireRange("--threads", t.threads, 0, kMaxThreads);
  checkEmbreeConfig(options.embreeConfig);
  for(const ClusteringMethod* method : methods)
    if(const std::string reason = cannotHonour(*method, c); !reason.empty())
      throw std::runtime_error(reason);
  checkExportFolder(options.exportClusters);
  if(isBuiltinScene(options.scene))
    checkMemoryEstimate(options.triangles, options, physicalMemoryBytes());
  return methods;
}

LoadedScene loadScene(const std::string& scene, uint32_t triangles)
{
  LoadedScene loaded;
  loaded.name = sceneNameOf(scene);
  if(const BuiltinScene* builtin = findBuiltinScene(scene))
  {
    loaded.source = "built-in";
    loaded.mesh   = builtin->make(triangles);
    return loaded;
  }
  if(!fs::exists(scene))
    throw std::runtime_error("no built-in scene or file named '" + scene + "' (clusterlab scenes lists the built-ins)");
  GltfScene gltf = loadGltf(scene);
  for(const std::string& w : gltf.warnings)
    std::fprintf(stderr, "clusterlab: warning: %s\n", w.c_str());
  if(gltf.mesh.triangles.empty())
    throw std::runtime_error(scene + ": no triangles to trace");
  loaded.source  = scene;
  loaded.mesh    = std::move(gltf.mesh);
  loaded.cameras = std::move(gltf.cameras);
  return loaded;
}

PreparedScene prepareScene(const RunOptions& options)
{
  PreparedScene scene;
  scene.loaded = loadScene(options.scene, options.triangles);
  checkInterrupt();
  scene.items              = triangleItems(scene.loaded.mesh);
  TraceableScene traceable = traceableScene(scene.loaded, options);
  scene.bounds             = traceable.bounds;
  scene.views              = std::move(traceable.views);
  scene.cameraSource       = std::move(traceable.cameraSource);
  return scene;
}

void RayTotals::add(const TracedView& v)
{
  primarySeconds += v.times.primarySeconds;
  aoSeconds += v.times.aoSeconds;
  primaryRays += v.times.primaryRays;
  aoRays += v.times.aoRays;
  for(size_t p = 0; p < v.primary.hits.size(); ++p)
    if(v.primary.hits[p].triangle != kNoHit)
      aoSum += v.ao.empty() ? 1.0 : v.ao[p], ++aoPixels;
}

double RayTotals::primaryMrays() const
{
  return primarySeconds > 0 ? double(primaryRays) / primarySeconds * 1e-6 : 0.0;
}

double RayTotals::aoMrays() const
{
  return aoSeconds > 0 ? double(aoRays) / aoSeconds * 1e-6 : 0.0;
}

double RayTotals::meanAo() const
{
  return aoPixels ? aoSum / double(aoPixels) : 0.0;
}

double throughputRatio(double twoLevelMrays, double flatMrays)
{
  return flatMrays > 0 ? twoLevelMrays / flatMrays : 0.0;
}

FlatReference measureFlat(EmbreeDevice& device, const PreparedScene& scene, const TraceSettings& trace, bool pictures)
{
  progress("building the flat structure");
  const FlatStructure structure(device, scene.loaded.mesh);
  FlatReference       flat;
  flat.figures.build = structure.stats();
  progress("flat SAH cost");
  flat.figures.sahCost = flatSahCost(scene.items);
  warmUp(structure.target(), scene, trace);
  for(uint32_t v = 0; v < scene.views.size(); ++v)
  {
    checkInterrupt();
    progress("tracing view " + std::to_string(v + 1) + "/" + std::to_string(scene.views.size()) + " (flat)");
    flat.views.push_back(traceView(structure.target(), scene.views[v], v, scene.bounds, trace));
    flat.figures.totals.add(flat.views.back());
    progress("AO ray ends, view " + std::to_string(v + 1) + " (flat)");
    flat.aoEnds.push_back(
        aoEnds(structure, scene.loaded.mesh, scene.views[v], v, scene.bounds, trace, flat.views[v].primary));
    if(v == 0 && pictures)
      flat.views[0].cycles = pixelTimes(structure.target(), scene, trace);
  }
  return flat;
}

MethodResult measureMethod(EmbreeDevice& device, const PreparedScene& scene, const FlatReference& flat,
                           const ClusteringMethod& method, const RunOptions& options)
{
  MethodResult result{method.name, method.config(options.cluster), {}, flat.figures.totals, {}, {}};
  if(method.make == nullptr)
    return result;  // flat, the reference itself: no clusters, and so no visits
  if(method.readsClusters)
    result.source = options.clustersFile;
  const TriangleMesh& mesh = scene.loaded.mesh;
  progress(method.name + ": clustering");
  ClusterFigures figures;
  Clustering     clustering = makeClustering(
          method, MethodInput{mesh, scene.items, options.cluster, options.clustersFile, true}, figures.clusteringSeconds);
  validateClustering(clustering, scene.triangleCount(), method.limits(options.cluster).triangles);
  checkInterrupt();  // before the builds, the longest steps without a safe point
  if(!options.exportClusters.empty())
    writeClu((fs::path(options.exportClusters) / (method.name + ".clu")).string(), clustering);
  progress(method.name + ": metrics");
  figures.metrics = clusterMetrics(mesh, scene.items, clustering, options.cluster.maxSize, flat.figures.sahCost);
  progress(method.name + ": building " + std::to_string(clustering.ranges.size()) + " bottom-level scenes");
  const ClusteredStructures structures(device, mesh, std::make_shared<const Clustering>(std::move(clustering)), true);
  const PierceStructure     pierce(device, clusterBoxes(scene.items, structures.clustering()));
  MethodTraces traces = traceMethod(structures, pierce, scene, flat, method.name, options.trace, options.images);
  figures.visitsPerPrimaryRay  = perRay(traces.primaryVisits, traces.primaryRays);
  figures.visitsPerAoRay       = perRay(traces.aoVisits, traces.aoRays);
  figures.piercedPerPrimaryRay = perRay(traces.primaryPierced, traces.primaryRays);
  figures.piercedPerAoRay      = perRay(traces.aoPierced, traces.aoRays);
  figures.agreement            = traces.twoLevel;
  figures.bottom               = structures.bottomStats();
  figures.top                  = structures.topStats();
  figures.countingTop          = structures.countingStats();
  result.twoLevel              = traces.totals;
  result.clusters              = std::move(figures);
  result.pictures              = std::move(traces.pictures);
  return result;
}

int usedThreads()
{
  const size_t limit = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return int(std::min<size_t>(limit, size_t(tbb::this_task_arena::max_concurrency())));
}

RunRecord assembleRecord(const RunOptions& options, const PreparedScene& scene, const FlatReference& flat,
                         std::vector<MethodResult> methods)
{
  RunRecord r;
  r.commandLine    = options.commandLine;
  r.environment    = currentEnvironment(options.embreeConfig);
  r.embreeConfig   = options.embreeConfig;
  r.trace          = options.trace;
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

std::string runClusterlab(const RunOptions& options)
{
  const auto                                 start = std::chrono::steady_clock::now();
  const InterruptGuard                       interrupts;
  const ProgressLine                         progressLine;
  const std::vector<const ClusteringMethod*> methods = validateOptions(options);
  ResultsFolder                              folder(options.out, sceneNameOf(options.scene));
  RunOptions                                 run = options;
  run.exportClusters                             = folder.inside(options.exportClusters);
  prepareExportFolder(run);
  const ThreadLimit   threadLimit(options.trace.threads);
  const PreparedScene scene = prepareScene(options);

  EmbreeDevice              device(options.trace.threads, options.embreeConfig);
  const FlatReference       flat = measureFlat(device, scene, options.trace, options.images);
  std::vector<MethodResult> results;
  for(const ClusteringMethod* method : methods)
  {
    checkInterrupt();
    results.push_back(measureMethod(device, scene, flat, *method, run));
  }

  checkInterrupt();
  RunRecord record = assembleRecord(options, scene, flat, std::move(results));
  if(options.images)
  {
    progress("writing images");
    record.images = writePictures(folder.temporary().string(), flat, record.methods, options.trace);
  }
  progressDone();
  record.totalSeconds = secondsSince(start);
  writeReport(folder.temporary().string(), record);
  checkInterrupt();
  return folder.commit().string();
}

}  // namespace clusterlab
