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

#include "measure/run_record.hpp"
#include "tune/tune_outcome.hpp"
#include "tune/tune_search.hpp"

#include <functional>

#include <ostream>
#include <string>
#include <vector>

namespace clusterlab::tune {

// Checks every option (the run's through validateOptions, for every scene);
// throws std::runtime_error with a one-line reason. Returns the warnings.
std::vector<std::string> validateTuneOptions(const TuneOptions& options);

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
// results/runs/tune-SCENE-TIME. The summary goes to `text`, warnings to
// `err`; returns the folder.
std::string runTune(const TuneOptions& options, const std::string& out, std::ostream& text, std::ostream& err);

}  // namespace clusterlab::tune
