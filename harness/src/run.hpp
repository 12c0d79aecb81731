// `clusterlab run`, as a sequence of stages that return plain structs:
//
//   validateOptions   the one place options are checked
//   prepareScene      the mesh, its clustering items, bounds and views
//   measureFlat       the flat reference: build, warm-up, timed traces, hits
//   measureMethod     one clustering method against that reference
//   assembleRecord    everything run.json and summary.txt report
//   writePictures     the images (pictures.hpp)
//   writeReport       run.json and summary.txt (report.hpp)
//
// runClusterlab runs them in that order. A sweep prepares the scene and
// measures flat once, then calls measureMethod for each method and config.
#pragma once

#include "embree_layer.hpp"
#include "environment.hpp"
#include "methods.hpp"
#include "metrics.hpp"
#include "tracing.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace clusterlab {

struct RunOptions
{
  std::string              scene     = "terrain";  // a built-in name or a .gltf/.glb path
  uint32_t                 triangles = 1'000'000;  // budget of a built-in scene
  std::vector<std::string> methods{"clusterlib", "morton", "index"};
  ClusterSettings          cluster;
  std::string              clustersFile;    // evaluate this .clu instead of making one
  std::string              exportClusters;  // folder for METHOD.clu
  // trace.threads is the run's thread limit: clustering, builds and tracing.
  TraceSettings       trace;
  uint32_t            views      = 3;      // automatic views: used when there is no --camera nor a glTF camera
  bool                viewsGiven = false;  // --views given: automatic views even when the file has cameras
  std::vector<Camera> cameras;             // --camera: these views, nothing else
  std::string         embreeConfig;        // appended to Embree's device configuration
  std::string         out;                 // results folder; default results/runs/SCENE-TIME
  bool                images               = true;
  bool                ignoreMemoryEstimate = false;  // run even when the estimate exceeds the memory
  // Whether --method and --triangles were given (the command line sets
  // them): --method with --clusters is refused, --triangles with a glTF
  // scene is warned about.
  bool        methodsGiven = false, trianglesGiven = false;
  std::string commandLine;
};

// Runs every stage and writes the results folder; returns its path. Throws
// std::runtime_error with a one-line reason.
std::string runClusterlab(const RunOptions& options);

// Text shown before the stages' progress messages on a terminal (a sweep's
// points done and time left); empty: none.
void setProgressPrefix(const std::string& prefix);

// Limits every parallel step (clustering, builds, tracing) to `threads`
// while it lives; 0: no limit. runClusterlab holds one; a caller of the
// stages holds its own.
class ThreadLimit
{
public:
  explicit ThreadLimit(int threads);

private:
  std::shared_ptr<void> m_control;
};

// The accepted ranges of the numeric options: validateOptions checks them and
// the command's help shows them. Far beyond any useful value, small enough
// that no product of them overflows.
namespace limits {
constexpr uint32_t kMinTriangles = 2, kMaxTriangles = 100'000'000;  // a built-in scene's budget
constexpr float    kMaxCostWeight   = 1000.0f;                      // underfill, overlap, underfill-vertices
constexpr uint32_t kMaxImageSide    = 16384;
constexpr uint32_t kMaxViews        = 3;   // the automatic views there are
constexpr size_t   kMaxCameras      = 64;  // --camera
constexpr uint32_t kMaxAoSamples    = 1024;
constexpr float    kMaxAoDistance   = 10.0f;  // scene diagonals
constexpr int      kMaxThreads      = 1024;
constexpr size_t   kMaxEmbreeConfig = 256;  // characters of --embree-config
}  // namespace limits

// What a run needs, roughly, measured as peak resident memory of
// `clusterlab run` (clusterlib with a vertex limit, meshopt and morton: about
// 470 bytes per triangle; about 660 bytes per pixel at 8 AO samples, 9 more
// per AO sample, with images), rounded up. Refusing from an estimate avoids a
// bad_alloc or the OOM killer after minutes of work.
namespace memory {
constexpr uint64_t kBytesPerTriangle = 500, kBytesPerPixel = 700, kBytesPerAoSample = 16;
}  // namespace memory
// The estimate for `triangles` and the options' image, AO samples and views.
uint64_t estimatedRunBytes(uint64_t triangles, const RunOptions& options);
// The machine's physical memory (sysconf), 0 if unknown.
uint64_t physicalMemoryBytes();
// Throws when the estimate exceeds `physicalBytes` (0: unknown, no check)
// unless options.ignoreMemoryEstimate; the message gives the estimate.
void checkMemoryEstimate(uint64_t triangles, const RunOptions& options, uint64_t physicalBytes);

// Checks the options; throws std::runtime_error with a one-line reason.
// Returns the methods the run measures, in order: --clusters means "file".
// Also checks, before any expensive step, that the --clusters file is a
// readable .clu file and that a built-in scene of options.triangles fits in
// memory (a glTF scene is checked by prepareScene, once its size is known).
std::vector<const ClusteringMethod*> validateOptions(const RunOptions& options);

