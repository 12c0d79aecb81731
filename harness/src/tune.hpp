// `clusterlab tune`: the best costUnderfill and costOverlap (and, with
// tuneSizes, cluster sizes) for one or several scenes, found by the search
// of tune_search.hpp over points measured with the run's stages: each scene
// is prepared and its flat reference measured once, then each point is one
// measureMethod of clusterlib per scene.
//
// The score of a point is the geometric mean over the scenes of its
// objective divided by the default config's (0.1/0.1 at the given sizes,
// always the first point): 1 for the default, lower is better, and for one
// scene simply the objective relative to the default. A point whose cluster
// count exceeds maxClustersRatio times the default's on any scene is
// infeasible, never the best.
#pragma once

#include "run.hpp"
#include "tune_objective.hpp"
#include "tune_search.hpp"

#include <string>
#include <vector>

namespace clusterlab::tune {

struct TuneOptions
{
  // Image, views, AO, threads, Embree and the sizes and other knobs of the
  // default config; its scene, methods, underfill and overlap are not used.
  RunOptions               run;
  std::vector<std::string> scenes{"terrain"};
  std::string              objective        = kDefaultObjective;
  size_t                   budget           = 40;
  double                   maxClustersRatio = 0.0;  // 0: no bound
  bool                     tuneSizes        = false;
  bool                     pictures         = true;
};

// Accepted ranges of tune's own options.
constexpr size_t kMaxBudget        = 10'000;
constexpr double kMaxClustersRatio = 1000.0;
constexpr size_t kMaxScenes        = 64;

// What one point measured on one scene.
struct SceneFigures
{
  double   objective = 0.0;
  uint32_t clusters  = 0;
  double   aoRatio   = 0.0;  // AO rays, two-level over flat throughput (timing: not an objective)
};

struct TunePoint
{
  ClusterSettings           settings;
  std::vector<SceneFigures> scenes;      // in the order of the scenes
  Evaluation                evaluation;  // the score (geometric mean of ratios) and feasibility
  int                       round = 0;
};

struct TuneOutcome
{
  std::vector<std::string> sceneNames;
  std::vector<Knob>        knobs;
  std::vector<TunePoint>   points;  // in the order tried; points[0] is the default config
  size_t                   best = kNone, coarseBest = kNone;
  std::string              stopped;
  // Per scene, morton and index at the best point's max size.
  std::vector<std::vector<std::pair<std::string, SceneFigures>>> baselines;
};

// Checks every option (the run's through validateOptions, for every scene);
// throws std::runtime_error with a one-line reason.
void validateTuneOptions(const TuneOptions& options);

// The knobs the search moves, starting at `defaults`: cost_underfill and
// cost_overlap (coarse 0, 0.1, 0.3, 1; steps of 0.005), with sizes also
// max_size (coarse half, given, twice; min_size keeps its ratio to it).
std::vector<Knob> tuneKnobs(const ClusterSettings& defaults, bool sizes);
// `defaults` with the knobs at `point`.
ClusterSettings settingsAt(const ClusterSettings& defaults, const std::vector<Knob>& knobs, const Point& point);

// The geometric mean of values[i] / reference[i]; throws when a reference is
// not positive or a value is negative or not finite.
double geometricMeanRatio(const std::vector<double>& values, const std::vector<double>& reference);

// Receives each measured clusterlib or baseline point as it is made, with
// its scene's flat figures: points.jsonl's writer.
using PointSink = std::function<void(const std::string& scene, const MethodResult&, const FlatFigures&)>;

// Prepares the scenes, measures their flat references, runs the search and
// measures the baselines at the best point's sizes. Throws
// std::runtime_error, or Interrupted between points after Ctrl-C.
TuneOutcome tuneScenes(const TuneOptions& options, const PointSink& sink);

// Runs the tune and writes its folder (points.jsonl, tune.json,
// summary.txt, the pictures) through ResultsFolder; `out` empty:
// results/runs/tune-SCENE-TIME. Prints the summary; returns the folder.
std::string runTune(const TuneOptions& options, const std::string& out);

}  // namespace clusterlab::tune
