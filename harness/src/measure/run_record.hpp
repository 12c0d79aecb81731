// The result types of a run's stages (stages.hpp), which the writers and
// readers of run.json (report/), a sweep and a tune consume. Plain structs:
// no stage is declared here.
#pragma once

#include "base/machine_load.hpp"
#include "base/spread.hpp"
#include "base/timing_estimators.hpp"
#include "cluster/cluster_metrics.hpp"
#include "cluster/cluster_table.hpp"
#include "cluster/methods.hpp"
#include "scene/scene_lookup.hpp"
#include "trace/environment.hpp"
#include "trace/exact_counts.hpp"
#include "trace/hit_agreement.hpp"
#include "trace/pierce.hpp"
#include "trace/trace_results.hpp"
#include "trace/tracing.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace clusterlab {

class FlatStructure;  // trace/structures.hpp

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
  BuildStats      build;
  double          sahCost = 0.0;
  RayTotals       totals;
  TraversalCounts primaryCost, aoCost;  // the exact traversal cost of its reference BVH, every view
};

// The flat reference: its figures, every view's traced hits (the agreement
// check of each method compares against them) and every view's exact
// frames and AO ray ends (exact, trace/tracing.hpp's FlatView: what every
// method's exact counts read, made once). View 0 has per-pixel times when
// the run makes pictures.
// `structure` stays built so that every method's timed repeats trace flat
// back to back with its own structure (timing_protocol.hpp); it reads the
// PreparedScene's mesh, which must not move while the reference lives.
struct FlatReference
{
  FlatFigures                          figures;
  std::vector<TracedView>              views;
  std::vector<FlatView>                exact;
  std::shared_ptr<const FlatStructure> structure;
};
// What one view of a method looks like, per pixel, kept until every method
// ran so that the heatmaps of a view share one scale.
struct ViewPictures
{
  std::vector<uint32_t> clusterOfPixel;  // ~0u for a miss
  std::vector<float>    ao;
  std::vector<float>    visits;     // primary ray's cluster visits (Embree)
  std::vector<float>    pierced;    // cluster boxes the primary ray pierces (exact)
  std::vector<float>    aoVisits;   // the mean over the pixel's AO rays; 0 for a miss
  std::vector<float>    aoPierced;  // the same, exact
  std::vector<float>    cycles;     // primary and AO rays of the pixel
};
// 7 floats a pixel, view and method (options_check's memory estimate).
struct MethodPictures
{
  std::vector<ViewPictures> views;
};

// The figures only a clustering has.
struct ClusterFigures
{
  ClusterMetrics metrics;
  double         clusteringSeconds = 0.0;
  // Embree's visits on this CPU (the counting structure), and the exact
  // boxes pierced (pierce.hpp), the same on every machine.
  double visitsPerPrimaryRay  = 0.0;
  double visitsPerAoRay       = 0.0;
  double piercedPerPrimaryRay = 0.0;
  double piercedPerAoRay      = 0.0;
  // The exact traversal cost of the two levels' reference BVHs
  // (trace/traversal_cost.hpp), summed over every view's rays.
  TraversalCounts primaryCost, aoCost;
  Agreement       agreement;  // two-level against flat, primary rays
  BuildStats      bottom, top, countingTop;
};

// A method's timed figures, one sample per repeat (measure/timing_protocol.hpp):
// its clustering, and the flat reference and its two-level structure traced
// back to back, each over every view; the ratios are two-level over flat
// within one repeat. Empty for flat itself.
struct TimedSamples
{
  std::vector<double> clusteringSeconds;
  std::vector<double> primaryMraysFlat, aoMraysFlat, primaryMraysTwoLevel, aoMraysTwoLevel;
  std::vector<double> primaryRatio, aoRatio;
  MachineLoad         loadBefore, loadAfter;  // around the timed traces
  // The repeats per structure and ray kind, with their tiles, for the
  // estimators (base/timing_estimators.hpp); empty for flat.
  TimedPasses primaryFlat, primaryTwoLevel, aoFlat, aoTwoLevel;
};

struct MethodResult
{
  std::string                   method;
  std::vector<ConfigValue>      config;
  std::string                   source;    // the .clu a clustering was read from
  RayTotals                     twoLevel;  // the first repeat's (its mean AO); for flat the flat reference's
  TimedSamples                  timing;
  std::optional<ClusterFigures> clusters;      // none for flat
  ClusterTable                  clusterTable;  // per cluster (METHOD_clusters.csv); empty for flat
  std::optional<MethodPictures> pictures;      // when the run makes pictures

  // The reported ratios: the default timing estimator's
  // (base/timing_estimators.hpp), with its interval; flat against itself is 1.
  RatioEstimate primaryEstimate() const;
  RatioEstimate aoEstimate() const;
  double        primaryRatio() const;
  double        aoRatio() const;
  // The reported throughputs: the medians of the repeats; a flat method
  // reports the flat reference's own pass.
  double primaryMraysTwoLevel() const;
  double aoMraysTwoLevel() const;
  // Flat's throughput paired with this method: its repeats' median, or the
  // flat reference's own pass when there were none.
  double primaryMraysFlat(const FlatFigures& flat) const;
  double aoMraysFlat(const FlatFigures& flat) const;
};

// The flat reference's throughput samples as a run reports them: every
// method's paired flat samples, or its own first pass when no method has
// any (the figure is their median).
std::vector<double> flatPrimaryMrays(const FlatFigures& flat, const std::vector<MethodResult>& methods);
std::vector<double> flatAoMrays(const FlatFigures& flat, const std::vector<MethodResult>& methods);
// The image files a run wrote, relative to its folder; empty without images.
struct MethodPictureFiles
{
  std::string method, clusters, visits, pierced, time, visitsExr, piercedExr, timeExr;
};
// The single pictures are of view 1; `comparisons` has one sheet per view
// (comparison.png, comparison-view2.png, ...).
struct PictureFiles
{
  std::string                     ao;
  std::vector<std::string>        comparisons;
  std::vector<MethodPictureFiles> methods;
};

// Everything the report writes.
struct RunRecord
{
  std::string               commandLine;
  Environment               environment;
  std::string               embreeConfig;
  TraceSettings             trace;
  uint32_t                  repeats     = 1;  // timed repeats of every method (timing_protocol.hpp)
  double                    repeatUntil = 0.0, repeatSeconds = 0.0;  // --repeat-until and its caps
  uint32_t                  maxRepeats = 0;
  std::string               upAxis     = "y";  // --up
  int                       threads    = 0;    // what the run's parallel steps could use (usedThreads)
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
  MachineLoad               loadAtStart, loadAtEnd;
};
}  // namespace clusterlab