// A scene by built-in name or file path (with cameras when the file has
// them). Throws std::runtime_error.
struct LoadedScene
{
  std::string         name;
  std::string         source;  // "built-in" or the path
  TriangleMesh        mesh;
  std::vector<Camera> cameras;
};
LoadedScene loadScene(const std::string& scene, uint32_t triangles);

// The scene as every later stage uses it.
struct PreparedScene
{
  LoadedScene         loaded;
  ClusterItems        items;
  Bounds              bounds;
  std::vector<Camera> views;         // traceable_scene.hpp: --camera's, the file's or automatic
  std::string         cameraSource;  // "command line", "gltf" or "automatic"

  uint32_t triangleCount() const { return uint32_t(loaded.mesh.triangles.size()); }
};
PreparedScene prepareScene(const RunOptions& options);

// Rays, their wall time and the mean AO of the hits, summed over views.
struct RayTotals
{
  double   primarySeconds = 0, aoSeconds = 0;
  uint64_t primaryRays = 0, aoRays = 0;
  double   aoSum    = 0;
  uint64_t aoPixels = 0;

  void   add(const TracedView& view);
  double primaryMrays() const;
  double aoMrays() const;
  double meanAo() const;
};
// Two-level over flat throughput; 0 when flat measured none.
double throughputRatio(double twoLevelMrays, double flatMrays);

// The flat reference's figures, as the report gives them.
struct FlatFigures
{
  BuildStats build;
  double     sahCost = 0.0;
  RayTotals  totals;
};

// The flat reference: its figures, every view's hits (the agreement check
// of each method compares against them, and the exact metric's primary rays
// end at them) and where every view's AO rays end (aoEnds). View 0 has
// per-pixel times when the run makes pictures.
struct FlatReference
{
  FlatFigures                      figures;
  std::vector<TracedView>          views;
  std::vector<std::vector<RayEnd>> aoEnds;
};
FlatReference measureFlat(EmbreeDevice& device, const PreparedScene& scene, const TraceSettings& trace, bool pictures);

// What view 0 of a method looks like, kept until every method ran so that
// the heatmaps share one scale.
struct MethodPictures
{
  std::vector<uint32_t> clusterOfPixel;  // ~0u for a miss
  std::vector<float>    ao;
  std::vector<float>    visits;   // primary visits per pixel
  std::vector<float>    pierced;  // cluster boxes each primary ray pierces
  std::vector<float>    cycles;
};

// The figures only a clustering has.
struct ClusterFigures
{
  ClusterMetrics metrics;
  double         clusteringSeconds = 0.0;
  // Embree's visits on this CPU (the counting structure), and the exact
  // boxes pierced (pierce.hpp), the same on every machine.
  double     visitsPerPrimaryRay  = 0.0;
  double     visitsPerAoRay       = 0.0;
  double     piercedPerPrimaryRay = 0.0;
  double     piercedPerAoRay      = 0.0;
  Agreement  agreement;  // two-level against flat, primary rays
  BuildStats bottom, top, countingTop;
};

struct MethodResult
{
  std::string                   method;
  std::vector<ConfigValue>      config;
  std::string                   source;    // the .clu a clustering was read from
  RayTotals                     twoLevel;  // for flat: the flat reference's
  std::optional<ClusterFigures> clusters;  // none for flat
  std::optional<MethodPictures> pictures;  // when the run makes pictures
};
// Clusters the scene with `method` and options.cluster, checks, exports
// (options.exportClusters), measures and traces the clustering against the
// flat reference. Throws std::runtime_error, also when a hit disagrees.
MethodResult measureMethod(EmbreeDevice& device, const PreparedScene& scene, const FlatReference& flat,
                           const ClusteringMethod& method, const RunOptions& options);

// The image files a run wrote, relative to its folder; empty without images.
struct MethodPictureFiles
{
  std::string method, clusters, visits, pierced, time, visitsExr, piercedExr, timeExr;
};
struct PictureFiles
{
  std::string                     ao, comparison;
  std::vector<MethodPictureFiles> methods;
};

// Everything the report writes.
struct RunRecord
{
  std::string               commandLine;
  Environment               environment;
  std::string               embreeConfig;
  TraceSettings             trace;
  int                       threads = 0;  // what the run's parallel steps could use (usedThreads)
  std::string               sceneName, sceneSource, cameraSource;  // PreparedScene's
  uint32_t                  triangles = 0, triangleBudget = 0;     // the budget: built-in scenes only, else 0
  size_t                    vertices = 0, views = 0;
  std::vector<Camera>       cameras;       // every view's, in order
  std::vector<double>       hitFractions;  // per view: the primary rays that hit (flat)
  Bounds                    bounds;
  FlatFigures               flat;
  std::vector<MethodResult> methods;
  PictureFiles              images;
  double                    totalSeconds = 0.0;
};
// The threads parallel steps may use now: the hardware's, under a
// ThreadLimit's limit.
int usedThreads();

RunRecord assembleRecord(const RunOptions& options, const PreparedScene& scene, const FlatReference& flat,
                         std::vector<MethodResult> methods);

}  // namespace clusterlab
